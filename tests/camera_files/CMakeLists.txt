omni3d_test(camera_files_tests
  SOURCES camera_files_test.cpp
  DEPS omni3d_camera_files opencv_ccalib)
