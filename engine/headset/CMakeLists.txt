# The headset part of the engine: capture fusion, features, registration, pack reading and
# session recording. It must build for a headset: the standard library, Eigen, TBB and small
# header-only libraries only. plumb_check_headset_target() enforces it at configure time.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_library(plumb_headset STATIC
  capture/Recording.cpp
  capture/RecordingText.cpp
  capture/PvStream.cpp
  capture/StreamRecorderTar.cpp
  capture/ScanFusion.cpp
  common/AtomicFile.cpp
  common/Crc32.cpp
  common/Error.cpp
  common/Sha256.cpp
  common/UtcTime.cpp
  features/EdgeAwareDecimation.cpp
  features/Fpfh.cpp
  features/Normals.cpp
  markers/Marker.cpp
  markers/MarkerPose.cpp
  markers/HybridRegistration.cpp
  pack/PackReader.cpp
  registration/FeatureCloud.cpp
  registration/FeatureIndex.cpp
  registration/Icp.cpp
  registration/Decision.cpp
  registration/PoseRefiner.cpp
  registration/PoseSeparation.cpp
  registration/Ransac.cpp
  registration/RefinementStages.cpp
  registration/Registration.cpp
  registration/RegistrationFrames.cpp
  registration/RegistrationOptions.cpp
  registration/ScanPreparation.cpp
  registration/Scoring.cpp
  registration/SearchStages.cpp
  registration/WorkspaceIndex.cpp
  session/SessionLog.cpp
  session/SessionManifest.cpp
  spatial/RadiusGrid.cpp
  spatial/VoxelDecimation.cpp
)
target_include_directories(plumb_headset PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(plumb_headset PUBLIC Eigen3::Eigen TBB::tbb nlohmann_json::nlohmann_json
                                           Threads::Threads)
plumb_set_warnings(plumb_headset)
plumb_check_headset_target(plumb_headset)
