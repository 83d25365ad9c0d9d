#pragma once
// The scene, sensor design and trajectory files of `omni3d export-pov` and `compare-renderers`,
// loaded, with the frames and sensors selected (apps/scene_flags.h gives the flags).
//
//   const auto loaded = load_scene_selection({scene, design, trajectory, -1, ""});
//   for (int frame : loaded->frame_indices) ... loaded->frames[frame] ... loaded->sensors
#include <memory>
#include <string>
#include <vector>

#include "omni3d/sim/design.h"
#include "omni3d/sim/scene.h"
#include "omni3d/sim/trajectory.h"

namespace omni3d::pipelines {

struct SceneSelection {
  std::string scene, design;
  std::string trajectory;  // empty: one frame with the rig at the world origin
  int frame = -1;          // -1: every frame
  std::string sensor;      // empty: every sensor of the design
};

struct LoadedScene {
  sim::Scene scene;
  sim::SensorDesign design;
  std::vector<int> frame_indices;                 // the selected frames
  std::vector<sim::TrajectoryFrame> frames;       // all frames
  std::vector<const sim::DesignSensor*> sensors;  // the selected sensors, in `design`
};

// Loads and checks everything; a bad file, a frame beyond the trajectory or a sensor the design
// does not have is an InputError (naming the trajectory, or the design, and the flag).
std::unique_ptr<LoadedScene> load_scene_selection(const SceneSelection& selection);

}  // namespace omni3d::pipelines
