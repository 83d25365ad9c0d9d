#pragma once
// YAML loaders for scenes, sensor designs and trajectories (formats in sim/README.md). Every key is
// read through ConfigNode: unknown keys and out-of-range values are InputErrors naming
// file:line:key. Relative file paths inside a file (OBJ meshes, image textures) are resolved
// against its folder.
//
//   Scene scene = load_scene("scenes/room_five_grids.yaml");
#include <filesystem>

#include "omni3d/io/config.h"
#include "omni3d/sim/design.h"
#include "omni3d/sim/scene.h"
#include "omni3d/sim/trajectory.h"

namespace omni3d::sim {

Scene load_scene(const std::filesystem::path& file);
SensorDesign load_design(const std::filesystem::path& file);
TrajectorySpec load_trajectory(const std::filesystem::path& file);

// The same from parsed nodes (a scenario may embed them); `base_dir` resolves relative paths.
Scene parse_scene(const ConfigNode& root, const std::filesystem::path& base_dir);
SensorDesign parse_design(const ConfigNode& root);
TrajectorySpec parse_trajectory(const ConfigNode& root);
// A pose node: {translation: [x, y, z], rotation: {w, x, y, z}} or {translation, rpy_deg: [r, p,
// y]} (roll about x, then pitch about y, then yaw about z: R = Rz(y) Ry(p) Rx(r)), or
// {look_from: [..], look_at: [..], up: [..]} for a frame whose z axis points from look_from to
// look_at (boards face the sensor with it).
Rigid3d parse_pose(const ConfigNode& node);

}  // namespace omni3d::sim
