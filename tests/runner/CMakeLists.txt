omni3d_test(runner_tests
  SOURCES runner_test.cpp figure_data_test.cpp pair_figures_test.cpp pareto_test.cpp
  DEPS omni3d_runner)
target_include_directories(runner_tests PRIVATE ${CMAKE_SOURCE_DIR}/runner/src/stages)
# The end-to-end cases run the real command line.
add_dependencies(runner_tests omni3d)
