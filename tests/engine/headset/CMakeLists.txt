plumb_test(headset_sha256_test unit SOURCES Sha256Test.cpp LIBS plumb_headset)
plumb_test(headset_radius_grid_test unit SOURCES RadiusGridTest.cpp LIBS plumb_headset)
plumb_test(headset_voxel_test unit SOURCES VoxelDecimationTest.cpp LIBS plumb_headset)
plumb_test(headset_normals_test unit SOURCES NormalsTest.cpp LIBS plumb_headset)
plumb_test(headset_includes_test unit SOURCES HeadsetIncludesTest.cpp)

# The headset FPFH is checked number for number against PCL's FPFHEstimation (the reference).
find_package(PCL 1.13 QUIET COMPONENTS common features search kdtree io)
if(PCL_FOUND)
  plumb_test(headset_fpfh_pcl_test unit SOURCES FpfhPclTest.cpp LIBS plumb_headset ${PCL_LIBRARIES})
  target_include_directories(headset_fpfh_pcl_test PRIVATE ${PCL_INCLUDE_DIRS})
else()
  message(WARNING "PCL not found: the FPFH reference test is not built")
endif()
