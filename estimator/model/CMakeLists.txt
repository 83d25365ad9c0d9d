# omni3d_model: the leaf library every other module shares (paper section 3.1).
omni3d_library(omni3d_model
  SOURCES src/hyperbolic_mirror.cpp src/physical_camera.cpp
  DEPS Eigen3::Eigen)
