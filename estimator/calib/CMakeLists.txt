# omni3d_calib: board model, board pose, calibration of one sensor (paper section 3.2, eq 7).
omni3d_library(omni3d_calib
  SOURCES src/board.cpp src/board_pose.cpp src/reprojection_cost.cpp src/initialise.cpp src/refine.cpp src/calibrate.cpp src/calib_files.cpp src/view_coverage.cpp
  DEPS omni3d_model omni3d_io omni3d_camera_files Ceres::ceres)
