// Stage "physical_triangulation" (issue 25 part 3): paper Table 5's geometry (the 10 cm rig, six
// boards for its relative pose, five grids on three walls) with both sensors' cameras displaced
// off F' and tilted. For each placement: each sensor calibrated from its own board views
// (physical_setup.h) with the unified model and with the physical one, the rig's relative pose
// from the pairs with each (calibrate_stereo; calibrate_stereo_physical), and the grids' corners
// triangulated with each (optimal angular on the unified bearings; rays with their own origins,
// refined by reprojection), and the epipolar curve of every 9th corner with each (epipolar_curve.h)
// against its true match. Scored against the true corners in the low sensor's frame, after the
// rigid motion that best maps the true pair boards onto the estimated ones (each model's sensor
// frame is its own: the unified one's effective viewpoint is not F).
//
//   params: (mono calibration: physical_setup.h) and
//     baseline: 0.10
//     pair_noise_px: 0.1            # on the pairs' corners (the rig's relative pose)
//     grid_noise_px: 0.0            # on the grids' corners (0: Table 5's checked stage)
//     pairs: [{cols, rows, square, centre, facing}, ...]   # rig frame (stereo_scene.h)
//     grids: [{name, cols, rows, square, centre, facing}, ...]
//     placements: [...]             # both sensors' cameras moved alike
#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <random>

#include "figure_data.h"
#include "omni3d/geometry/epipolar_curve.h"
#include "omni3d/geometry/triangulation.h"
#include "omni3d/io/error.h"
#include "omni3d/stereo/physical_stereo.h"
#include "omni3d/stereo/stereo_calibration.h"
#include "physical_setup.h"
#include "stages.h"
#include "stereo_scene.h"

namespace omni3d {
namespace {

using nlohmann::json;

struct Rig {
  double baseline = 0;
  Rigid3d low_from_rig, high_from_rig;
  double pair_noise_px = 0, grid_noise_px = 0;
  std::vector<stages::PlacedBoard> pairs, grids;
};

struct Sensors {
  CatadioptricSensor low, high;
};

using stages::MonoCalibrations;
constexpr const char* kStage = "physical_triangulation";

// est_from_true of the low sensor: from the true pair boards onto the estimated ones.
Rigid3d low_est_from_true(const Rig& rig, const std::vector<Rigid3d>& low_from_board) {
  std::vector<ViewResult> estimated;
  std::vector<Rigid3d> truth;
  for (size_t i = 0; i < rig.pairs.size(); ++i) {
    ViewResult v;
    v.name = "view" + std::to_string(i);
    v.sensor_from_board = low_from_board[i];
    estimated.push_back(v);
    truth.push_back(rig.low_from_rig * rig.pairs[i].rig_from_board);
  }
  return stages::est_from_true(estimated, truth, rig.pairs[0].spec);
}

struct Errors {
  double sum_mm = 0, plane_sum_mm = 0, worst_mm = 0;
  int n = 0, failed = 0;
  void add(const Eigen::Vector3d& estimate, const Eigen::Vector3d& truth,
           const Eigen::Vector3d& normal, const Eigen::Vector3d& on_plane) {
    const double e = 1e3 * (estimate - truth).norm();
    sum_mm += e, worst_mm = std::max(worst_mm, e);
    plane_sum_mm += 1e3 * std::abs(normal.dot(estimate - on_plane));
    ++n;
  }
  json to_json() const {
    return {{"point_mean_mm", n ? sum_mm / n : NAN},
            {"point_max_mm", worst_mm},
            {"plane_mean_mm", n ? plane_sum_mm / n : NAN},
            {"failed", failed}};
  }
};

// Every grid corner: its pixels in both images (exact plus grid noise) and, for scoring, its
// true position and wall plane in the low sensor's frame.
struct GridCorner {
  Eigen::Vector2d low, high;
  Eigen::Vector3d truth, normal, on_plane;
};

std::vector<GridCorner> observe_grids(const Sensors& sensors, const Rig& rig, std::uint64_t seed) {
  std::mt19937_64 rng(seed + 3);
  std::vector<GridCorner> corners;
  for (const stages::PlacedBoard& grid : rig.grids) {
    const auto [low, high] =
        stages::observe_both(sensors.low, sensors.high, rig.low_from_rig, rig.high_from_rig, grid,
                             rig.grid_noise_px, rng, kStage);
    const Rigid3d low_from_board = rig.low_from_rig * grid.rig_from_board;
    const std::vector<Eigen::Vector3d> points = grid.spec.points();
    for (size_t k = 0; k < points.size(); ++k) {
      corners.push_back({low[k], high[k], low_from_board * points[k],
                         low_from_board.rotation * Eigen::Vector3d::UnitZ(),
                         low_from_board.translation});
    }
  }
  return corners;
}

// Every corner triangulated by `triangulate` (a point in the estimated low frame or nullopt),
// mapped into the true one, against its true position.
template <typename Triangulate>
Errors grid_errors(const std::vector<GridCorner>& corners, const Rigid3d& est_from_true,
                   const Triangulate& triangulate) {
  const Rigid3d true_from_est = est_from_true.inverse();
  Errors errors;
  for (const GridCorner& c : corners) {
    const std::optional<Eigen::Vector3d> p = triangulate(c.low, c.high);
    if (!p) {
      ++errors.failed;
      continue;
    }
    errors.add(true_from_est * *p, c.truth, c.normal, c.on_plane);
  }
  return errors;
}

// How far each picked corner's pixel in the high image lies from the epipolar curve (`curves`
// of its low pixel): every kEpipolarStride-th corner.
constexpr size_t kEpipolarStride = 9;
template <typename Curves>
std::vector<double> epipolar_misses(const std::vector<GridCorner>& corners, const Curves& curves) {
  std::vector<double> out;
  for (size_t k = 0; k < corners.size(); k += kEpipolarStride) {
    out.push_back(distance_to_polylines(curves(corners[k].low), corners[k].high));
  }
  return out;
}

double mean_of(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? NAN : sum / v.size();
}

EpipolarCurveOptions curve_options() {
  EpipolarCurveOptions options;
  options.samples = 2000;
  return options;
}

json unified_metrics(const std::vector<GridCorner>& corners, const Rig& rig,
                     const MonoCalibrations& low, const MonoCalibrations& high,
                     const std::vector<StereoView>& pairs, std::vector<double>* misses) {
  StereoCalibrationOptions options;
  options.refine_intrinsics = false;  // the mono calibrations held, as for the physical rig
  const StereoCalibrationReport stereo =
      calibrate_stereo(low.unified.camera, high.unified.camera, pairs, options);
  const Rigid3d est_from_true = low_est_from_true(rig, stereo.low_from_board);
  const Errors errors =
      grid_errors(corners, est_from_true, [&](const Eigen::Vector2d& l, const Eigen::Vector2d& h) {
        Eigen::Vector3d bl, bh;
        std::optional<Eigen::Vector3d> out;
        if (!stereo.rig.low.lift(l, &bl) || !stereo.rig.high.lift(h, &bh)) return out;
        const Triangulation t = triangulate_optimal_angular(stereo.rig.high_from_low, bl, bh);
        if (t.in_front()) out = t.point_in_a;
        return out;
      });
  *misses = epipolar_misses(corners, [&](const Eigen::Vector2d& px) {
    return epipolar_curve(stereo.rig.low, stereo.rig.high, stereo.rig.high_from_low, px,
                          curve_options());
  });
  json m = errors.to_json();
  m["epipolar_miss_px"] = mean_of(*misses);
  m["baseline_error_mm"] = 1e3 * std::abs(stereo.rig.baseline_m() - rig.baseline);
  m["stereo_rms_px"] = stereo.rms_px;
  return m;
}

json physical_metrics(const std::vector<GridCorner>& corners, const Rig& rig,
                      const MonoCalibrations& low, const MonoCalibrations& high,
                      const std::vector<StereoView>& pairs, std::vector<double>* misses) {
  const PhysicalStereoReport stereo =
      calibrate_stereo_physical(low.physical.camera, high.physical.camera, pairs);
  const Rigid3d est_from_true = low_est_from_true(rig, stereo.low_from_board);
  const Errors errors =
      grid_errors(corners, est_from_true, [&](const Eigen::Vector2d& l, const Eigen::Vector2d& h) {
        const PhysicalPoint p = triangulate_physical(stereo.rig, l, h);
        std::optional<Eigen::Vector3d> out;
        if (p.ok) out = p.refined_in_low;
        return out;
      });
  *misses = epipolar_misses(corners, [&](const Eigen::Vector2d& px) {
    return epipolar_curve_noncentral(stereo.rig.low, stereo.rig.high, stereo.rig.high_from_low, px,
                                     curve_options());
  });
  json m = errors.to_json();
  m["epipolar_miss_px"] = mean_of(*misses);
  m["baseline_error_mm"] =
      1e3 * std::abs(stereo.rig.high_from_low.translation.norm() - rig.baseline);
  m["baseline_std_mm"] = 1e3 * stereo.baseline_std_m;
  m["stereo_rms_px"] = stereo.rms_px;
  return m;
}

// The per-corner epipolar misses of both models, for the figure.
struct Misses {
  std::vector<double> unified, physical;
};

json placement_metrics(const stages::PhysicalSetup& setup, const Rig& rig,
                       const stages::PhysicalPlacement& placement, std::uint64_t seed,
                       Misses* misses) {
  const Sensors sensors{stages::placed_sensor(setup, placement),
                        stages::placed_sensor(setup, placement)};
  const MonoCalibrations low = stages::calibrate_mono(setup, sensors.low, seed, kStage);
  const MonoCalibrations high = stages::calibrate_mono(setup, sensors.high, seed + 100, kStage);
  std::mt19937_64 rng(seed + 2);
  const std::vector<StereoView> pairs =
      stages::observe_pairs(sensors.low, sensors.high, rig.low_from_rig, rig.high_from_rig,
                            rig.pairs, rig.pair_noise_px, rng, kStage);
  const std::vector<GridCorner> corners = observe_grids(sensors, rig, seed);
  json unified = unified_metrics(corners, rig, low, high, pairs, &misses->unified);
  json physical = physical_metrics(corners, rig, low, high, pairs, &misses->physical);
  const double ratio =
      unified["point_mean_mm"].get<double>() / physical["point_mean_mm"].get<double>();
  return {{"unified", unified},
          {"physical", physical},
          {"unified_over_physical", ratio},
          {"delta_bic_low", low.physical.unified.bic - low.physical.physical.bic}};
}

Rig read_rig(const ConfigNode& params) {
  Rig rig;
  rig.baseline = params.at("baseline").as_double(1e-3, 10.0);
  rig.low_from_rig = stages::rig_from_sensor_at(0.0).inverse();
  rig.high_from_rig = stages::rig_from_sensor_at(rig.baseline).inverse();
  rig.pair_noise_px = params.get_or<double>("pair_noise_px", 0.1);
  rig.grid_noise_px = params.get_or<double>("grid_noise_px", 0.0);
  for (const char* key : {"pair_noise_px", "grid_noise_px"}) {
    const double v = params.get_or<double>(key, 0.0);
    if (!(v >= 0.0 && v <= 100.0)) throw params.at(key).error("must be in [0, 100]");
  }
  rig.pairs = stages::read_boards(params.at("pairs"));
  rig.grids = stages::read_boards(params.at("grids"));
  if (rig.pairs.size() < 2) throw params.at("pairs").error("needs at least two boards");
  for (const stages::PlacedBoard& b : rig.pairs) {
    if ((b.spec.cols + b.spec.rows) % 2 == 0) {
      throw params.at("pairs").error("a board with cols + rows even has an ambiguous order");
    }
  }
  return rig;
}

// The distance of each picked corner from its epipolar curve, both models, one placement.
json epipolar_figure(const std::filesystem::path& out_dir, const std::string& placement,
                     const Misses& misses) {
  json series = json::array();
  for (const auto& [label, values] :
       {std::pair{"unified model (central curve)", &misses.unified},
        std::pair{"physical model (non-central curve)", &misses.physical}}) {
    json x = json::array(), y = json::array();
    for (size_t i = 0; i < values->size(); ++i) {
      x.push_back(static_cast<int>(i * kEpipolarStride));
      y.push_back(std::max((*values)[i], 1e-6));
    }
    series.push_back({{"label", label}, {"x", x}, {"y", y}, {"style", "points"}});
  }
  const json panel = {{"kind", "xy"},
                      {"series", series},
                      {"logy", true},
                      {"xlabel", "grid corner"},
                      {"ylabel", "distance of the corner from its epipolar curve (px)"},
                      {"title", placement}};
  return stages::figure(out_dir, "epipolar_misses",
                        "Epipolar curves of the non-central pair against the true matches",
                        "Each picked grid corner of the low image gives its epipolar curve in the "
                        "high image through each model's estimated rig (the unified model's "
                        "central curve; the physical model's pixels whose rays meet the corner's "
                        "ray); the distance of the corner's true pixel in the high image from it. "
                        "Placement: " +
                            placement + " (the last listed).",
                        {panel});
}

json table_row(const stages::PhysicalPlacement& placement, const json& m) {
  const json& u = m["unified"];
  const json& p = m["physical"];
  return json::array({placement.name, u["point_mean_mm"], p["point_mean_mm"],
                      m["unified_over_physical"], u["plane_mean_mm"], p["plane_mean_mm"],
                      u["baseline_error_mm"], p["baseline_error_mm"], u["epipolar_miss_px"],
                      p["epipolar_miss_px"]});
}

}  // namespace

json run_physical_triangulation_stage(const ConfigNode& params, StageContext& ctx) {
  const stages::PhysicalSetup setup = stages::read_physical_setup(params);
  const Rig rig = read_rig(params);
  const std::vector<stages::PhysicalPlacement> placements =
      stages::read_physical_placements(params.at("placements"));
  ctx.params_read();
  json metrics = json::object(), rows = json::array();
  Misses misses;
  for (const stages::PhysicalPlacement& placement : placements) {
    const json m = placement_metrics(setup, rig, placement, ctx.seed, &misses);
    rows.push_back(table_row(placement, m));
    metrics[placement.name] = m;
  }
  const std::string note =
      "Both sensors' cameras placed alike; each sensor calibrated from " +
      std::to_string(setup.views) + " board views (corners exact + " +
      stages::label_number(setup.noise_px) + " px), the rig from " +
      std::to_string(rig.pairs.size()) + " pairs (+ " + stages::label_number(rig.pair_noise_px) +
      " px), the grids' corners exact + " + stages::label_number(rig.grid_noise_px) +
      " px. Unified: optimal angular triangulation of the unified bearings; physical: midpoint of "
      "the two rays with their own origins, refined by reprojection. 3-D error against the true "
      "corners in the low sensor's frame, each model's frame aligned on the pair boards. "
      "Epipolar miss: the mean distance of every 9th grid corner's pixel in the high image from "
      "the epipolar curve of its pixel in the low one (the physical model's: the pixels whose "
      "rays meet its ray).";
  const json table = {
      {"title", "Table 5's grids triangulated with the unified and the physical model"},
      {"columns",
       {"camera placement", "unified 3-D error mm", "physical 3-D error mm", "unified / physical",
        "unified plane mm", "physical plane mm", "unified baseline error mm",
        "physical baseline error mm", "unified epipolar miss px", "physical epipolar miss px"}},
      {"rows", rows},
      {"note", note}};
  return {{"metrics", metrics},
          {"tables", json::array({table})},
          {"figures", json::array({epipolar_figure(ctx.out_dir, placements.back().name, misses)})}};
}

}  // namespace omni3d
