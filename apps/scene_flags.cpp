#include "scene_flags.h"

#include "flag_checks.h"
#include "omni3d/io/error.h"
#include "omni3d/sim/scene_io.h"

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

std::unique_ptr<SceneFlags::Loaded> SceneFlags::load() const {
  auto out = std::make_unique<Loaded>();
  out->scene = sim::load_scene(scene);
  out->design = sim::load_design(design);
  if (trajectory.empty()) {
    out->frames.push_back(sim::TrajectoryFrame{});
  } else {
    out->frames = sim::sample_trajectory(sim::load_trajectory(trajectory));
  }
  if (frame >= static_cast<int>(out->frames.size())) {
    throw InputError(trajectory.empty() ? "--frame" : trajectory, 0, "--frame",
                     "frame " + std::to_string(frame) + " does not exist (" +
                         std::to_string(out->frames.size()) + " frames)");
  }
  for (int i = 0; i < static_cast<int>(out->frames.size()); ++i) {
    if (frame < 0 || i == frame) out->frame_indices.push_back(i);
  }
  for (const sim::DesignSensor& s : out->design.sensors) {
    if (sensor.empty() || s.name == sensor) out->sensors.push_back(&s);
  }
  if (out->sensors.empty()) {
    throw InputError(design, 0, "--sensor", "the design has no sensor named '" + sensor + "'");
  }
  return out;
}

}  // namespace omni3d::apps
