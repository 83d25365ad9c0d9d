# omni3d_eval: trajectory metrics (alignment, ATE, RPE, drift), pure maths, and the TUM text format.
omni3d_library(omni3d_eval
  SOURCES src/trajectory_metrics.cpp src/tum.cpp
  DEPS omni3d_model omni3d_io Eigen3::Eigen)
