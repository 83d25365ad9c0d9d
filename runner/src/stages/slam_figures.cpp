#include "slam_figures.h"

#include <algorithm>

#include <Eigen/Geometry>

#include "figure_data.h"
#include "omni3d/eval/trajectory_metrics.h"

namespace omni3d::stages {
namespace {

const char* const kColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e"};

nlohmann::json xy_series(const std::string& label, const std::vector<Eigen::Vector3d>& points,
                         const std::string& colour, const std::string& style) {
  nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
  for (const Eigen::Vector3d& p : points) x.push_back(p.x()), y.push_back(p.y());
  return {{"label", label}, {"x", x}, {"y", y}, {"style", style}, {"color", colour}};
}

std::vector<Eigen::Vector3d> positions(const std::vector<Rigid3d>& poses) {
  std::vector<Eigen::Vector3d> out;
  for (const Rigid3d& p : poses) out.push_back(p.translation);
  return out;
}

// The landmarks seen at least twice within kMapMarginM of the truth's extent (far points, the
// least accurate, would set the plot's scale), every n-th so that at most kMapPoints remain.
std::vector<Eigen::Vector3d> map_points(const SlamMap& map, const eval::Alignment& alignment,
                                        const std::vector<Eigen::Vector3d>& truth) {
  Eigen::AlignedBox2d extent;
  for (const Eigen::Vector3d& p : truth) extent.extend(p.head<2>());
  extent.min().array() -= kMapMarginM;
  extent.max().array() += kMapMarginM;
  std::vector<Eigen::Vector3d> near;
  for (const Landmark& l : map.landmarks) {
    const Eigen::Vector3d p = alignment.reference_from_estimate * l.point_in_world;
    if (l.observations.size() >= 2 && extent.contains(p.head<2>())) near.push_back(p);
  }
  const std::size_t stride = std::max<std::size_t>(1, (near.size() + kMapPoints - 1) / kMapPoints);
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < near.size(); i += stride) out.push_back(near[i]);
  return out;
}

}  // namespace

nlohmann::json slam_top_view_figure(const std::filesystem::path& out_dir,
                                    const eval::Trajectory& truth,
                                    const NamedTrajectories& estimates, const SlamMap& map) {
  nlohmann::json top = nlohmann::json::array(), error = nlohmann::json::array();
  std::vector<Rigid3d> truth_poses;
  for (const eval::TimedPose& p : truth) truth_poses.push_back(p.world_from_body);
  const std::vector<Eigen::Vector3d> truth_positions = positions(truth_poses);
  for (std::size_t i = 0; i < estimates.size(); ++i) {
    const eval::AssociatedPairs pairs = eval::associate(estimates[i].second, truth);
    const eval::Alignment first = eval::align(pairs, eval::AlignmentKind::kFirstPose);
    if (i == 0) {
      nlohmann::json m = xy_series("map (" + estimates[i].first + ")",
                                   map_points(map, first, truth_positions), "#aaaaaa", "points");
      m["marker"] = ",";
      top.push_back(m);
    }
    std::vector<Rigid3d> aligned;
    for (const Rigid3d& p : pairs.estimate) aligned.push_back(first.apply(p));
    const std::string colour = kColours[i % 4];
    top.push_back(xy_series(estimates[i].first, positions(aligned), colour, "line"));
    const eval::AbsoluteError e = eval::absolute_trajectory_error(pairs, first);
    error.push_back({{"label", estimates[i].first},
                     {"x", eval::distances_travelled(pairs.reference)},
                     {"y", e.errors_m},
                     {"color", colour}});
  }
  // The truth under the estimates (after the map), so that an estimate on it stays visible.
  top.insert(top.begin() + 1, xy_series("truth", truth_positions, "#000000", "line"));
  const nlohmann::json top_panel = {{"kind", "xy"},      {"series", top}, {"xlabel", "x (m)"},
                                    {"ylabel", "y (m)"}, {"equal", true}, {"title", "top view"}};
  const nlohmann::json error_panel = {{"kind", "xy"},
                                      {"series", error},
                                      {"xlabel", "distance travelled (m)"},
                                      {"ylabel", "position error (m)"},
                                      {"title", "error along the path"}};
  return figure(out_dir, "trajectories", "Truth, SLAM and wheel odometry from above (Fig 18)",
                "The low sensor's trajectory; each estimate is put on the truth by its first pose "
                "(the drift's convention), and the map by the SLAM's. Grey: landmarks seen at "
                "least twice, within " +
                    std::to_string(static_cast<int>(kMapMarginM)) + " m of the path's extent.",
                {top_panel, error_panel});
}

}  // namespace omni3d::stages
