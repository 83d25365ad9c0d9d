#include "board_views.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "omni3d/io/error.h"
#include "omni3d/reports/paper_values.h"

namespace omni3d::stages {

bool fully_visible(const CatadioptricSensor& sensor, const Rigid3d& sensor_from_board,
                   const BoardSpec& board, double body_zs) {
  const double margin = 4.0;
  for (const Eigen::Vector3d& p : board.points()) {
    const Eigen::Vector3d point = sensor_from_board * p;
    Eigen::Vector2d px;
    if (point.normalized().z() > body_zs || !sensor.project_exact(point, &px)) return false;
    if (px.x() < margin || px.y() < margin || px.x() > sensor.camera().width - 1 - margin ||
        px.y() > sensor.camera().height - 1 - margin) {
      return false;
    }
  }
  return true;
}

std::vector<Rigid3d> draw_board_poses(const CatadioptricSensor& sensor, const BoardSpec& board,
                                      int count, const PoseSampling& sampling, std::uint64_t seed,
                                      const std::string& stage) {
  std::mt19937 rng(static_cast<std::mt19937::result_type>(seed));
  std::vector<Rigid3d> poses;
  for (int attempts = 0; static_cast<int>(poses.size()) < count; ++attempts) {
    if (attempts > 1000 * count) throw EstimationError(stage + ": cannot place the boards");
    const Rigid3d sensor_from_board = sample_sensor_from_board(rng, board, sampling);
    if (fully_visible(sensor, sensor_from_board, board, 0.8)) poses.push_back(sensor_from_board);
  }
  return poses;
}

Stats stats(const std::vector<double>& values) {
  Stats s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  for (double v : values) s.mean += v, s.max = std::max(s.max, v);
  s.mean /= s.count;
  for (double v : values) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / std::max(1, s.count - 1));
  return s;
}

nlohmann::json stats_json(const Stats& s) {
  return {{"mean_px", s.mean}, {"std_px", s.std}, {"max_px", s.max}, {"points", s.count}};
}

PoseSampling read_sampling(const ConfigNode& params) {
  PoseSampling s;
  const auto node = params.find("poses");
  if (!node) return s;
  if (const auto d = node->find("distance_m")) {
    const std::vector<double> v = d->as_doubles(2);
    if (!(v[0] > 0.05 && v[1] > v[0])) throw d->error("needs 0.05 < min < max");
    s.distance_min = v[0], s.distance_max = v[1];
  }
  if (const auto z = node->find("zs")) {
    const std::vector<double> v = z->as_doubles(2);
    if (!(v[0] > -1 && v[1] < 1 && v[1] > v[0])) throw z->error("needs -1 < min < max < 1");
    s.zs_min = v[0], s.zs_max = v[1];
  }
  s.max_tilt = node->get_or<double>("max_tilt_deg", 35.0) * M_PI / 180;
  return s;
}

std::vector<double> table1_subset(const std::vector<double>& errors, int count) {
  std::vector<double> out;
  const size_t step = std::max<size_t>(1, errors.size() / std::max(1, count));
  for (size_t i = 0; i < errors.size() && static_cast<int>(out.size()) < count; i += step) {
    out.push_back(errors[i]);
  }
  return out;
}

nlohmann::json table1_table(const Stats& ours, const std::string& note) {
  return {{"title", "Table 1: calibration on synthetic images (pixels)"},
          {"columns", {"", "paper", "omni3d"}},
          {"rows",
           {{"Mean error (pixels)", paper::kTable1MeanErrorPx, ours.mean},
            {"Standard deviation (pixels)", paper::kTable1StdErrorPx, ours.std}}},
          {"note", note}};
}

}  // namespace omni3d::stages
