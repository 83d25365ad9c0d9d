omni3d_test(board_tests
  SOURCES board_pose_test.cpp board_detect_test.cpp checker_box_test.cpp
  DEPS omni3d_board omni3d_calib opencv_imgproc)
omni3d_test(opencv_sb_tests
  SOURCES opencv_sb_test.cpp
  DEPS omni3d_board opencv_imgcodecs opencv_calib3d)
omni3d_test(corner_refine_tests
  SOURCES corner_refine_test.cpp
  DEPS omni3d_board omni3d_sim)
omni3d_test(multi_board_tests
  SOURCES multi_board_test.cpp
  DEPS omni3d_board omni3d_sim)
omni3d_test(corner_refine_realdata_tests
  SOURCES corner_refine_realdata_test.cpp
  DEPS omni3d_board omni3d_calib omni3d_io opencv_imgproc opencv_calib3d)
