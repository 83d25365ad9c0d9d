omni3d_test(geometry_tests
  SOURCES ransac_test.cpp essential_test.cpp triangulation_test.cpp epipolar_curve_test.cpp
          ray_triangulation_test.cpp
  DEPS omni3d_geometry)
