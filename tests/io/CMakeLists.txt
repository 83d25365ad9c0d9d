omni3d_test(io_tests
  SOURCES sequence_test.cpp
  DEPS omni3d_io)
