# omni3d_calib: calibration of one sensor from board views (paper section 3.2, eq 7), its files,
# and board detection over a set of images.
omni3d_library(omni3d_calib
  SOURCES src/initialise.cpp src/refine.cpp src/calibrate.cpp src/calib_files.cpp
          src/view_coverage.cpp src/detect_images.cpp src/physical_calibration.cpp
          src/physical_report.cpp
  DEPS omni3d_board omni3d_costs omni3d_model omni3d_io omni3d_camera_files Ceres::ceres)
