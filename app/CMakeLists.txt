find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Network)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)

# Functions shared by the command line and (later) Plumb Studio: every job the GUI runs is one
# of these, so no logic lives only in a widget.
add_library(plumb_app_core STATIC
  core/ErrorText.cpp
  core/IcpAblation.cpp
  core/ParameterCatalog.cpp
  core/PrepareJob.cpp
  core/ProcessMemory.cpp
  core/RegisterJob.cpp
  core/WalkJob.cpp
  core/WalkBench.cpp
  core/WalkReviewJob.cpp
  core/PoseFile.cpp
  core/ReviewJob.cpp
  core/SessionInfo.cpp
  core/SessionReplay.cpp
  core/RegistrationBench.cpp
  core/SessionTimeline.cpp
  core/AlignmentFeedback.cpp
  core/PackMarkers.cpp
  core/MarkerReplay.cpp
  core/SimulateJob.cpp
  core/SiteProject.cpp
  core/SynthJob.cpp
  core/WorkspaceEdits.cpp
  core/WholeBuildingAblation.cpp
)
target_include_directories(plumb_app_core PUBLIC ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(plumb_app_core PUBLIC plumb_desktop Qt5::Core)
target_compile_definitions(plumb_app_core PUBLIC PLUMB_VERSION_STRING="${PROJECT_VERSION}")
plumb_set_warnings(plumb_app_core)

# Reports of a review: BCF (zip through minizip), PDF (QPdfWriter) and the software-rendered
# snapshots both carry. Needs Qt's GUI module but no display (the offscreen platform).
add_library(plumb_report STATIC
  report/Bcf.cpp
  report/BcfConvert.cpp
  report/BcfExtensions.cpp
  report/BcfMerge.cpp
  report/BcfMarkupConvert.cpp
  report/BcfUpdate.cpp
  report/BcfViewpointConvert.cpp
  report/CoordinatorBcf.cpp
  report/SiteTopics.cpp
  report/AtomicPdf.cpp
  report/MarkerSheet.cpp
  report/ReviewFindings.cpp
  report/ReviewExport.cpp
  report/ReviewPdf.cpp
  report/ReviewPresentation.cpp
  report/Snapshot.cpp
  report/XmlTree.cpp
  report/Zip.cpp
)
target_link_libraries(plumb_report PUBLIC plumb_app_core Qt5::Gui PRIVATE PkgConfig::MINIZIP)
plumb_set_warnings(plumb_report)

# plumb-headset: the headset app's behaviour (pack activation, status, scripted sessions) behind
# an emulated Windows Device Portal. The portal (its HTTP server, libmicrohttpd behind
# service/HttpServer.h, and the file API on top) is a library of its own, so that a fuzz target
# can take it without the app. libmicrohttpd and OpenSSL stay inside service/.
pkg_check_modules(MICROHTTPD REQUIRED IMPORTED_TARGET libmicrohttpd)
find_package(OpenSSL REQUIRED)
add_library(plumb_portal STATIC
  service/HttpServer.cpp
  service/LocalStatePath.cpp
  service/LoginThrottle.cpp
  service/MultipartReader.cpp
  service/PortalAnswers.cpp
  service/PortalServer.cpp
  service/PortalUpload.cpp
)
target_include_directories(plumb_portal PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(plumb_portal PUBLIC plumb_headset PRIVATE PkgConfig::MICROHTTPD
                      OpenSSL::Crypto)
plumb_set_warnings(plumb_portal)
add_library(plumb_service STATIC
  service/DeviceCertificate.cpp
  service/EngineCalls.cpp
  service/HeadsetApp.cpp
  service/HeadsetStatus.cpp
)
target_link_libraries(plumb_service PUBLIC plumb_app_core plumb_portal PRIVATE OpenSSL::SSL
                      OpenSSL::Crypto)
plumb_set_warnings(plumb_service)
add_executable(plumb-headset service/main.cpp)
target_link_libraries(plumb-headset PRIVATE plumb_service)
plumb_set_warnings(plumb-headset)
install(TARGETS plumb-headset RUNTIME DESTINATION bin)

# The desktop's side of the link to a headset: device profiles, the Device Portal client (Qt
# Network, TLS pinned by fingerprint), and push / pull / sessions on top of it.
add_library(plumb_device STATIC
  device/DeviceLink.cpp
  device/DeviceProfiles.cpp
  device/PortalClient.cpp
)
target_link_libraries(plumb_device PUBLIC plumb_app_core Qt5::Network)
plumb_set_warnings(plumb_device)

add_executable(plumb
  cli/main.cpp
  cli/Arguments.cpp
  cli/BenchCommand.cpp
  cli/BenchWalkCommand.cpp
  cli/CliSupport.cpp
  cli/Command.cpp
  cli/CommandList.cpp
  cli/CommandSpec.cpp
  cli/CommonOptions.cpp
  cli/DemoCommand.cpp
  cli/DeviceCommand.cpp
  cli/ExportCommand.cpp
  cli/InspectCommand.cpp
  cli/MarkersCommand.cpp
  cli/PrepareCommand.cpp
  cli/RegisterCommand.cpp
  cli/ReviewCommand.cpp
  cli/SessionCommand.cpp
  cli/SimulateCommand.cpp
  cli/SynthCommand.cpp
)
target_link_libraries(plumb PRIVATE plumb_app_core plumb_report plumb_device)
target_compile_definitions(plumb PRIVATE
  PLUMB_PEER_SCRIPT="${PROJECT_SOURCE_DIR}/tests/bench/peers/open3d_registration.py"
  PLUMB_PCL_PEER="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/bench_pcl_peer")

plumb_set_warnings(plumb)
install(TARGETS plumb RUNTIME DESTINATION bin)

# plumb-studio: the desktop application (Qt Widgets + VTK). Its code is a library so that the
# GUI tests drive the real main window.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets LinguistTools)
find_package(VTK 9 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 RenderingAnnotation
             RenderingFreeType InteractionStyle FiltersGeneral CommonCore CommonDataModel
             IOImage)
set(PLUMB_TRANSLATIONS
  ${PROJECT_SOURCE_DIR}/translations/plumb_es.ts
  ${PROJECT_SOURCE_DIR}/translations/plumb_de.ts)
set_source_files_properties(${PLUMB_TRANSLATIONS} PROPERTIES OUTPUT_LOCATION
                            ${CMAKE_CURRENT_BINARY_DIR}/translations)
qt5_add_translation(PLUMB_QM_FILES ${PLUMB_TRANSLATIONS})
set(PLUMB_QM_QRC ${CMAKE_CURRENT_BINARY_DIR}/translations.qrc)
file(WRITE ${PLUMB_QM_QRC} "<RCC><qresource prefix=\"/\">\n")
foreach(qm plumb_es.qm plumb_de.qm)
  file(APPEND ${PLUMB_QM_QRC} "  <file>translations/${qm}</file>\n")
endforeach()
file(APPEND ${PLUMB_QM_QRC} "</qresource></RCC>\n")
set_source_files_properties(${PLUMB_QM_QRC} PROPERTIES OBJECT_DEPENDS "${PLUMB_QM_FILES}")
qt5_add_resources(PLUMB_STUDIO_RESOURCES ${PROJECT_SOURCE_DIR}/resources/plumb.qrc ${PLUMB_QM_QRC})

# What Studio has open (SiteDocument), without widgets or VTK: a unit test drives it.
add_library(plumb_studio_document STATIC studio/document/SiteDocument.cpp)
set_target_properties(plumb_studio_document PROPERTIES AUTOMOC ON)
target_link_libraries(plumb_studio_document PUBLIC plumb_app_core)
plumb_set_warnings(plumb_studio_document)

add_library(plumb_studio STATIC
  studio/BackgroundTask.cpp
  studio/DeviationHistogram.cpp
  studio/DeviceWork.cpp
  studio/DevicesPanel.cpp
  studio/Dialogs.cpp
  studio/MainWindow.cpp
  studio/MainWindowMenus.cpp
  studio/ReviewWork.cpp
  studio/TaskRunner.cpp
  studio/TopicsPanel.cpp
  studio/WorkspaceWork.cpp
  studio/Language.cpp
  studio/ModelTreePanel.cpp
  studio/PackPanel.cpp
  studio/ReviewPanel.cpp
  studio/SceneView.cpp
  ${PLUMB_STUDIO_RESOURCES}
)
set_target_properties(plumb_studio PROPERTIES AUTOMOC ON)
target_link_libraries(plumb_studio PUBLIC plumb_studio_document plumb_report plumb_device Qt5::Widgets
                      ${VTK_LIBRARIES})
plumb_set_warnings(plumb_studio)
vtk_module_autoinit(TARGETS plumb_studio MODULES ${VTK_LIBRARIES})
add_executable(plumb-studio studio/main.cpp)
target_link_libraries(plumb-studio PRIVATE plumb_studio)
plumb_set_warnings(plumb-studio)
install(TARGETS plumb-studio RUNTIME DESTINATION bin)
install(FILES ${PROJECT_SOURCE_DIR}/resources/plumb-studio.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/plumb.svg
        DESTINATION share/icons/hicolor/scalable/apps RENAME plumb-studio.svg)
