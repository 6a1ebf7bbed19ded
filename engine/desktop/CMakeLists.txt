# Desktop-side engine: model import (web-ifc, assimp), probe ray casting (Embree), pack
# writing, synthetic buildings and exports. Each third-party engine is hidden behind one small
# interface (import/ModelImporter.h, raycast/RayScene.h).
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc objdetect calib3d wechat_qrcode)

add_library(plumb_desktop STATIC
  eval/AdjustedRandIndex.cpp
  eval/RoomTruth.cpp
  eval/WorkspaceScore.cpp
  deviation/ElementReview.cpp
  deviation/ElementSurface.cpp
  deviation/PointDeviation.cpp
  deviation/Tolerances.cpp
  LibraryVersions.cpp
  markers/MarkerPlacement.cpp
  markers/MarkerDetector.cpp
  markers/QrCode.cpp
  export/PlyExport.cpp
  import/AssimpReader.cpp
  import/GazeboWorldReader.cpp
  import/IfcReader.cpp
  import/ModelImporter.cpp
  model/Model.cpp
  pack/PackWriter.cpp
  prep/Louvain.cpp
  prep/ProbeField.cpp
  prep/ShellSampler.cpp
  prep/SitePreparation.cpp
  prep/SitePreparer.cpp
  prep/SpaceContainment.cpp
  prep/SphereDirections.cpp
  prep/VisibilityGraph.cpp
  prep/WorkspaceClustering.cpp
  raycast/RayScene.cpp
  sim/AsBuiltScene.cpp
  sim/LongThrowLut.cpp
  sim/LongThrowNoise.cpp
  sim/PvRenderer.cpp
  sim/DeviceMesh.cpp
  sim/SensorSimulator.cpp
  sim/SimulatedCapture.cpp
  sim/WalkGraph.cpp
  sim/WalkRoute.cpp
  sim/WalkTrajectory.cpp
  sim/WalkSimulator.cpp
  sim/SweepTrajectory.cpp
  sim/CaptureVariety.cpp
  sim/AsBuiltVariety.cpp
  synth/BuildingSynth.cpp
  synth/GlbWriter.cpp
  synth/PlanRaster.cpp
  synth/SynthFitOut.cpp
  synth/SynthRandom.cpp
  synth/TruthWriter.cpp
)
target_include_directories(plumb_desktop PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(plumb_desktop PUBLIC plumb_headset PRIVATE embree assimp::assimp ${OpenCV_LIBS})
target_compile_definitions(plumb_desktop PRIVATE
  PLUMB_SOURCE_IFC_EXPORTER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/import/ifc")
plumb_set_warnings(plumb_desktop)

install(FILES import/ifc/ifc-export.mjs import/ifc/package.json import/ifc/package-lock.json
        DESTINATION share/plumb/ifc OPTIONAL)
install(DIRECTORY import/ifc/node_modules DESTINATION share/plumb/ifc OPTIONAL)
