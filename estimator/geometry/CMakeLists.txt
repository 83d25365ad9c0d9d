# omni3d_geometry: epipolar geometry on the sphere, generic RANSAC, triangulation (paper 4.1).
omni3d_library(omni3d_geometry
  SOURCES src/essential.cpp src/triangulation.cpp src/epipolar_curve.cpp src/ray_triangulation.cpp
  DEPS omni3d_model omni3d_io Eigen3::Eigen)
