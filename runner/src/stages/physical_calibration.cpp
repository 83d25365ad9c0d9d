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
#include "stages.h"
#include "stereo_scene.h"

namespace omni3d {
namespace {

using nlohmann::json;

struct Placement {
  std::string name;
  Eigen::Vector3d offset_m;
  Eigen::Vector2d tilt_rad;  // about the camera's x and y axes
};

struct Setup {
  HyperbolicMirror mirror;
  PinholeCamera camera;
  BoardSpec board;
  int views = 0;
  double noise_px = 0, rim_sigma_px = 0;
  bool known_mirror = true;
  stages::PoseSampling sampling;
  stages::Correspondences grid;  // filled per placement
  std::vector<Eigen::Vector3d> grid_points;
};

std::vector<Placement> read_placements(const ConfigNode& list) {
  std::vector<Placement> out;
  std::set<std::string> names;
  for (const ConfigNode& node : list.items()) {
    Placement p;
    p.name = node.at("name").as_string();
    if (!names.insert(p.name).second) throw node.at("name").error("listed twice");
    const std::vector<double> offset = node.at("offset_mm").as_doubles(3);
    const std::vector<double> tilt = node.at("tilt_deg").as_doubles(2);
    for (double v : offset) {
      if (!(std::abs(v) <= 10.0)) throw node.at("offset_mm").error("each must be in [-10, 10]");
    }
    for (double v : tilt) {
      if (!(std::abs(v) <= 5.0)) throw node.at("tilt_deg").error("each must be in [-5, 5]");
    }
    p.offset_m = 1e-3 * Eigen::Vector3d(offset[0], offset[1], offset[2]);
    p.tilt_rad = M_PI / 180.0 * Eigen::Vector2d(tilt[0], tilt[1]);
    out.push_back(p);
  }
  if (out.empty()) throw list.error("needs at least one placement");
  return out;
}

CatadioptricSensor placed_sensor(const Setup& setup, const Placement& placement) {
  const Rigid3d nominal = CatadioptricSensor::nominal_placement(setup.mirror);
  const Eigen::Vector3d tilt(placement.tilt_rad.x(), placement.tilt_rad.y(), 0.0);
  const Eigen::Quaterniond rotation(physical::rotation_from_vector(tilt));
  return CatadioptricSensor(
      setup.mirror, setup.camera,
      Rigid3d(nominal.rotation * rotation, nominal.translation + placement.offset_m));
}

std::vector<CalibrationView> observe(const CatadioptricSensor& sensor, const Setup& setup,
                                     const std::vector<Rigid3d>& poses, std::mt19937_64& rng) {
  std::vector<CalibrationView> views;
  for (size_t v = 0; v < poses.size(); ++v) {
    CalibrationView view{"view" + std::to_string(v), {}};
    for (const Eigen::Vector3d& p : setup.board.points()) {
      const auto px = stages::observe_point(sensor, poses[v] * p, setup.noise_px, rng);
      if (!px) throw EstimationError("physical_calibration: noise pushed a corner off the image");
      view.corners_px.push_back(*px);
    }
    views.push_back(std::move(view));
  }
  return views;
}

// est_from_true: the rigid motion (no scale) that best maps the true corners onto the estimated.
Rigid3d est_from_true(const std::vector<ViewResult>& estimated, const std::vector<Rigid3d>& truth,
                      const BoardSpec& board) {
  const std::vector<Eigen::Vector3d> points = board.points();
  Eigen::Matrix3Xd from(3, estimated.size() * points.size()), to(3, from.cols());
  for (size_t v = 0; v < estimated.size(); ++v) {
    const size_t index = std::stoul(estimated[v].name.substr(4));
    for (size_t k = 0; k < points.size(); ++k) {
      from.col(v * points.size() + k) = truth[index] * points[k];
      to.col(v * points.size() + k) = estimated[v].sensor_from_board * points[k];
    }
  }
  const Eigen::Matrix4d t = Eigen::umeyama(from, to, false);
  return Rigid3d(Eigen::Matrix3d(t.topLeftCorner<3, 3>()), t.topRightCorner<3, 1>());
}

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

PhysicalCalibrationOptions physical_options(const Setup& setup, const CatadioptricSensor& truth,
                                            std::mt19937_64& rng) {
  PhysicalCalibrationOptions options;
  options.mirror = setup.mirror;
  if (setup.known_mirror) {
    options.fix("a");
    options.fix("b");
  }
  RimObservation rim;
  rim.sigma_px = setup.rim_sigma_px;
  if (!PhysicalCamera<double>::from_sensor(truth).rim_image(&rim.centre, &rim.radius_px)) {
    throw EstimationError("physical_calibration: the rim is not in front of the camera");
  }
  std::normal_distribution<double> noise(0.0, setup.rim_sigma_px);
  const double du = noise(rng), dv = noise(rng), dr = noise(rng);
  rim.centre += Eigen::Vector2d(du, dv);
  rim.radius_px += dr;
  options.rim = rim;
  return options;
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

CalibrationReport calibrate_unified(const Setup& setup, const std::vector<CalibrationView>& views) {
  CalibrationOptions options;
  options.init.principal_point =
      Eigen::Vector2d((setup.camera.width - 1) / 2.0, (setup.camera.height - 1) / 2.0);
  options.outlier_factor = 0.0;  // both models on the same views
  return calibrate(views, setup.board, options);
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
  return {{"grid_points", grid.points.size()},
          {"noise_floor_px", floor},
          {"unified", {{"calibration_rms_px", unified.rms_px}, {"grid", unified_error}}},
          {"physical", physical_placement_metrics(physical, truth, physical_error)},
          {"delta_bic", physical.unified.bic - physical.physical.bic},
          {"supports_physical", physical.unified.bic - physical.physical.bic > 10.0},
          {"verdict", physical.verdict}};
}

Setup read_setup(const ConfigNode& params) {
  Setup setup;
  setup.mirror = stages::read_mirror(params.at("mirror"));
  if (const std::string why = setup.mirror.invalid_reason(); !why.empty()) {
    throw params.at("mirror").error(why);
  }
  setup.camera = stages::read_camera(params.at("camera"), setup.mirror);
  const ConfigNode board = params.at("board");
  setup.board = BoardSpec{board.at("cols").as_int(2, 100), board.at("rows").as_int(2, 100),
                          board.at("square").as_double(1e-3, 10.0)};
  setup.views = params.at("views").as_int(3, 1000);
  setup.noise_px = stages::read_noise_px(params);
  setup.rim_sigma_px = params.get_or<double>("rim_sigma_px", 0.1);
  if (!(setup.rim_sigma_px > 0 && setup.rim_sigma_px <= 100)) {
    throw params.at("rim_sigma_px").error("must be in (0, 100]");
  }
  setup.known_mirror = params.get_or<bool>("known_mirror", true);
  setup.sampling = stages::read_sampling(params);
  const ConfigNode grid = params.at("grid");
  const double inner = grid.get_or<double>("inner_radius_fraction", 0.1);
  if (!(inner > 0.0 && inner < 1.0)) {
    throw grid.at("inner_radius_fraction").error("must be in (0, 1)");
  }
  const std::vector<double> distances = stages::read_list(params, "distances_m", 0.05, 1e4);
  if (distances.empty()) throw params.at("distances_m").error("needs at least one distance");
  setup.grid_points =
      stages::mirror_grid_points(setup.mirror, grid.at("radial").as_int(2, 2000),
                                 grid.at("azimuthal").as_int(3, 4000), inner, distances);
  return setup;
}

json table_row(const Placement& placement, const json& m) {
  const json& u = m["unified"];
  const json& p = m["physical"];
  return json::array({placement.name, m["noise_floor_px"], u["grid"]["rms_px"], u["grid"]["max_px"],
                      p["grid"]["rms_px"], p["grid"]["max_px"], p["offset_error_mm"],
                      p["tilt_error_deg"], m["delta_bic"]});
}

}  // namespace

json run_physical_calibration_stage(const ConfigNode& params, StageContext& ctx) {
  const Setup setup = read_setup(params);
  const std::vector<Placement> placements = read_placements(params.at("placements"));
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
  json table = {
      {"title", "Unified and physical calibration against the exact reflection"},
      {"columns",
       {"camera placement", "floor rms px", "unified rms px", "unified max px", "physical rms px",
        "physical max px", "offset error mm", "tilt error deg", "delta BIC"}},
      {"rows", rows},
      {"note", note}};
  return {{"metrics", metrics}, {"tables", json::array({table})}};
}

}  // namespace omni3d
