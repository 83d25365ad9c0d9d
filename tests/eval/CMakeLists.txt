omni3d_test(eval_tests SOURCES trajectory_metrics_test.cpp tum_test.cpp trajectory_files_test.cpp
  evaluation_test.cpp DEPS omni3d_eval)
