add_subdirectory(model)
add_subdirectory(runner)
add_subdirectory(camera_files)
add_subdirectory(e2e)
