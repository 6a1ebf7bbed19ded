plumb_test(headset_sha256_test unit SOURCES common/Sha256Test.cpp common/UtcTimeTest.cpp
  common/WorkCountTest.cpp
  LIBS plumb_headset)
plumb_test(headset_radius_grid_test unit SOURCES spatial/RadiusGridTest.cpp LIBS plumb_headset)
plumb_test(headset_voxel_test unit SOURCES spatial/VoxelDecimationTest.cpp LIBS plumb_headset)
plumb_test(headset_normals_test unit SOURCES features/NormalsTest.cpp LIBS plumb_headset)
plumb_test(headset_recording_test unit
  SOURCES capture/RecordingTest.cpp capture/RecordingWriterTest.cpp LIBS plumb_headset)
# The frame-by-frame reader; its sparse-archive and lying-entry cases are hardening cases too.
plumb_test(headset_recording_reader_test unit SOURCES capture/RecordingReaderTest.cpp
  LIBS plumb_headset)
set_property(TEST headset_recording_reader_test APPEND PROPERTY LABELS fault)
plumb_test(headset_capture_guidance_test unit SOURCES capture/CaptureGuidanceTest.cpp LIBS plumb_headset)
# Mesh captures: OBJ and PLY as devices export them; their lying and cut files are fault cases.
plumb_test(headset_mesh_capture_test unit SOURCES capture/MeshCaptureTest.cpp LIBS plumb_headset)
set_property(TEST headset_mesh_capture_test APPEND PROPERTY LABELS fault)
plumb_test(headset_includes_test unit SOURCES HeadsetIncludesTest.cpp)

# The headset FPFH is checked number for number against PCL's FPFHEstimation (the reference).
# PCL is a desktop library: not in a headset-only build.
if(NOT PLUMB_HEADSET_ONLY)
  find_package(PCL 1.13 QUIET COMPONENTS common features search kdtree io)
endif()
if(PLUMB_HEADSET_ONLY)
  message(STATUS "Headset only: the FPFH reference test against PCL is built on the desktop")
elseif(PCL_FOUND)
  plumb_test(headset_fpfh_pcl_test unit SOURCES features/FpfhPclTest.cpp LIBS plumb_headset ${PCL_LIBRARIES})
  target_include_directories(headset_fpfh_pcl_test PRIVATE ${PCL_INCLUDE_DIRS})
else()
  message(WARNING "PCL not found: the FPFH reference test is not built")
endif()
plumb_test(headset_registration_core_test unit SOURCES registration/RegistrationCoreTest.cpp LIBS plumb_headset)
plumb_test(headset_scoring_test unit SOURCES registration/ScoringTest.cpp LIBS plumb_headset)
plumb_test(headset_feature_index_test unit SOURCES registration/FeatureIndexTest.cpp LIBS plumb_headset)
plumb_test(headset_session_log_test unit SOURCES session/SessionLogTest.cpp LIBS plumb_headset)
# Its link case is one of the fault-injection suite's (ctest -L fault).
set_property(TEST headset_session_log_test APPEND PROPERTY LABELS fault)
plumb_test(headset_marker_pose_test unit SOURCES markers/MarkerPoseTest.cpp LIBS plumb_headset)
plumb_test(headset_registration_rules_test unit
  SOURCES registration/DecisionTest.cpp registration/PoseSeparationTest.cpp
          registration/WalkOdometryTest.cpp registration/DriftTrendTest.cpp
          registration/RegistrationFramesTest.cpp registration/ScanStructureTest.cpp
          registration/WorkspaceBaseCacheTest.cpp
  LIBS plumb_headset)
# The engine as a device app calls it gives the host CLI's answers (under qemu-user in the
# arm64 build: the host's CLI writes the site and registers it first).
plumb_test(headset_cross_target_registration_test integration
  SOURCES registration/CrossTargetRegistrationTest.cpp LIBS plumb_headset)

# The C API's ABI check: a C99 program against plumb/plumb.h alone, linked with the engine.
add_executable(headset_c_api_test api/PlumbApiCTest.c)
set_target_properties(headset_c_api_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                    C_EXTENSIONS OFF LINKER_LANGUAGE CXX)
target_compile_options(headset_c_api_test PRIVATE -Wall -Wextra -pedantic-errors -Werror)
target_include_directories(headset_c_api_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/headset/include)
target_link_libraries(headset_c_api_test PRIVATE plumb_headset m)
add_test(NAME headset_c_api_test
         COMMAND headset_c_api_test ${CMAKE_CURRENT_BINARY_DIR}/c-api-test-session.log)
set_tests_properties(headset_c_api_test PROPERTIES LABELS "unit;${PLUMB_TARGET_LABELS}" TIMEOUT 60)
