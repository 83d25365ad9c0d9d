# omni3d_slam: the stereo SLAM of paper section 4 (initialisation, bundle adjustment), on bearing
# features from omni3d_features; OpenGV's minimal absolute-pose solvers; Ceres for the BA.
find_package(opengv REQUIRED)
omni3d_library(omni3d_slam
  SOURCES src/absolute_pose.cpp src/motion_essential.cpp src/bundle_adjustment.cpp
          src/stereo_slam.cpp src/sequence_slam.cpp src/pose_graph.cpp src/loop_closure.cpp
          src/odometry.cpp
          src/relocalisation.cpp
  DEPS omni3d_features omni3d_geometry omni3d_costs omni3d_eval omni3d_model omni3d_io Ceres::ceres
  PRIVATE_DEPS opengv)
