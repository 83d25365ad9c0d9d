# omni3d_pipelines: what the commands and the scenario stages run from end to end, on files,
# sequences and devices (as COLMAP's controllers/): the estimator's libraries take data and do no
# file I/O; this layer reads their inputs and writes their outputs. One source per line.
omni3d_library(omni3d_pipelines
  SOURCES
    src/calib_files.cpp
    src/calibrate.cpp
    src/calibrate_physical.cpp
    src/calibrate_live.cpp
    src/calibration_reports.cpp
    src/capture.cpp
    src/detect_images.cpp
    src/odometry_file.cpp
    src/pose_lines.cpp
    src/slam_map_file.cpp
    src/slam.cpp
    src/slam_run.cpp
    src/stereo_calibrate.cpp
    src/trajectory_files.cpp
    src/tum.cpp
    src/stereo_calib_file.cpp
  DEPS
    omni3d_calib_report
    omni3d_slam
    omni3d_features
    omni3d_stereo
    omni3d_calib
    omni3d_camera_files
    omni3d_board
    omni3d_image
    omni3d_capture
    omni3d_eval
    omni3d_model
    omni3d_io
  PRIVATE_DEPS
    opencv_core
    nlohmann_json::nlohmann_json
)
