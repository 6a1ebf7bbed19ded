# Benchmarks: they measure speed and memory against references in the same run and print the
# ratios. They check that the work was done, never a timing.
find_package(embree 3 REQUIRED)
add_executable(bench_prepare PrepareBench.cpp)
target_link_libraries(bench_prepare PRIVATE plumb_desktop embree)
target_compile_definitions(bench_prepare PRIVATE PLUMB_CLI="$<TARGET_FILE:plumb>")
add_dependencies(bench_prepare plumb)
add_test(NAME bench_prepare COMMAND bench_prepare)
set_tests_properties(bench_prepare PROPERTIES LABELS bench TIMEOUT 900)

# The PCL peer of `plumb bench registration --peers pcl` (SampleConsensusPrerejective + ICP).
find_package(PCL 1.13 QUIET COMPONENTS common features search kdtree registration)
find_package(nlohmann_json 3 REQUIRED)
if(PCL_FOUND)
  # The peer reports its peak memory as plumb does (ProcessMemory.cpp needs only the C++ library).
  add_executable(bench_pcl_peer peers/PclPeer.cpp ${PROJECT_SOURCE_DIR}/app/core/ProcessMemory.cpp)
  target_include_directories(bench_pcl_peer PRIVATE ${PCL_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/app)
  target_link_libraries(bench_pcl_peer PRIVATE ${PCL_LIBRARIES} nlohmann_json::nlohmann_json)
endif()

# Point-to-model deviation against CloudCompare's C2M (1 M points, the sample apartment).
add_executable(bench_deviation DeviationBench.cpp)
target_link_libraries(bench_deviation PRIVATE plumb_desktop)
add_test(NAME bench_deviation COMMAND bench_deviation)
set_tests_properties(bench_deviation PROPERTIES LABELS bench TIMEOUT 900)

# Fallback registration: QR markers alone against angle and distance, and geometry, QR and
# hybrid on the same simulated sweeps.
add_executable(bench_markers MarkerBench.cpp)
target_link_libraries(bench_markers PRIVATE plumb_desktop)
target_include_directories(bench_markers PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_test(NAME bench_markers COMMAND bench_markers)
set_tests_properties(bench_markers PROPERTIES LABELS bench TIMEOUT 900)
