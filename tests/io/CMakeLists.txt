omni3d_test(io_tests
  SOURCES output_path_test.cpp staging_dir_test.cpp config_test.cpp limits_test.cpp sequence_test.cpp
  DEPS omni3d_io)
