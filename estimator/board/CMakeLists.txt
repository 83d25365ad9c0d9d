# omni3d_board: mirror circle and checkerboard detection in raw omnidirectional images.
omni3d_library(omni3d_board
  SOURCES src/mirror_circle.cpp src/views.cpp src/board_detect.cpp src/corner_refine.cpp
          src/detect_images.cpp src/multi_board.cpp
  DEPS omni3d_calib omni3d_io opencv_core Threads::Threads
  PRIVATE_DEPS opencv_imgproc opencv_calib3d)
