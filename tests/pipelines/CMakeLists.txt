omni3d_test(pipelines_tests
  SOURCES
    calibrate_test.cpp
    epipolar_test.cpp
    eval_report_test.cpp
    odometry_file_test.cpp
    render_test.cpp
    scene_selection_test.cpp
    slam_command_test.cpp
    slam_test.cpp
    stereo_calibrate_test.cpp
    trajectory_files_test.cpp
    tum_test.cpp
    stereo_calib_file_test.cpp
  DEPS omni3d_pipelines omni3d_io)
