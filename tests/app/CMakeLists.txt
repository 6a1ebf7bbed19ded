find_package(Qt5 5.15 REQUIRED COMPONENTS Core)
plumb_test(app_cli_test integration SOURCES cli/CliTest.cpp cli/CliWalkTest.cpp LIBS Qt5::Core plumb_report)
add_dependencies(app_cli_test plumb)
plumb_test(app_bcf_test unit
  SOURCES report/BcfTest.cpp report/BcfConvertTest.cpp report/CoordinatorBcfTest.cpp
  LIBS plumb_report)
# Plumb's BCF read by the web readers pinned in report/bcf-readers (node; tools/setup.sh).
plumb_test(app_bcf_readers_test integration SOURCES report/BcfReadersTest.cpp
  LIBS Qt5::Core plumb_report)
add_dependencies(app_bcf_readers_test plumb)
plumb_test(app_bcf_round_trip_test integration SOURCES report/BcfRoundTripTest.cpp
  LIBS Qt5::Core plumb_report)
add_dependencies(app_bcf_round_trip_test plumb)
plumb_test(app_report_test unit
  SOURCES report/ReviewPresentationTest.cpp report/ReviewExportTest.cpp LIBS plumb_report)
plumb_test(app_service_path_test unit
  SOURCES service/LocalStatePathTest.cpp service/LoginThrottleTest.cpp LIBS plumb_service)
plumb_test(app_device_link_test integration SOURCES device/DeviceLinkTest.cpp LIBS plumb_device)
add_dependencies(app_device_link_test plumb plumb-headset)
# Its attack and cut cases, and a pull beside a planted link, are part of ctest -L fault.
set_property(TEST app_device_link_test APPEND PROPERTY LABELS fault)
target_compile_definitions(app_device_link_test PRIVATE PLUMB_HEADSET="$<TARGET_FILE:plumb-headset>")

# Plumb Studio's GUI tests: the real main window under Xvfb (VTK cannot render on Qt's
# offscreen platform). Screenshots go to test-artifacts/studio in the build folder.
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
add_executable(app_studio_test studio/StudioTest.cpp)
set_target_properties(app_studio_test PROPERTIES AUTOMOC ON)
target_link_libraries(app_studio_test PRIVATE plumb_studio Qt5::Test)
target_compile_definitions(app_studio_test PRIVATE
  PLUMB_CLI="$<TARGET_FILE:plumb>"
  PLUMB_HEADSET="$<TARGET_FILE:plumb-headset>"
  PLUMB_ARTIFACT_DIR="${CMAKE_BINARY_DIR}/test-artifacts/studio")
plumb_set_warnings(app_studio_test)
add_dependencies(app_studio_test plumb plumb-headset)
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME app_studio_test
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:app_studio_test>)
set_tests_properties(app_studio_test PROPERTIES LABELS gui TIMEOUT 900)
add_test(NAME app_translations_test COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-translations.sh)
set_tests_properties(app_translations_test PROPERTIES LABELS unit)
plumb_test(app_site_project_test unit SOURCES core/SiteProjectTest.cpp LIBS plumb_app_core)
plumb_test(app_core_test unit SOURCES core/ParameterCatalogTest.cpp LIBS plumb_app_core)
plumb_test(app_site_document_test unit SOURCES studio/SiteDocumentTest.cpp LIBS plumb_studio_document)
plumb_test(app_nudged_pose_test unit SOURCES core/NudgedPoseTest.cpp LIBS plumb_app_core)
plumb_test(app_alignment_feedback_test unit SOURCES core/AlignmentFeedbackTest.cpp
  LIBS plumb_app_core)
plumb_test(app_pose_file_test unit SOURCES core/PoseFileTest.cpp LIBS plumb_app_core)
plumb_test(app_registration_bench_test unit SOURCES core/RegistrationBenchTest.cpp
  LIBS plumb_app_core)
plumb_test(app_workspace_edits_test unit SOURCES core/WorkspaceEditsTest.cpp LIBS plumb_app_core)
plumb_test(app_session_timeline_test unit SOURCES core/SessionTimelineTest.cpp LIBS plumb_app_core)
plumb_test(app_markers_test unit SOURCES core/MarkersTest.cpp LIBS plumb_report)
# The fault-injection suite of the headset service (ctest -L fault). As root it runs in a
# private mount namespace, where it mounts the small tmpfs of its full-disk case.
plumb_test(app_service_fault_test fault SOURCES service/ServiceFaultTest.cpp
  LIBS plumb_service plumb_desktop)
add_dependencies(app_service_fault_test plumb-headset)
target_compile_definitions(app_service_fault_test PRIVATE PLUMB_HEADSET="$<TARGET_FILE:plumb-headset>")
find_package(PkgConfig REQUIRED)
pkg_check_modules(TEST_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(OpenSSL REQUIRED)
target_link_libraries(app_service_fault_test PRIVATE PkgConfig::TEST_HTTPLIB OpenSSL::SSL OpenSSL::Crypto)
plumb_test(app_multipart_reader_test unit SOURCES service/MultipartReaderTest.cpp
  LIBS plumb_portal)
# The headset service's HTTP server under connections that abuse it (idle, slow, floods).
plumb_test(app_service_connections_test fault SOURCES service/ServiceConnectionsTest.cpp)
add_dependencies(app_service_connections_test plumb-headset)
target_compile_definitions(app_service_connections_test PRIVATE
  PLUMB_HEADSET="$<TARGET_FILE:plumb-headset>")
target_link_libraries(app_service_connections_test PRIVATE PkgConfig::TEST_HTTPLIB OpenSSL::SSL
  OpenSSL::Crypto)
set_tests_properties(app_service_fault_test PROPERTIES COMMAND
  "sh;-c;if [ \"$(id -u)\" = 0 ]; then exec unshare -m --propagation private \"$0\"; else exec \"$0\"; fi;$<TARGET_FILE:app_service_fault_test>")
