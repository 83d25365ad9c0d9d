# front_end_test draws its scenes with tests/slam/synthetic_track.h (hence omni3d_slam).
omni3d_test(features_tests
  SOURCES front_end_test.cpp sift_test.cpp descriptor_distance_test.cpp
  DEPS omni3d_features omni3d_slam omni3d_image opencv_imgcodecs)
