# omni3d_calib: calibration of one sensor from board views (paper section 3.2, eq 7) and of its
# physical model, and the checks of a set of calibration images. It takes views and returns
# reports as data: CALIB.yaml, the corners file and the detection over image files are
# pipelines' (calib_files.h, detect_images.h).
omni3d_library(omni3d_calib
  SOURCES src/initialise.cpp src/refine.cpp src/calibrate.cpp
          src/view_coverage.cpp src/view_checks.cpp src/physical_calibration.cpp
          src/physical_report.cpp
  DEPS omni3d_board omni3d_costs omni3d_model omni3d_io Ceres::ceres)
