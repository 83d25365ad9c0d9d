// Stages "triangulation_grids" and "triangulation_distance" (paper Table 5 and the error as a
// function of distance in section 5.3): bearing pairs triangulated with the rig, by midpoint and
// by the optimal angular method (omni3d_geometry).
//
//   - name: grids
//     type: triangulation_grids
//     params:
//       sensor: {...}; baseline: 0.10; noise_px: 0.3
//       grids: [{cols, rows, square, centre, facing}, ...]   # on the walls (stereo_scene.h)
//       rig_from_stage: relpose      # optional: use that stage's RIG.yaml; else the exact rig
//   - name: distance
//     type: triangulation_distance
//     params:
//       sensor: {...}; baseline: 0.10; noise_px: 0.3
//       distances: [0.5, 1, 2, 5, 10]; azimuths: 16; elevation_deg: 0; trials: 50
//
// Observations: exact pixels through the real mirrors plus Gaussian noise (no rendering or
// detection). Only the scoring below uses the true planes and points.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

#include "omni3d/geometry/triangulation.h"
#include "omni3d/io/error.h"
#include "omni3d/reports/paper_values.h"
#include "omni3d/stereo/rig_file.h"
#include "stages.h"
#include "stereo_scene.h"

namespace omni3d {
namespace {

struct EstimatorRig {
  StereoRig rig;
  std::string source;
};

EstimatorRig estimator_rig(const ConfigNode& params, const StageContext& ctx,
                           const CatadioptricSensor& sensor, const Rigid3d& true_high_from_low) {
  if (const auto from = params.find("rig_from_stage")) {
    const auto file = ctx.scenario_out_dir / from->as_string() / "RIG.yaml";
    return {read_rig_yaml(file), "estimated (" + from->as_string() + "/RIG.yaml)"};
  }
  return {StereoRig{sensor.unified_camera(), sensor.unified_camera(), true_high_from_low},
          "exact unified model and true relative pose (triangulation isolated)"};
}

// What both triangulation stages read first: the sensor design, the two sensors' frames in the
// rig, and the rig the estimator triangulates with.
struct TriangulationSetup {
  CatadioptricSensor sensor;
  double baseline;
  Rigid3d rig_from_low, low_from_rig, high_from_rig;
  EstimatorRig est;
};

TriangulationSetup read_triangulation_setup(const ConfigNode& params, const StageContext& ctx) {
  const CatadioptricSensor sensor = stages::read_sensor(params.at("sensor"));
  const double baseline = params.at("baseline").as_double(1e-3, 10.0);
  const Rigid3d rig_from_low = stages::rig_from_sensor_at(0.0);
  const Rigid3d high_from_rig = stages::rig_from_sensor_at(baseline).inverse();
  return {sensor,        baseline,
          rig_from_low,  rig_from_low.inverse(),
          high_from_rig, estimator_rig(params, ctx, sensor, high_from_rig * rig_from_low)};
}

struct Triangulated {
  bool ok = false;
  Eigen::Vector3d midpoint_in_low, optimal_in_low;
};

Triangulated triangulate_pixels(const StereoRig& rig, const Eigen::Vector2d& px_low,
                                const Eigen::Vector2d& px_high) {
  Triangulated out;
  Eigen::Vector3d b_low, b_high;
  if (!rig.low.lift(px_low, &b_low) || !rig.high.lift(px_high, &b_high)) return out;
  const Triangulation mid = triangulate_midpoint(rig.high_from_low, b_low, b_high);
  const Triangulation opt = triangulate_optimal_angular(rig.high_from_low, b_low, b_high);
  if (!mid.in_front() || !opt.in_front()) return out;
  out.ok = true;
  out.midpoint_in_low = mid.point_in_a;
  out.optimal_in_low = opt.point_in_a;
  return out;
}

struct Stats {
  double sum = 0, sum_sq = 0;
  int n = 0;
  void add(double v) { sum += v, sum_sq += v * v, ++n; }
  double mean() const { return n ? sum / n : NAN; }
  double std() const {
    return n > 1 ? std::sqrt(std::max(0.0, sum_sq / n - mean() * mean())) : 0.0;
  }
};

}  // namespace

nlohmann::json run_triangulation_grids_stage(const ConfigNode& params, StageContext& ctx) {
  const TriangulationSetup setup = read_triangulation_setup(params, ctx);
  const CatadioptricSensor& sensor = setup.sensor;
  const Rigid3d &low_from_rig = setup.low_from_rig, &high_from_rig = setup.high_from_rig;
  const EstimatorRig& est = setup.est;
  const Rigid3d& rig_from_low = setup.rig_from_low;
  const std::vector<stages::PlacedBoard> grids = stages::read_boards(params.at("grids"));
  const double noise_px = params.get_or<double>("noise_px", 0.0);

  std::mt19937_64 rng(ctx.seed);
  nlohmann::json rows = nlohmann::json::array(), per_grid = nlohmann::json::object();
  bool all_below_paper = true;
  for (size_t g = 0; g < grids.size(); ++g) {
    const auto low = stages::observe_board(sensor, low_from_rig, grids[g], noise_px, rng);
    const auto high = stages::observe_board(sensor, high_from_rig, grids[g], noise_px, rng);
    if (!low || !high) {
      throw params.at("grids").error("grid '" + grids[g].name +
                                     "' is not fully seen by both sensors");
    }
    // Scoring: distance to the true wall plane (as the paper's laser walls), and 3-D error.
    const Eigen::Vector3d normal = grids[g].normal_in_rig();
    const Eigen::Vector3d on_plane = grids[g].rig_from_board.translation;
    const std::vector<Eigen::Vector3d> points = grids[g].spec.points();
    Stats plane_mid, plane_opt, point_opt, range;
    for (size_t k = 0; k < points.size(); ++k) {
      const Triangulated t = triangulate_pixels(est.rig, (*low)[k], (*high)[k]);
      if (!t.ok)
        throw EstimationError("grid '" + grids[g].name + "': a corner does not triangulate");
      const Eigen::Vector3d truth = grids[g].rig_from_board * points[k];
      const Eigen::Vector3d mid = rig_from_low * t.midpoint_in_low;
      const Eigen::Vector3d opt = rig_from_low * t.optimal_in_low;
      plane_mid.add(std::abs(normal.dot(mid - on_plane)) * 1e3);
      plane_opt.add(std::abs(normal.dot(opt - on_plane)) * 1e3);
      point_opt.add((opt - truth).norm() * 1e3);
      range.add(truth.norm());
    }
    const double paper_mean =
        g < paper::kTable5MeanErrorMm.size() ? paper::kTable5MeanErrorMm[g] : NAN;
    const double paper_std =
        g < paper::kTable5StdErrorMm.size() ? paper::kTable5StdErrorMm[g] : NAN;
    all_below_paper = all_below_paper && plane_opt.mean() < paper_mean;
    per_grid[grids[g].name] = {{"plane_mean_mm", plane_opt.mean()},
                               {"plane_std_mm", plane_opt.std()},
                               {"midpoint_plane_mean_mm", plane_mid.mean()},
                               {"point_mean_mm", point_opt.mean()},
                               {"range_m", range.mean()},
                               {"paper_mean_mm", paper_mean}};
    std::ostringstream label;
    label << "grid " << g + 1 << " (" << std::setprecision(3) << range.mean() << " m)";
    rows.push_back({label.str(), paper_mean, plane_opt.mean(), paper_std, plane_opt.std(),
                    plane_mid.mean(), point_opt.mean()});
  }
  std::ostringstream note;
  note << "Error = distance of each triangulated corner to its TRUE wall plane. Corners: exact "
          "projections through the real mirrors + "
       << noise_px << " px Gaussian noise per axis (no rendering/detection). Rig: " << est.source
       << ". Paper: real images, walls from a laser range-finder.";
  nlohmann::json table = {{"title", "Table 5: triangulation of five grids on three walls"},
                          {"columns",
                           {"", "paper mean (mm)", "omni3d mean (mm)", "paper std (mm)",
                            "omni3d std (mm)", "midpoint mean (mm)", "3-D error mean (mm)"}},
                          {"rows", rows},
                          {"note", note.str()}};
  nlohmann::json metrics = {{"grids", per_grid}, {"all_below_paper", all_below_paper ? 1 : 0}};
  return {{"metrics", metrics}, {"tables", {table}}, {"files", nlohmann::json::array()}};
}

nlohmann::json run_triangulation_distance_stage(const ConfigNode& params, StageContext& ctx) {
  const TriangulationSetup setup = read_triangulation_setup(params, ctx);
  const CatadioptricSensor& sensor = setup.sensor;
  const Rigid3d &low_from_rig = setup.low_from_rig, &high_from_rig = setup.high_from_rig;
  const EstimatorRig& est = setup.est;
  const double baseline = setup.baseline;
  const Rigid3d& rig_from_low = setup.rig_from_low;
  const std::vector<double> distances = params.at("distances").as_doubles();
  const int azimuths = params.get_or<int>("azimuths", 16);
  const double elevation = params.get_or<double>("elevation_deg", 0.0) * M_PI / 180.0;
  const int trials = params.get_or<int>("trials", 20);
  const double noise_px = params.get_or<double>("noise_px", 0.0);

  std::mt19937_64 rng(ctx.seed);
  nlohmann::json rows = nlohmann::json::array(), metrics = nlohmann::json::object();
  for (double distance : distances) {
    Stats mid_pct, opt_pct;
    int failed = 0;
    for (int a = 0; a < azimuths; ++a) {
      const double az = 2.0 * M_PI * a / azimuths;
      // From the middle of the baseline, so both sensors see the point alike.
      const Eigen::Vector3d point(distance * std::cos(elevation) * std::cos(az),
                                  distance * std::cos(elevation) * std::sin(az),
                                  0.5 * baseline + distance * std::sin(elevation));
      for (int t = 0; t < trials; ++t) {
        const auto low = stages::observe_point(sensor, low_from_rig * point, noise_px, rng);
        const auto high = stages::observe_point(sensor, high_from_rig * point, noise_px, rng);
        const Triangulated tri =
            low && high ? triangulate_pixels(est.rig, *low, *high) : Triangulated{};
        if (!tri.ok) {
          ++failed;
          continue;
        }
        const double range = (point - rig_from_low.translation).norm();
        mid_pct.add(((rig_from_low * tri.midpoint_in_low) - point).norm() / range * 100.0);
        opt_pct.add(((rig_from_low * tri.optimal_in_low) - point).norm() / range * 100.0);
      }
    }
    std::ostringstream key;
    key << "d" << distance << "m";
    std::string k = key.str();
    std::replace(k.begin(), k.end(), '.', '_');
    metrics[k] = {{"optimal_mean_pct", opt_pct.mean()},
                  {"midpoint_mean_pct", mid_pct.mean()},
                  {"failed", failed}};
    nlohmann::json paper_value;
    if (std::abs(distance - 1.0) < 1e-9) paper_value = paper::kTriangulationErrorPctAt1m;
    if (std::abs(distance - 10.0) < 1e-9) paper_value = paper::kTriangulationErrorPctAt10m;
    rows.push_back({distance, paper_value, opt_pct.mean(), opt_pct.std(), mid_pct.mean(), failed});
  }
  std::ostringstream note;
  note << "Relative 3-D error |X_est - X| / |X| of a point at the given distance, " << azimuths
       << " azimuths x " << trials << " noise draws, elevation "
       << params.get_or<double>("elevation_deg", 0.0)
       << " deg. Pixels: exact projections through the real mirrors + " << noise_px
       << " px Gaussian noise per axis (no quantisation). Rig: " << est.source
       << ". Paper: 'about 1 % at 1 m, 10 % at 10 m' (real images).";
  nlohmann::json table = {{"title", "Triangulation error as a function of distance"},
                          {"columns",
                           {"distance (m)", "paper (%)", "omni3d optimal (%)", "omni3d std (%)",
                            "omni3d midpoint (%)", "not triangulated"}},
                          {"rows", rows},
                          {"note", note.str()}};
  return {{"metrics", metrics}, {"tables", {table}}, {"files", nlohmann::json::array()}};
}

}  // namespace omni3d
