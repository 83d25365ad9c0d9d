// Stage "physical_calibration" (issue 25): for each camera placement off F' (displaced, tilted),
// board views whose corners are projected exactly through the real mirror (the renderer's
// reflection, CatadioptricSensor::project_exact) plus noise, calibrated with the unified model
// (calibrate(), eq 7) and then the physical model (calibrate_physical()); each scored against
// the exact reflection of points over the whole mirror at distances unlike the boards'
// (mirror_grid.h), and by its recovered placement and mirror.
//
// Scoring frames: a calibration's sensor frame is its own (the unified model's at its effective
// viewpoint); the rigid motion that best maps its estimated board corners onto the true ones
// (Umeyama, no scale) carries the test points into it, alike for both models.
//
//   params:
//     mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}
//     camera: {width: 1024, height: 1024, rim_fill: 0.95}
//     board: {cols: 8, rows: 6, square: 0.04}
//     views: 24
//     noise_px: 0.1                 # per axis, on every corner
//     rim_sigma_px: 0.1             # the border circle's noise (and its weight in the fit)
//     known_mirror: true            # a, b held at the mirror's drawing; false: estimated too
//     poses: {distance_m: [0.3, 1.2], zs: [-0.15, 0.45], max_tilt_deg: 35}
//     grid: {radial: 20, azimuthal: 36, inner_radius_fraction: 0.1}
//     distances_m: [1, 10]
//     placements:                   # offset of the camera centre from F' (sensor frame, mm)
//       - {name: across_2mm, offset_mm: [2, 0, 0], tilt_deg: [0, 0]}   # tilt about camera x, y
#include <Eigen/Geometry>
#include <random>
#include <set>

#include "board_views.h"
#include "mirror_grid.h"
#include "omni3d/calib/physical_calibration.h"
#include "omni3d/io/error.h"
#include "physical_setup.h"
#include "stages.h"
#include "stereo_scene.h"

namespace omni3d {
namespace {

using nlohmann::json;
using Placement = stages::PhysicalPlacement;
using stages::calibrate_unified;
using stages::est_from_true;
using stages::observe;
using stages::physical_options;
using stages::placed_sensor;

// The mono calibration's setup and the test points over the whole mirror.
struct Setup : stages::PhysicalSetup {
  std::vector<Eigen::Vector3d> grid_points;
};

// rms and max pixel error of `project` on the exact map; a point it cannot project counts as
// `unseen`.
template <typename Project>
json grid_error(const stages::Correspondences& grid, const Rigid3d& est_from_true,
                const Project& project) {
  double sum = 0.0, worst = 0.0;
  int seen = 0;
  for (size_t i = 0; i < grid.points.size(); ++i) {
    Eigen::Vector2d px;
    if (!project(est_from_true * grid.points[i], &px)) continue;
    const double e = (px - grid.pixels[i]).norm();
    sum += e * e;
    worst = std::max(worst, e);
    ++seen;
  }
  return {{"rms_px", seen > 0 ? std::sqrt(sum / seen) : NAN},
          {"max_px", worst},
          {"unseen", static_cast<int>(grid.points.size()) - seen}};
}

// The physical fit's errors against the truth, also in units of its reported std.
json physical_placement_metrics(const PhysicalCalibrationReport& physical,
                                const CatadioptricSensor& truth, const json& grid) {
  using namespace physical;
  const PhysicalCamera<double> expected = PhysicalCamera<double>::from_sensor(truth);
  const Rigid3d estimated = physical.camera.sensor_from_camera();
  const auto& p = physical.camera.params();
  const auto& s = physical.std_dev;
  const double offset_m = (estimated.translation - truth.camera_centre()).norm();
  const double tilt_rad = estimated.rotation.angularDistance(truth.sensor_from_camera().rotation);
  const double offset_std_m = Eigen::Vector3d(s[kOffsetX], s[kOffsetY], s[kOffsetZ]).norm();
  const double tilt_std_rad = Eigen::Vector2d(s[kTiltX], s[kTiltY]).norm();
  return {{"calibration_rms_px", physical.rms_px},
          {"grid", grid},
          {"offset_error_mm", 1e3 * offset_m},
          {"offset_std_mm", 1e3 * offset_std_m},
          {"offset_error_sigmas", offset_m / offset_std_m},
          {"tilt_error_deg", tilt_rad * 180.0 / M_PI},
          {"tilt_std_deg", tilt_std_rad * 180.0 / M_PI},
          {"tilt_error_sigmas", tilt_rad / tilt_std_rad},
          {"a_error_pct", 100.0 * std::abs(p[kA] / expected.params()[kA] - 1.0)},
          {"b_error_pct", 100.0 * std::abs(p[kB] / expected.params()[kB] - 1.0)}};
}

// Where a and b were estimated, their std (the inverse Fisher information scaled by the
// residual variance, calibrate_physical) and their errors in units of it: what tells whether
// the data determine the mirror's scale.
void add_mirror_std(const PhysicalCalibrationReport& physical, const CatadioptricSensor& truth,
                    json* metrics) {
  using namespace physical;
  const PhysicalCamera<double> expected = PhysicalCamera<double>::from_sensor(truth);
  for (const auto& [index, name] : {std::pair{kA, "a"}, std::pair{kB, "b"}}) {
    if (physical.fixed[index]) continue;
    const double value = physical.camera.params()[index], std = physical.std_dev[index];
    (*metrics)[std::string(name) + "_std_pct"] = 100.0 * std / value;
    (*metrics)[std::string(name) + "_error_sigmas"] =
        std::abs(value - expected.params()[index]) / std;
  }
}

// The noise floor: the unified model, exact at F', calibrated from the same board poses and
// noise with the camera at F', against the exact reflection at F'.
double noise_floor_px(const Setup& setup, const std::vector<Rigid3d>& poses, std::uint64_t seed) {
  const CatadioptricSensor central(setup.mirror, setup.camera,
                                   CatadioptricSensor::nominal_placement(setup.mirror));
  std::mt19937_64 rng(seed + 1);
  const CalibrationReport unified = calibrate_unified(setup, observe(central, setup, poses, rng));
  const json error = grid_error(
      stages::exact_map(central, setup.grid_points),
      est_from_true(unified.views, poses, setup.board),
      [&](const Eigen::Vector3d& p, Eigen::Vector2d* px) { return unified.camera.project(p, px); });
  return error["rms_px"].get<double>();
}

json placement_metrics(const Setup& setup, const Placement& placement, std::uint64_t seed) {
  const CatadioptricSensor truth = placed_sensor(setup, placement);
  const std::vector<Rigid3d> poses = stages::draw_board_poses(
      truth, setup.board, setup.views, setup.sampling, seed, "physical_calibration");
  std::mt19937_64 rng(seed + 1);
  const std::vector<CalibrationView> views = observe(truth, setup, poses, rng);
  const CalibrationReport unified = calibrate_unified(setup, views);
  const PhysicalCalibrationReport physical =
      calibrate_physical(unified, views, setup.board, physical_options(setup, truth, rng));

  const stages::Correspondences grid = stages::exact_map(truth, setup.grid_points);
  const auto unified_project = [&](const Eigen::Vector3d& p, Eigen::Vector2d* px) {
    return unified.camera.project(p, px);
  };
  const PhysicalCamera<double> unbounded(physical.camera.params(), 1e3 * setup.mirror.rim_radius);
  const auto physical_project = [&](const Eigen::Vector3d& p, Eigen::Vector2d* px) {
    return unbounded.project(p, px);
  };
  json unified_error =
      grid_error(grid, est_from_true(unified.views, poses, setup.board), unified_project);
  json physical_error =
      grid_error(grid, est_from_true(physical.views, poses, setup.board), physical_project);
  physical_error["mirror_frame"] = grid_error(grid, Rigid3d(), physical_project);
  const double floor = noise_floor_px(setup, poses, seed);
  unified_error["over_floor"] = unified_error["rms_px"].get<double>() / floor;
  physical_error["over_floor"] = physical_error["rms_px"].get<double>() / floor;
  json physical_metrics = physical_placement_metrics(physical, truth, physical_error);
  add_mirror_std(physical, truth, &physical_metrics);
  return {{"grid_points", grid.points.size()},
          {"noise_floor_px", floor},
          {"unified", {{"calibration_rms_px", unified.rms_px}, {"grid", unified_error}}},
          {"physical", physical_metrics},
          {"delta_bic", physical.unified.bic - physical.physical.bic},
          {"supports_physical", physical.unified.bic - physical.physical.bic > 10.0},
          {"verdict", physical.verdict}};
}

json table_row(const Placement& placement, const json& m) {
  const json& u = m["unified"];
  const json& p = m["physical"];
  const json held = "held";
  return json::array({placement.name, m["noise_floor_px"], u["grid"]["rms_px"], u["grid"]["max_px"],
                      p["grid"]["rms_px"], p["grid"]["max_px"], p["offset_error_mm"],
                      p["tilt_error_deg"], p["a_error_pct"], p.value("a_std_pct", held),
                      m["delta_bic"]});
}

}  // namespace

json run_physical_calibration_stage(const ConfigNode& params, StageContext& ctx) {
  Setup setup;
  static_cast<stages::PhysicalSetup&>(setup) = stages::read_physical_setup(params);
  setup.grid_points = stages::read_grid_points(params, setup.mirror);
  const std::vector<Placement> placements =
      stages::read_physical_placements(params.at("placements"));
  ctx.params_read();
  json metrics = json::object();
  json rows = json::array();
  for (size_t i = 0; i < placements.size(); ++i) {
    // The same seed for every placement: the same board poses (where each sensor sees them) and
    // noise, so that the placements differ by the camera alone.
    const json m = placement_metrics(setup, placements[i], ctx.seed);
    rows.push_back(table_row(placements[i], m));
    metrics[placements[i].name] = m;
  }
  const std::string note =
      std::to_string(setup.views) + " board views per placement, corners projected exactly + " +
      stages::label_number(setup.noise_px) + " px noise per axis, the rim's image + " +
      stages::label_number(setup.rim_sigma_px) + " px; a and b " +
      (setup.known_mirror ? "held at the mirror's drawing" : "estimated") +
      ". Grid: points over the whole mirror at the listed distances, exact reflection against "
      "each calibrated model (frames aligned on the board corners); floor: the unified model at F' "
      "calibrated from the same boards and noise. delta BIC > 10: the data "
      "support the physical model.";
  json table = {{"title", "Unified and physical calibration against the exact reflection"},
                {"columns",
                 {"camera placement", "floor rms px", "unified rms px", "unified max px",
                  "physical rms px", "physical max px", "offset error mm", "tilt error deg",
                  "a error %", "a std %", "delta BIC"}},
                {"rows", rows},
                {"note", note}};
  return {{"metrics", metrics}, {"tables", json::array({table})}};
}

}  // namespace omni3d
