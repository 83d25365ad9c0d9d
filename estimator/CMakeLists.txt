add_subdirectory(model)
add_subdirectory(camera_files)
