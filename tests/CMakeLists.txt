find_package(GTest REQUIRED)

# plumb_test(NAME LABEL SOURCES... [LIBS ...]): one GoogleTest executable, one ctest entry.
function(plumb_test name label)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    PLUMB_SHARED_DATA="${PLUMB_SHARED_DATA_DIR}"
    PLUMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PLUMB_CLI="$<TARGET_FILE:plumb>")
  plumb_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${T_TIMEOUT})
endfunction()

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
