find_package(Qt5 5.15 REQUIRED COMPONENTS Core)
plumb_test(app_cli_test integration SOURCES CliTest.cpp LIBS Qt5::Core plumb_report)
add_dependencies(app_cli_test plumb)
plumb_test(app_bcf_test unit SOURCES BcfTest.cpp LIBS plumb_report)
