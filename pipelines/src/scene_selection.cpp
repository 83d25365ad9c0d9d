#include "omni3d/pipelines/scene_selection.h"

#include "omni3d/io/error.h"
#include "omni3d/sim/scene_io.h"

namespace omni3d::pipelines {

std::unique_ptr<LoadedScene> load_scene_selection(const SceneSelection& s) {
  auto out = std::make_unique<LoadedScene>();
  out->scene = sim::load_scene(s.scene);
  out->design = sim::load_design(s.design);
  if (s.trajectory.empty()) {
    out->frames.push_back(sim::TrajectoryFrame{});
  } else {
    out->frames = sim::sample_trajectory(sim::load_trajectory(s.trajectory));
  }
  if (s.frame >= static_cast<int>(out->frames.size())) {
    throw InputError(s.trajectory.empty() ? "--frame" : s.trajectory, 0, "--frame",
                     "frame " + std::to_string(s.frame) + " does not exist (" +
                         std::to_string(out->frames.size()) + " frames)");
  }
  for (int i = 0; i < static_cast<int>(out->frames.size()); ++i) {
    if (s.frame < 0 || i == s.frame) out->frame_indices.push_back(i);
  }
  for (const sim::DesignSensor& sensor : out->design.sensors) {
    if (s.sensor.empty() || sensor.name == s.sensor) out->sensors.push_back(&sensor);
  }
  if (out->sensors.empty()) {
    throw InputError(s.design, 0, "--sensor", "the design has no sensor named '" + s.sensor + "'");
  }
  return out;
}

}  // namespace omni3d::pipelines
