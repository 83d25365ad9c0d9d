omni3d_test(eval_tests SOURCES trajectory_metrics_test.cpp evaluation_test.cpp DEPS omni3d_eval)
