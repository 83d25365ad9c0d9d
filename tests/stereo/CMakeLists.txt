omni3d_test(stereo_tests
  SOURCES absolute_orientation_test.cpp stereo_calibration_test.cpp rig_file_test.cpp
          board_order_test.cpp board_pairs_test.cpp
  DEPS omni3d_stereo opencv_imgcodecs)
omni3d_test(stereo_scenario_tests
  SOURCES paper_scenarios_test.cpp
  DEPS omni3d_runner)
