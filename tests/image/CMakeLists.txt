omni3d_test(image_tests
  SOURCES image_test.cpp
  DEPS omni3d_image omni3d_board opencv_imgproc)
