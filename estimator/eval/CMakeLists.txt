# omni3d_eval: trajectory metrics (alignment, ATE, RPE, drift), pure maths on trajectories given as
# data (their files, TUM, EuRoC CSV and KITTI poses: pipelines/trajectory_files.h).
omni3d_library(omni3d_eval
  SOURCES src/trajectory_metrics.cpp src/evaluation.cpp
  DEPS omni3d_model omni3d_io Eigen3::Eigen)
