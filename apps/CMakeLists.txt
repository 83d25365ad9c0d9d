# The omni3d command line: one file per subcommand (cmd_<name>.cpp), registered in main.cpp.
add_executable(omni3d
  main.cpp
  cmd_run.cpp
  cmd_render.cpp
  cmd_epipolar.cpp
  cmd_export_pov.cpp
  cmd_compare_renderers.cpp
  scene_flags.cpp
  flags.cpp
  cmd_stereo_calibrate.cpp
  cmd_calibrate.cpp
  flag_checks.cpp
  cmd_slam.cpp
  cmd_capture.cpp
  capture_flags.cpp
  calibrate_physical.cpp
  cmd_eval.cpp
)
set_target_properties(omni3d PROPERTIES UNITY_BUILD ${OMNI3D_UNITY})
target_link_libraries(omni3d PRIVATE
  omni3d_runner
  omni3d_pipelines
  omni3d_reports
  omni3d_sim
  omni3d_geometry
  omni3d_stereo
  omni3d_board
  omni3d_image
  omni3d_calib
  omni3d_camera_files
  omni3d_slam
  omni3d_model
  omni3d_features
  omni3d_capture
  omni3d_io
  omni3d_eval
  opencv_imgproc
  CLI11::CLI11
)
# Default for --repo: the data folder, found from the executable (no absolute path compiled in).
# Installed: <prefix>/share/omni3d (scenarios, scenes, designs; cmake/omni3dInstall.cmake). In the
# build tree the same place beside build/apps/ is a link to the source tree.
include(GNUInstallDirs)
file(RELATIVE_PATH OMNI3D_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/omni3d)
target_compile_definitions(omni3d PRIVATE OMNI3D_DATA_FROM_BIN="${OMNI3D_DATA_FROM_BIN}")
cmake_path(ABSOLUTE_PATH OMNI3D_DATA_FROM_BIN BASE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
           NORMALIZE OUTPUT_VARIABLE build_data_dir)
if(NOT EXISTS ${build_data_dir})
  cmake_path(GET build_data_dir PARENT_PATH build_data_parent)
  file(MAKE_DIRECTORY ${build_data_parent})
  file(CREATE_LINK ${CMAKE_SOURCE_DIR} ${build_data_dir} SYMBOLIC)
endif()
