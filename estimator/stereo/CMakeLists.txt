# omni3d_stereo: relative pose of the two sensors from boards (paper section 3.3, eqs 8-9) and
# its joint Ceres refinement; the same with the physical (non-central) model, board poses by
# OpenGV's UPnP for non-central cameras.
find_package(opengv REQUIRED)
omni3d_library(omni3d_stereo
  SOURCES src/absolute_orientation.cpp src/stereo_calibration.cpp
          src/board_pairs.cpp src/board_order.cpp
          src/physical_stereo.cpp
  DEPS omni3d_board omni3d_calib omni3d_costs omni3d_model omni3d_io omni3d_geometry
       Ceres::ceres
  PRIVATE_DEPS opengv)
