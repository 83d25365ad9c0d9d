# omni3d_board: the checkerboard (BoardSpec), its detection in raw omnidirectional images and its
# pose seen by one sensor of known intrinsics.
omni3d_library(omni3d_board
  SOURCES src/board.cpp src/board_pose.cpp src/pose_sampling.cpp src/views.cpp src/checker_box.cpp src/board_detect.cpp
          src/corner_refine.cpp src/multi_board.cpp src/opencv_sb.cpp
  DEPS omni3d_image omni3d_costs omni3d_model omni3d_io opencv_core Ceres::ceres Threads::Threads
  PRIVATE_DEPS opencv_imgproc opencv_calib3d)
