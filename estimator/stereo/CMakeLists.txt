# omni3d_stereo: relative pose of the two sensors from boards (paper section 3.3, eqs 8-9) and
# its joint Ceres refinement.
omni3d_library(omni3d_stereo
  SOURCES src/absolute_orientation.cpp src/stereo_calibration.cpp src/rig_file.cpp
          src/board_pairs.cpp src/board_order.cpp
  DEPS omni3d_board omni3d_calib omni3d_costs omni3d_camera_files omni3d_model omni3d_io Ceres::ceres)
