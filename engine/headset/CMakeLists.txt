# The headset part of the engine: capture fusion, features, registration, pack reading and
# session recording. It must build for a headset: the standard library, Eigen, TBB and small
# header-only libraries only. plumb_check_headset_target() enforces it at configure time.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_library(plumb_headset STATIC
  api/ApiCapture.cpp
  api/ApiLibrary.cpp
  api/ApiPack.cpp
  api/ApiRegistration.cpp
  api/ApiSessionLog.cpp
  api/ApiWalk.cpp
  capture/Recording.cpp
  capture/RecordingWriter.cpp
  capture/RecordingText.cpp
  capture/RecordingReader.cpp
  capture/ByteSource.cpp
  capture/PvStream.cpp
  capture/StreamRecorderTar.cpp
  capture/ScanFusion.cpp
  capture/PosedFusion.cpp
  capture/CaptureGuidance.cpp
  capture/MeshCapture.cpp
  capture/ObjMesh.cpp
  capture/PlyMesh.cpp
  common/AtomicFile.cpp
  common/Crc32.cpp
  common/Error.cpp
  common/Sha256.cpp
  common/UtcTime.cpp
  common/WorkCount.cpp
  features/EdgeAwareDecimation.cpp
  features/Fpfh.cpp
  features/Normals.cpp
  markers/Marker.cpp
  markers/MarkerPose.cpp
  markers/HybridRegistration.cpp
  pack/PackReader.cpp
  registration/FeatureCloud.cpp
  registration/FeatureIndex.cpp
  registration/ElementOutliers.cpp
  registration/Icp.cpp
  registration/Decision.cpp
  registration/PoseRefiner.cpp
  registration/PoseSeparation.cpp
  registration/PriorSearch.cpp
  registration/Ransac.cpp
  registration/RefinementStages.cpp
  registration/RoomLocator.cpp
  registration/RoomSlides.cpp
  registration/Registration.cpp
  registration/RegistrationFrames.cpp
  registration/RegistrationOptions.cpp
  registration/ScanPreparation.cpp
  registration/ScanStructure.cpp
  registration/Scoring.cpp
  registration/ViewedDirections.cpp
  registration/ScanDepthMap.cpp
  registration/Twins.cpp
  registration/DriftTrend.cpp
  registration/WalkOdometry.cpp
  registration/WalkRefinement.cpp
  registration/WalkRegistration.cpp
  registration/WalkTracker.cpp
  registration/SearchStages.cpp
  registration/WorkspaceIndex.cpp
  session/SessionLog.cpp
  session/SessionManifest.cpp
  session/RegistrationRecords.cpp
  spatial/RadiusGrid.cpp
  spatial/VoxelDecimation.cpp
)
# The headset's include root holds only `headset/`: a headset source cannot include a desktop
# or app header ("desktop/...", "core/..."), because none is under its root.
set(PLUMB_HEADSET_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/include-roots/headset)
file(MAKE_DIRECTORY ${PLUMB_HEADSET_INCLUDE_ROOT})
if(NOT EXISTS ${PLUMB_HEADSET_INCLUDE_ROOT}/headset)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${PLUMB_HEADSET_INCLUDE_ROOT}/headset SYMBOLIC)
endif()
# The C API's header is included as <plumb/plumb.h> (include/plumb/plumb.h): a device app needs
# that folder alone.
target_include_directories(plumb_headset PUBLIC ${PLUMB_HEADSET_INCLUDE_ROOT}
                                                ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(plumb_headset PUBLIC Eigen3::Eigen TBB::tbb nlohmann_json::nlohmann_json
                                           Threads::Threads)
plumb_set_warnings(plumb_headset)
plumb_check_headset_target(plumb_headset)
