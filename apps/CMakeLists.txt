# The omni3d command line: one file per subcommand (cmd_<name>.cpp), registered in main.cpp.
add_executable(omni3d main.cpp)
target_link_libraries(omni3d PRIVATE omni3d_runner CLI11::CLI11)
