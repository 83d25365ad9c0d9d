#pragma once
// Declarations of the stage functions listed in registry.cpp.
#include "omni3d/runner/stage.h"

namespace omni3d {

nlohmann::json run_echo_stage(const ConfigNode& params, StageContext& ctx);  // echo.cpp
nlohmann::json run_compare_renderers_stage(const ConfigNode& params,
                                           StageContext& ctx);  // compare_renderers.cpp
nlohmann::json run_mirror_fidelity_stage(const ConfigNode& params,
                                         StageContext& ctx);  // mirror_fidelity.cpp
nlohmann::json run_physical_calibration_stage(const ConfigNode& params,
                                              StageContext& ctx);  // physical_calibration.cpp
nlohmann::json run_physical_triangulation_stage(const ConfigNode& params,
                                                StageContext& ctx);  // physical_triangulation.cpp
nlohmann::json run_physical_slam_stage(const ConfigNode& params,
                                       StageContext& ctx);  // physical_slam.cpp
nlohmann::json run_design_tolerances_stage(const ConfigNode& params,
                                           StageContext& ctx);  // design_tolerances.cpp
nlohmann::json run_render_stage(const ConfigNode& params, StageContext& ctx);  // render.cpp
nlohmann::json run_calibration_stage(const ConfigNode& params,
                                     StageContext& ctx);  // calibration.cpp
nlohmann::json run_calibration_projections_stage(const ConfigNode& params,
                                                 StageContext& ctx);  // calibration_projections.cpp
nlohmann::json run_corner_accuracy_stage(const ConfigNode& params,
                                         StageContext& ctx);  // corner_accuracy.cpp
nlohmann::json run_stereo_relative_pose_stage(const ConfigNode& params, StageContext& ctx);
nlohmann::json run_stereo_relative_pose_images_stage(const ConfigNode& params, StageContext& ctx);
nlohmann::json run_rail_displacement_stage(const ConfigNode& params, StageContext& ctx);
nlohmann::json run_rail_displacement_images_stage(const ConfigNode& params, StageContext& ctx);
nlohmann::json run_triangulation_grids_stage(const ConfigNode& params, StageContext& ctx);
nlohmann::json run_triangulation_grids_images_stage(const ConfigNode& params, StageContext& ctx);
nlohmann::json run_triangulation_distance_stage(const ConfigNode& params, StageContext& ctx);
nlohmann::json run_slam_stage(const ConfigNode& params, StageContext& ctx);  // slam.cpp
nlohmann::json run_design_answer_stage(const ConfigNode& params,
                                       StageContext& ctx);  // design_answer.cpp

}  // namespace omni3d
