omni3d_test(slam_tests
  SOURCES absolute_pose_test.cpp motion_essential_test.cpp bundle_adjustment_test.cpp
          stereo_slam_test.cpp pose_graph_test.cpp sequence_slam_test.cpp odometry_test.cpp
          relocalisation_test.cpp physical_slam_test.cpp
  DEPS omni3d_slam omni3d_features omni3d_eval omni3d_image opencv_imgcodecs)
