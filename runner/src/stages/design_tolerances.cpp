// Stage "design_tolerances" (issue 25 part 4): for a sensor design and a target projection error,
// how far the camera may sit from the mirror's second focus F' (across the axis, along it) and
// how much it may tilt before the unified model's floor exceeds the target. The floor is
// mirror_fidelity's: the best unified model (all 11 parameters, by Ceres) fitted to the exact
// reflection of points over the whole mirror at the listed distances (unified_refit.h). Each
// tolerance is found by bisection on the displacement (or tilt), the floor growing with it; once
// with the model in the true sensor frame (mirror_fidelity's floor) and once with its frame fitted
// too (what a calibration reaches: its board poses place the viewpoint).
//
//   params:
//     sensor: {mirror: {a, b, rim_radius}, camera: {focal_px, width, height, principal_point}}
//     grid: {radial: 8, azimuthal: 16, inner_radius_fraction: 0.1}
//     distances_m: [1, 10]
//     targets_px: [0.05, 0.25]     # the unified model's floor allowed, rms pixels
//     max_offset_mm: 10            # the bisection's range
//     max_tilt_deg: 5
//     frames: [fixed]              # fixed: the model in the true sensor frame; free: fitted too
//     steps: 10                    # bisection steps in log(amount) from range / 10^4
#include <cmath>

#include "mirror_grid.h"
#include "omni3d/io/error.h"
#include "stages.h"
#include "stereo_scene.h"
#include "unified_refit.h"

namespace omni3d {
namespace {

using nlohmann::json;

struct Design {
  CatadioptricSensor sensor;
  std::vector<Eigen::Vector3d> points;
  double max_offset_m = 0, max_tilt_rad = 0;
  int steps = 0;
};

enum class Direction { kAcross, kAlong, kTilt };

// The camera moved by `amount` (metres, or radians for the tilt about the camera's x axis).
CatadioptricSensor moved(const Design& design, Direction direction, double amount) {
  const HyperbolicMirror& mirror = design.sensor.mirror();
  Rigid3d placement = CatadioptricSensor::nominal_placement(mirror);
  if (direction == Direction::kAcross) placement.translation.x() += amount;
  if (direction == Direction::kAlong) placement.translation.z() += amount;
  if (direction == Direction::kTilt) {
    placement.rotation = placement.rotation *
                         Eigen::Quaterniond(Eigen::AngleAxisd(amount, Eigen::Vector3d::UnitX()));
  }
  return CatadioptricSensor(mirror, design.sensor.camera(), placement);
}

double floor_px(const Design& design, Direction direction, double amount, bool free_frame) {
  const stages::Correspondences data =
      stages::exact_map(moved(design, direction, amount), design.points);
  if (data.points.size() < 20) {
    throw EstimationError("design_tolerances: fewer than 20 grid points seen at a placement");
  }
  if (!free_frame)
    return stages::fit_unified(design.sensor.unified_camera(), data).residuals.rms_px;
  Rigid3d model_from_sensor;
  return stages::fit_unified_free_frame(design.sensor.unified_camera(), data, &model_from_sensor)
      .residuals.rms_px;
}

struct Tolerance {
  double amount = 0;          // the largest displacement (tilt) found with floor <= target
  double floor_px = 0;        // the floor there
  bool beyond_range = false;  // the floor stays under the target over the whole range
};

// Bisection in the logarithm of the amount on [range / 10^4, range] (a relative resolution of
// 10^(4 / 2^steps)): the floor at `low` is <= target, at `high` above it. An amount whose floor
// already exceeds the target at range / 10^4 gives 0.
Tolerance bisect(const Design& design, Direction direction, double range, double target_px,
                 bool free_frame) {
  const double at_range = floor_px(design, direction, range, free_frame);
  if (at_range <= target_px) return {range, at_range, true};
  double low = std::log(range * 1e-4), high = std::log(range);
  Tolerance out{0.0, floor_px(design, direction, std::exp(low), free_frame), false};
  if (out.floor_px > target_px) return {0.0, out.floor_px, false};
  out.amount = std::exp(low);
  for (int i = 0; i < design.steps; ++i) {
    const double mid = 0.5 * (low + high);
    const double f = floor_px(design, direction, std::exp(mid), free_frame);
    if (f <= target_px) {
      low = mid;
      out = {std::exp(mid), f, false};
    } else {
      high = mid;
    }
  }
  return out;
}

std::string target_key(double px) {
  std::string s = stages::label_number(px);
  for (char& c : s) c = c == '.' ? 'p' : c;
  return "t" + s + "px";
}

Design read_design(const ConfigNode& params) {
  Design design{stages::read_sensor(params.at("sensor")), {}, 0, 0, 0};
  design.points = stages::read_grid_points(params, design.sensor.mirror());
  design.max_offset_m = 1e-3 * params.get_or<double>("max_offset_mm", 10.0);
  design.max_tilt_rad = M_PI / 180.0 * params.get_or<double>("max_tilt_deg", 5.0);
  if (!(design.max_offset_m > 0 && design.max_offset_m <= 0.05)) {
    throw params.at("max_offset_mm").error("must be in (0, 50]");
  }
  if (!(design.max_tilt_rad > 0 && design.max_tilt_rad <= M_PI / 18)) {
    throw params.at("max_tilt_deg").error("must be in (0, 10]");
  }
  design.steps = params.get_or<int>("steps", 10);
  if (design.steps < 1 || design.steps > 40) throw params.at("steps").error("must be in [1, 40]");
  return design;
}

}  // namespace

json run_design_tolerances_stage(const ConfigNode& params, StageContext& ctx) {
  const Design design = read_design(params);
  const std::vector<double> targets = stages::read_list(params, "targets_px", 1e-4, 100.0);
  if (targets.empty()) throw params.at("targets_px").error("needs at least one target");
  std::vector<bool> frames;  // free_frame per pass
  if (const auto list = params.find("frames")) {
    for (const ConfigNode& f : list->items())
      frames.push_back(f.as_choice({"fixed", "free"}) == "free");
    if (frames.empty()) throw list->error("needs fixed, free or both");
  } else {
    frames.push_back(false);
  }
  ctx.params_read();
  json metrics = {{"floor_at_focus_px", floor_px(design, Direction::kAcross, 0.0, false)}};
  json rows = json::array();
  for (double target : targets) {
    for (const bool free_frame : frames) {
      const Tolerance across =
          bisect(design, Direction::kAcross, design.max_offset_m, target, free_frame);
      const Tolerance along =
          bisect(design, Direction::kAlong, design.max_offset_m, target, free_frame);
      const Tolerance tilt =
          bisect(design, Direction::kTilt, design.max_tilt_rad, target, free_frame);
      const char* frame = free_frame ? "frame_free" : "frame_fixed";
      metrics[target_key(target)][frame] = {
          {"across_mm", 1e3 * across.amount},
          {"along_mm", 1e3 * along.amount},
          {"tilt_deg", tilt.amount * 180.0 / M_PI},
          {"across_floor_px", across.floor_px},
          {"along_floor_px", along.floor_px},
          {"tilt_floor_px", tilt.floor_px},
          {"beyond_range", across.beyond_range || along.beyond_range || tilt.beyond_range}};
      rows.push_back({target, free_frame ? "free (as a calibration)" : "fixed (mirror_fidelity)",
                      1e3 * across.amount, 1e3 * along.amount, tilt.amount * 180.0 / M_PI});
    }
  }
  const std::string note =
      "The largest camera displacement from F' (across, along the mirror's axis) and tilt (about "
      "the camera's x axis), one at a time, at which the best unified model fitted to the exact "
      "reflection (mirror_fidelity's refit, " +
      std::to_string(design.points.size()) +
      " points over the whole mirror) stays at or under "
      "the target rms; bisection of its logarithm in " +
      std::to_string(design.steps) +
      " steps from the range / 10^4. Frame fixed: the model in the true sensor frame "
      "(mirror_fidelity's floor); free: "
      "its frame fitted too, as a calibration's board poses let it (the viewpoint moves with a "
      "camera moved across the axis).";
  const json table = {
      {"title", "Tolerances of the camera's placement for a target projection error"},
      {"columns", {"target rms px", "model's frame", "across mm", "along mm", "tilt deg"}},
      {"rows", rows},
      {"note", note}};
  return {{"metrics", metrics}, {"tables", json::array({table})}};
}

}  // namespace omni3d
