find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui)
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
  core/ReviewJob.cpp
  core/SessionInfo.cpp
  core/SessionReplay.cpp
  core/RegistrationBench.cpp
  core/SimulateJob.cpp
  core/SynthJob.cpp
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
  report/ReviewFindings.cpp
  report/ReviewPdf.cpp
  report/Snapshot.cpp
  report/XmlTree.cpp
  report/Zip.cpp
)
target_link_libraries(plumb_report PUBLIC plumb_app_core Qt5::Gui PRIVATE PkgConfig::MINIZIP)
plumb_set_warnings(plumb_report)

add_executable(plumb
  cli/main.cpp
  cli/BenchCommand.cpp
  cli/CliSupport.cpp
  cli/DemoCommand.cpp
  cli/ExportCommand.cpp
  cli/InspectCommand.cpp
  cli/PrepareCommand.cpp
  cli/RegisterCommand.cpp
  cli/ReviewCommand.cpp
  cli/SessionCommand.cpp
  cli/SimulateCommand.cpp
  cli/SynthCommand.cpp
)
target_link_libraries(plumb PRIVATE plumb_app_core plumb_report)
target_compile_definitions(plumb PRIVATE
  PLUMB_PEER_SCRIPT="${PROJECT_SOURCE_DIR}/tests/bench/peers/open3d_registration.py"
  PLUMB_PCL_PEER="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/bench_pcl_peer")

plumb_set_warnings(plumb)
install(TARGETS plumb RUNTIME DESTINATION bin)
