add_subdirectory(model)
add_subdirectory(calib)
add_subdirectory(board)
