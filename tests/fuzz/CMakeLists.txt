# libFuzzer targets, built only with PLUMB_BUILD_FUZZERS=ON and clang (the `fuzz` preset).
add_executable(fuzz_pack_reader FuzzPackReader.cpp)
target_link_libraries(fuzz_pack_reader PRIVATE plumb_headset)
target_compile_options(fuzz_pack_reader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_pack_reader PRIVATE -fsanitize=fuzzer,address,undefined)
