# omni3d_runner: scenario files, the stage registry, the stages themselves, checks.
# One source per line so that parallel additions merge cleanly.
omni3d_library(omni3d_runner
  SOURCES
    src/scenario.cpp
    src/run.cpp
    src/checks.cpp
    src/baseline.cpp
    src/software.cpp
    src/variant_cache.cpp
    src/stages/registry.cpp
    src/stages/echo.cpp
    src/stages/mirror_fidelity.cpp
    src/stages/mirror_grid.cpp
    src/stages/physical_calibration.cpp
    src/stages/stereo_scene.cpp
    src/stages/stereo_relative_pose.cpp
    src/stages/stereo_relative_pose_images.cpp
    src/stages/rail_displacement.cpp
    src/stages/rail_displacement_images.cpp
    src/stages/rail_table.cpp
    src/stages/pair_figures.cpp
    src/stages/rendered_sequence.cpp
    src/stages/triangulation_stages.cpp
    src/stages/compare_renderers.cpp
    src/stages/render.cpp
    src/stages/render_options.cpp
    src/stages/calibration.cpp
    src/stages/calibration_projections.cpp
    src/stages/board_views.cpp
    src/stages/corner_accuracy.cpp
    src/stages/slam.cpp
    src/stages/slam_figures.cpp
    src/stages/design_answer.cpp
    src/stages/pareto.cpp
  DEPS
    omni3d_io
    omni3d_model
    omni3d_sim
    omni3d_reports
    omni3d_calib
    omni3d_camera_files
    omni3d_geometry
    omni3d_stereo
    omni3d_slam
    omni3d_eval
    nlohmann_json::nlohmann_json
  PRIVATE_DEPS
    Ceres::ceres
    omni3d_board
    omni3d_costs
    omni3d_image
)
target_include_directories(omni3d_runner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/stages)
target_include_directories(omni3d_runner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(omni3d_runner PRIVATE OMNI3D_VERSION="${PROJECT_VERSION}")
