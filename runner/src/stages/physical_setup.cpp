// The mono calibrations of the physical-model stages (physical_setup.h).
#include "physical_setup.h"

#include <Eigen/Geometry>
#include <set>

#include "omni3d/io/error.h"
#include "stages.h"
#include "stereo_scene.h"

namespace omni3d::stages {

std::vector<PhysicalPlacement> read_physical_placements(const ConfigNode& list) {
  std::vector<PhysicalPlacement> out;
  std::set<std::string> names;
  for (const ConfigNode& node : list.items()) {
    PhysicalPlacement p;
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

CatadioptricSensor placed_sensor(const PhysicalSetup& setup, const PhysicalPlacement& placement) {
  const Rigid3d nominal = CatadioptricSensor::nominal_placement(setup.mirror);
  const Eigen::Vector3d tilt(placement.tilt_rad.x(), placement.tilt_rad.y(), 0.0);
  const Eigen::Quaterniond rotation(physical::rotation_from_vector(tilt));
  return CatadioptricSensor(
      setup.mirror, setup.camera,
      Rigid3d(nominal.rotation * rotation, nominal.translation + placement.offset_m));
}

std::vector<CalibrationView> observe(const CatadioptricSensor& sensor, const PhysicalSetup& setup,
                                     const std::vector<Rigid3d>& poses, std::mt19937_64& rng) {
  std::vector<CalibrationView> views;
  for (size_t v = 0; v < poses.size(); ++v) {
    CalibrationView view{"view" + std::to_string(v), {}};
    for (const Eigen::Vector3d& p : setup.board.points()) {
      const auto px = observe_point(sensor, poses[v] * p, setup.noise_px, rng);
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

PhysicalSetup read_physical_setup(const ConfigNode& params) {
  PhysicalSetup setup;
  setup.mirror = read_mirror(params.at("mirror"));
  if (const std::string why = setup.mirror.invalid_reason(); !why.empty()) {
    throw params.at("mirror").error(why);
  }
  setup.camera = read_camera(params.at("camera"), setup.mirror);
  const ConfigNode board = params.at("board");
  setup.board = BoardSpec{board.at("cols").as_int(2, 100), board.at("rows").as_int(2, 100),
                          board.at("square").as_double(1e-3, 10.0)};
  setup.views = params.at("views").as_int(3, 1000);
  setup.noise_px = read_noise_px(params);
  setup.rim_sigma_px = params.get_or<double>("rim_sigma_px", 0.1);
  if (!(setup.rim_sigma_px > 0 && setup.rim_sigma_px <= 100)) {
    throw params.at("rim_sigma_px").error("must be in (0, 100]");
  }
  setup.known_mirror = params.get_or<bool>("known_mirror", true);
  setup.sampling = read_sampling(params);
  return setup;
}

PhysicalCalibrationOptions physical_options(const PhysicalSetup& setup,
                                            const CatadioptricSensor& truth, std::mt19937_64& rng) {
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

CalibrationReport calibrate_unified(const PhysicalSetup& setup,
                                    const std::vector<CalibrationView>& views) {
  CalibrationOptions options;
  options.init.principal_point =
      Eigen::Vector2d((setup.camera.width - 1) / 2.0, (setup.camera.height - 1) / 2.0);
  options.outlier_factor = 0.0;  // both models on the same views
  return calibrate(views, setup.board, options);
}

MonoCalibrations calibrate_mono(const PhysicalSetup& setup, const CatadioptricSensor& truth,
                                std::uint64_t seed, const std::string& stage) {
  const std::vector<Rigid3d> poses =
      draw_board_poses(truth, setup.board, setup.views, setup.sampling, seed, stage);
  std::mt19937_64 rng(seed + 1);
  const std::vector<CalibrationView> views = observe(truth, setup, poses, rng);
  MonoCalibrations out{calibrate_unified(setup, views), {}};
  out.physical =
      calibrate_physical(out.unified, views, setup.board, physical_options(setup, truth, rng));
  return out;
}

std::pair<std::vector<Eigen::Vector2d>, std::vector<Eigen::Vector2d>> observe_both(
    const CatadioptricSensor& low, const CatadioptricSensor& high, const Rigid3d& low_from_rig,
    const Rigid3d& high_from_rig, const PlacedBoard& board, double noise_px, std::mt19937_64& rng,
    const std::string& stage) {
  const auto in_low = observe_board(low, low_from_rig, board, noise_px, rng);
  const auto in_high = observe_board(high, high_from_rig, board, noise_px, rng);
  if (!in_low || !in_high) {
    throw EstimationError(stage + ": board '" + board.name + "' is not fully seen by both sensors");
  }
  return {*in_low, *in_high};
}

std::vector<StereoView> observe_pairs(const CatadioptricSensor& low, const CatadioptricSensor& high,
                                      const Rigid3d& low_from_rig, const Rigid3d& high_from_rig,
                                      const std::vector<PlacedBoard>& pairs, double noise_px,
                                      std::mt19937_64& rng, const std::string& stage) {
  std::vector<StereoView> views;
  for (const PlacedBoard& board : pairs) {
    auto [in_low, in_high] =
        observe_both(low, high, low_from_rig, high_from_rig, board, noise_px, rng, stage);
    views.push_back(
        {board.name, board.spec.points(), std::move(in_low), std::move(in_high), false});
  }
  return views;
}

}  // namespace omni3d::stages
