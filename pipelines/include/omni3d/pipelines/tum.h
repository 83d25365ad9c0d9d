#pragma once
// The TUM RGB-D trajectory text format (evo, rpg_trajectory_evaluation read it): one pose a line,
// `t tx ty tz qx qy qz qw`, world_from_body; '#' starts a comment. The estimator's trajectories
// are data (omni3d/eval/trajectory.h); this layer reads and writes their files.
//
//   eval::Trajectory truth = pipelines::read_tum_file(dir / "trajectory_truth.tum");
//   write_file_atomic(out / "trajectory.tum", tum_text(estimate));
#include <filesystem>
#include <string>

#include "omni3d/eval/trajectory.h"

namespace omni3d::pipelines {

// Throws InputError naming the file and line of a malformed line or a non-unit quaternion.
eval::Trajectory read_tum_file(const std::filesystem::path& file);
eval::Trajectory parse_tum(const std::string& text, const std::string& file_name);

// Nine significant digits for time, positions and quaternions (sub-micrometre at 1 km).
std::string tum_text(const eval::Trajectory& trajectory);

}  // namespace omni3d::pipelines
