# libFuzzer targets, built only with PLUMB_BUILD_FUZZERS=ON and clang (the `fuzz` preset). The
# headset and portal libraries are instrumented too, so that the fuzzer sees the readers' and
# the request handling's branches, not only the targets'. Corpora: tests/fuzz/corpus/<target>;
# tools/fuzz/run.sh runs a target on them.
target_compile_options(plumb_headset PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_compile_options(plumb_portal PRIVATE -fsanitize=fuzzer-no-link,address,undefined)

function(plumb_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE plumb_headset ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

plumb_fuzzer(fuzz_pack_reader FuzzPackReader.cpp)
plumb_fuzzer(fuzz_recording_reader FuzzRecordingReader.cpp)
plumb_fuzzer(fuzz_portal_request FuzzPortalRequest.cpp plumb_portal)
