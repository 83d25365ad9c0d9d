# omni3d_eval: trajectory metrics (alignment, ATE, RPE, drift), pure maths, and the trajectory
# text formats (TUM, EuRoC CSV, KITTI poses).
omni3d_library(omni3d_eval
  SOURCES src/trajectory_metrics.cpp src/evaluation.cpp src/tum.cpp src/trajectory_files.cpp
          src/pose_lines.cpp
  DEPS omni3d_model omni3d_io Eigen3::Eigen)
