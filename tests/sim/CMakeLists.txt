omni3d_test(sim_tests
  SOURCES render_test.cpp reflected_rays_test.cpp texture_test.cpp truth_test.cpp scene_io_test.cpp sequence_test.cpp trajectory_test.cpp degrade_test.cpp bad_input_test.cpp wide_angle_test.cpp
  DEPS omni3d_sim opencv_imgproc nlohmann_json::nlohmann_json)
omni3d_test(pov_tests
  SOURCES pov_geometry_test.cpp renderer_agreement_test.cpp
  DEPS omni3d_sim)
