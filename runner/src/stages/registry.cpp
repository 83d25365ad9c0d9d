// Every stage type that a scenario can name. Each line registers one stage implemented in its
// own file in this folder.
#include "omni3d/runner/stage.h"
#include "stages.h"

namespace omni3d {

const std::map<std::string, StageFunction>& stage_registry() {
  static const std::map<std::string, StageFunction> kRegistry = {
      {"echo", run_echo_stage},
      {"compare_renderers", run_compare_renderers_stage},
      {"mirror_fidelity", run_mirror_fidelity_stage},
      {"physical_calibration", run_physical_calibration_stage},
      {"physical_triangulation", run_physical_triangulation_stage},
      {"physical_slam", run_physical_slam_stage},
      {"design_tolerances", run_design_tolerances_stage},
      {"rail_displacement", run_rail_displacement_stage},
      {"rail_displacement_images", run_rail_displacement_images_stage},
      {"render", run_render_stage},
      {"slam", run_slam_stage},
      {"stereo_relative_pose", run_stereo_relative_pose_stage},
      {"stereo_relative_pose_images", run_stereo_relative_pose_images_stage},
      {"triangulation_distance", run_triangulation_distance_stage},
      {"triangulation_grids", run_triangulation_grids_stage},
      {"triangulation_grids_images", run_triangulation_grids_images_stage},
      {"calibration", run_calibration_stage},
      {"calibration_projections", run_calibration_projections_stage},
      {"corner_accuracy", run_corner_accuracy_stage},
      {"design_answer", run_design_answer_stage},
  };
  return kRegistry;
}

}  // namespace omni3d
