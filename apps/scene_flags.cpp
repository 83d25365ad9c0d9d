#include "scene_flags.h"

#include "flag_checks.h"

namespace omni3d::apps {

void SceneFlags::add_to(CLI::App* cmd) {
  cmd->add_option("scene", scene, "scene file (scenes/*.yaml)")->required();
  cmd->add_option("--design", design, "sensor design file (designs/*.yaml)")->required();
  cmd->add_option("--trajectory", trajectory,
                  "trajectory file (default: one frame, rig frame = world frame)");
  cmd->add_option("--frame", frame, "frame index (default: every frame)")->check(FiniteNonNegative);
  cmd->add_option("--sensor", sensor, "sensor name, e.g. low (default: every sensor)");
}

FlagPaths scene_inputs(const std::string& scene, const std::string& design,
                       const std::string& trajectory) {
  FlagPaths inputs = {{"SCENE", scene}, {"--design", design}, {"--trajectory", trajectory}};
  add_files_named_in(scene, "SCENE", &inputs);
  return inputs;
}

FlagPaths SceneFlags::inputs() const { return scene_inputs(scene, design, trajectory); }

pipelines::SceneSelection SceneFlags::selection() const {
  return {scene, design, trajectory, frame, sensor};
}

std::unique_ptr<SceneFlags::Loaded> SceneFlags::load() const {
  return pipelines::load_scene_selection(selection());
}

}  // namespace omni3d::apps
