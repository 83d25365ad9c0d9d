omni3d_test(costs_tests
  SOURCES solver_options_test.cpp reprojection_cost_test.cpp
  DEPS omni3d_costs)
