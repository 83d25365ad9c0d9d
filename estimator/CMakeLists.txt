add_subdirectory(model)
add_subdirectory(camera_files)
add_subdirectory(calib)
