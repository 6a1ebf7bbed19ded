find_package(Qt5 5.15 REQUIRED COMPONENTS Core)
plumb_test(app_cli_test integration SOURCES CliTest.cpp LIBS Qt5::Core)
add_dependencies(app_cli_test plumb)
