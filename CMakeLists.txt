cmake_minimum_required(VERSION 3.22)
# C is enabled because VTK's CMake config needs it (later, for plumb-studio).
project(plumb VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PLUMB_BUILD_TESTS "Build the tests" ON)
option(PLUMB_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
# The headset engine and its tests alone, as `cmake --preset arm64` cross-builds them for a
# headset's CPU: no desktop engine, no app, no desktop library needed.
option(PLUMB_HEADSET_ONLY "Build the headset engine and its tests only" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(PlumbWarnings)
include(PlumbHeadsetGuard)

# Where the shared test data lives (beside the clone); tests skip when it is absent.
set(PLUMB_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Shared test data")

if(PLUMB_HEADSET_ONLY)
  add_subdirectory(engine/headset)
else()
  add_subdirectory(engine)
  add_subdirectory(app)
endif()

if(PLUMB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
