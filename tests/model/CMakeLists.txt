omni3d_test(model_tests
  SOURCES hyperbolic_mirror_test.cpp unified_camera_test.cpp unified_camera_jet_test.cpp
          physical_camera_test.cpp
  DEPS omni3d_model Ceres::ceres)
