add_subdirectory(headset)
add_subdirectory(desktop)
