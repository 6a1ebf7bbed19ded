find_package(GTest REQUIRED)

# Tests cross-built for a headset's CPU (the arm64 preset) also carry its label: ctest runs
# them through the toolchain's emulator.
set(PLUMB_TARGET_LABELS "")
if(CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(PLUMB_TARGET_LABELS arm64)
endif()

# Tests cross-built for a headset run the host's CLI to write the sites and recordings they
# read: the host build's, beside this one.
set(PLUMB_HOST_CLI "${PROJECT_SOURCE_DIR}/build/ci/bin/plumb" CACHE FILEPATH
    "The host's plumb CLI, for the tests of a headset-only build")

# plumb_test(NAME LABEL SOURCES... [LIBS ...]): one GoogleTest executable, one ctest entry.
function(plumb_test name label)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    PLUMB_SHARED_DATA="${PLUMB_SHARED_DATA_DIR}"
    PLUMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET plumb)
    target_compile_definitions(${name} PRIVATE PLUMB_CLI="$<TARGET_FILE:plumb>"
                                               PLUMB_HOST_CLI="$<TARGET_FILE:plumb>")
  else()
    target_compile_definitions(${name} PRIVATE PLUMB_HOST_CLI="${PLUMB_HOST_CLI}")
  endif()
  plumb_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set(labels ${label} ${PLUMB_TARGET_LABELS})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${T_TIMEOUT})
endfunction()

if(PLUMB_HEADSET_ONLY)
  add_subdirectory(engine/headset)
  return()
endif()

# Every tracked source is formatted as .clang-format says.
add_test(NAME format_check COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-format.sh)
set_tests_properties(format_check PROPERTIES LABELS unit)
# clang-tidy, every warning an error, on the C++ files changed since .ci/tidy-base.
add_test(NAME tidy_check COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-tidy.sh ${CMAKE_BINARY_DIR})
set_tests_properties(tidy_check PROPERTIES LABELS unit TIMEOUT 1800)

add_subdirectory(engine)
add_subdirectory(app)
add_subdirectory(bench)
if(PLUMB_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
