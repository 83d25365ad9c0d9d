// Stage "physical_triangulation" (issue 25 part 3): paper Table 5's geometry (the 10 cm rig, six
// boards for its relative pose, five grids on three walls) with both sensors' cameras displaced
// off F' and tilted. For each placement: each sensor calibrated from its own board views
// (physical_setup.h) with the unified model and with the physical one, the rig's relative pose
// from the pairs with each (calibrate_stereo; calibrate_stereo_physical), and the grids' corners
// triangulated with each (optimal angular on the unified bearings; rays with their own origins,
// refined by reprojection). Scored against the true corners in the low sensor's frame, after the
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
#include <random>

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

// Each sensor's unified and physical calibration from its own board views (seed apart).
struct MonoCalibrations {
  CalibrationReport unified;
  PhysicalCalibrationReport physical;
};

MonoCalibrations calibrate_mono(const stages::PhysicalSetup& setup, const CatadioptricSensor& truth,
                                std::uint64_t seed) {
  const std::vector<Rigid3d> poses = stages::draw_board_poses(
      truth, setup.board, setup.views, setup.sampling, seed, "physical_triangulation");
  std::mt19937_64 rng(seed + 1);
  const std::vector<CalibrationView> views = stages::observe(truth, setup, poses, rng);
  MonoCalibrations out{stages::calibrate_unified(setup, views), {}};
  out.physical = calibrate_physical(out.unified, views, setup.board,
                                    stages::physical_options(setup, truth, rng));
  return out;
}

std::vector<StereoView> observe_pairs(const Sensors& sensors, const Rig& rig,
                                      std::mt19937_64& rng) {
  std::vector<StereoView> views;
  for (const stages::PlacedBoard& board : rig.pairs) {
    const auto low =
        stages::observe_board(sensors.low, rig.low_from_rig, board, rig.pair_noise_px, rng);
    const auto high =
        stages::observe_board(sensors.high, rig.high_from_rig, board, rig.pair_noise_px, rng);
    if (!low || !high) {
      throw EstimationError("physical_triangulation: pair board '" + board.name +
                            "' is not fully seen by both sensors");
    }
    views.push_back({board.name, board.spec.points(), *low, *high, false});
  }
  return views;
}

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

// Every grid corner's exact pixels (plus grid noise) triangulated by `triangulate` (a point in
// the estimated low frame or nullopt), mapped into the true one, against its true position.
template <typename Triangulate>
Errors grid_errors(const Sensors& sensors, const Rig& rig, const Rigid3d& est_from_true,
                   std::uint64_t seed, const Triangulate& triangulate) {
  std::mt19937_64 rng(seed + 3);  // the same pixels for both models
  const Rigid3d true_from_est = est_from_true.inverse();
  Errors errors;
  for (const stages::PlacedBoard& grid : rig.grids) {
    const auto low =
        stages::observe_board(sensors.low, rig.low_from_rig, grid, rig.grid_noise_px, rng);
    const auto high =
        stages::observe_board(sensors.high, rig.high_from_rig, grid, rig.grid_noise_px, rng);
    if (!low || !high) {
      throw EstimationError("physical_triangulation: grid '" + grid.name +
                            "' is not fully seen by both sensors");
    }
    const Rigid3d low_from_board = rig.low_from_rig * grid.rig_from_board;
    const Eigen::Vector3d normal = low_from_board.rotation * Eigen::Vector3d::UnitZ();
    const std::vector<Eigen::Vector3d> points = grid.spec.points();
    for (size_t k = 0; k < points.size(); ++k) {
      const std::optional<Eigen::Vector3d> p = triangulate((*low)[k], (*high)[k]);
      if (!p) {
        ++errors.failed;
        continue;
      }
      errors.add(true_from_est * *p, low_from_board * points[k], normal,
                 low_from_board.translation);
    }
  }
  return errors;
}

json unified_metrics(const Sensors& sensors, const Rig& rig, const MonoCalibrations& low,
                     const MonoCalibrations& high, const std::vector<StereoView>& pairs,
                     std::uint64_t seed) {
  StereoCalibrationOptions options;
  options.refine_intrinsics = false;  // the mono calibrations held, as for the physical rig
  const StereoCalibrationReport stereo =
      calibrate_stereo(low.unified.camera, high.unified.camera, pairs, options);
  const Rigid3d est_from_true = low_est_from_true(rig, stereo.low_from_board);
  const Errors errors = grid_errors(
      sensors, rig, est_from_true, seed, [&](const Eigen::Vector2d& l, const Eigen::Vector2d& h) {
        Eigen::Vector3d bl, bh;
        std::optional<Eigen::Vector3d> out;
        if (!stereo.rig.low.lift(l, &bl) || !stereo.rig.high.lift(h, &bh)) return out;
        const Triangulation t = triangulate_optimal_angular(stereo.rig.high_from_low, bl, bh);
        if (t.in_front()) out = t.point_in_a;
        return out;
      });
  json m = errors.to_json();
  m["baseline_error_mm"] = 1e3 * std::abs(stereo.rig.baseline_m() - rig.baseline);
  m["stereo_rms_px"] = stereo.rms_px;
  return m;
}

json physical_metrics(const Sensors& sensors, const Rig& rig, const MonoCalibrations& low,
                      const MonoCalibrations& high, const std::vector<StereoView>& pairs,
                      std::uint64_t seed) {
  const PhysicalStereoReport stereo =
      calibrate_stereo_physical(low.physical.camera, high.physical.camera, pairs);
  const Rigid3d est_from_true = low_est_from_true(rig, stereo.low_from_board);
  const Errors errors = grid_errors(
      sensors, rig, est_from_true, seed, [&](const Eigen::Vector2d& l, const Eigen::Vector2d& h) {
        const PhysicalPoint p = triangulate_physical(stereo.rig, l, h);
        std::optional<Eigen::Vector3d> out;
        if (p.ok) out = p.refined_in_low;
        return out;
      });
  json m = errors.to_json();
  m["baseline_error_mm"] =
      1e3 * std::abs(stereo.rig.high_from_low.translation.norm() - rig.baseline);
  m["baseline_std_mm"] = 1e3 * stereo.baseline_std_m;
  m["stereo_rms_px"] = stereo.rms_px;
  return m;
}

json placement_metrics(const stages::PhysicalSetup& setup, const Rig& rig,
                       const stages::PhysicalPlacement& placement, std::uint64_t seed) {
  const Sensors sensors{stages::placed_sensor(setup, placement),
                        stages::placed_sensor(setup, placement)};
  const MonoCalibrations low = calibrate_mono(setup, sensors.low, seed);
  const MonoCalibrations high = calibrate_mono(setup, sensors.high, seed + 100);
  std::mt19937_64 rng(seed + 2);
  const std::vector<StereoView> pairs = observe_pairs(sensors, rig, rng);
  json unified = unified_metrics(sensors, rig, low, high, pairs, seed);
  json physical = physical_metrics(sensors, rig, low, high, pairs, seed);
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

json table_row(const stages::PhysicalPlacement& placement, const json& m) {
  const json& u = m["unified"];
  const json& p = m["physical"];
  return json::array({placement.name, u["point_mean_mm"], p["point_mean_mm"],
                      m["unified_over_physical"], u["plane_mean_mm"], p["plane_mean_mm"],
                      u["baseline_error_mm"], p["baseline_error_mm"]});
}

}  // namespace

json run_physical_triangulation_stage(const ConfigNode& params, StageContext& ctx) {
  const stages::PhysicalSetup setup = stages::read_physical_setup(params);
  const Rig rig = read_rig(params);
  const std::vector<stages::PhysicalPlacement> placements =
      stages::read_physical_placements(params.at("placements"));
  ctx.params_read();
  json metrics = json::object(), rows = json::array();
  for (const stages::PhysicalPlacement& placement : placements) {
    const json m = placement_metrics(setup, rig, placement, ctx.seed);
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
      "corners in the low sensor's frame, each model's frame aligned on the pair boards.";
  const json table = {
      {"title", "Table 5's grids triangulated with the unified and the physical model"},
      {"columns",
       {"camera placement", "unified 3-D error mm", "physical 3-D error mm", "unified / physical",
        "unified plane mm", "physical plane mm", "unified baseline error mm",
        "physical baseline error mm"}},
      {"rows", rows},
      {"note", note}};
  return {{"metrics", metrics}, {"tables", json::array({table})}};
}

}  // namespace omni3d
