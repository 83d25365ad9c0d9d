omni3d_test(pov_tests
  SOURCES pov_geometry_test.cpp renderer_agreement_test.cpp
  DEPS omni3d_sim)
