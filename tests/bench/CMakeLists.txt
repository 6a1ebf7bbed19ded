# Benchmarks: they measure speed and memory against references in the same run and print the
# ratios. They check that the work was done, never a timing.
find_package(embree 3 REQUIRED)
add_executable(bench_prepare PrepareBench.cpp)
target_link_libraries(bench_prepare PRIVATE plumb_desktop embree)
target_compile_definitions(bench_prepare PRIVATE PLUMB_CLI="$<TARGET_FILE:plumb>")
add_dependencies(bench_prepare plumb)
add_test(NAME bench_prepare COMMAND bench_prepare)
set_tests_properties(bench_prepare PROPERTIES LABELS bench TIMEOUT 900)
