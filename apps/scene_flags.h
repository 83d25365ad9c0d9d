#pragma once
// Flags shared by the commands that take a scene, a sensor design and an optional trajectory and
// frame.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/scene_selection.h"

namespace omni3d::apps {

struct SceneFlags {
  std::string scene;
  std::string design;
  std::string trajectory;  // empty: one frame with the rig at the world origin
  int frame = -1;          // -1: every frame
  std::string sensor;      // empty: every sensor of the design

  void add_to(CLI::App* cmd);

  using Loaded = pipelines::LoadedScene;
  pipelines::SceneSelection selection() const;
  // Loads and checks everything (pipelines::load_scene_selection); a bad file, frame or sensor is
  // an InputError.
  std::unique_ptr<Loaded> load() const;
  FlagPaths inputs() const;  // scene_inputs(scene, design, trajectory)
};

// The files read for a scene: SCENE with the textures and meshes it names, --design, --trajectory
// (for check_outputs_against_inputs).
FlagPaths scene_inputs(const std::string& scene, const std::string& design,
                       const std::string& trajectory);

}  // namespace omni3d::apps
