omni3d_test(io_tests
  SOURCES config_test.cpp limits_test.cpp
  DEPS omni3d_io)
