#pragma once
// Fig 18 of the paper from the `slam` stage's own results: the top view of the truth, the SLAM
// and the wheel odometry (each put on the truth by its first pose, as the drift is measured) over
// the SLAM's map, and the position error of each estimate along the path.
//
//   result["figures"] = {slam_top_view_figure(ctx.out_dir, truth, {{"SLAM", slam}, {"odometry",
//   odo}}, map)};
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "omni3d/eval/trajectory.h"
#include "omni3d/slam/slam_map.h"

namespace omni3d::stages {

using NamedTrajectories = std::vector<std::pair<std::string, eval::Trajectory>>;

// The map is the first estimate's: its landmarks seen at least twice, within kMapMarginM of the
// truth's extent, at most kMapPoints of them.
nlohmann::json slam_top_view_figure(const std::filesystem::path& out_dir,
                                    const eval::Trajectory& truth,
                                    const NamedTrajectories& estimates, const SlamMap& map);
constexpr int kMapPoints = 3000;
constexpr double kMapMarginM = 8.0;

}  // namespace omni3d::stages
