# Cross-building the headset engine for ARM64 Linux (the CPU of HoloLens 2, Quest 3 and Magic
# Leap 2) with Debian's g++-aarch64-linux-gnu; its tests run under qemu-user. The arm64
# libraries (TBB, GoogleTest) come from Debian's multiarch packages (tools/setup.sh); Eigen,
# nlohmann-json and nanoflann are header-only. Used by `cmake --preset arm64`.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
# find_package looks in /usr/lib/aarch64-linux-gnu (multiarch) and the arch-independent
# /usr/share; programs are the host's.
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /usr)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
# ctest runs every test executable through the emulator; the arm64 loader and libraries are
# found in the multiarch folders.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64)
