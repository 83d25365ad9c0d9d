omni3d_test(runner_tests
  SOURCES runner_test.cpp
  DEPS omni3d_runner)
# The end-to-end cases run the real command line.
add_dependencies(runner_tests omni3d)
