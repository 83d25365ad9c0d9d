# omni3d_costs: the unified model's Ceres residuals (paper eq 7), shared by calibration, stereo
# and bundle adjustment, and the one place Ceres' solver options are built.
omni3d_library(omni3d_costs
  SOURCES src/reprojection_cost.cpp src/solver_options.cpp
  DEPS omni3d_model Eigen3::Eigen Ceres::ceres)
