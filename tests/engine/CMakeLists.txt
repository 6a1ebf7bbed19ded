add_subdirectory(headset)
add_subdirectory(desktop)
add_subdirectory(integration)
