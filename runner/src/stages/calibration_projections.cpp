// Stage "calibration_projections": paper Table 1 for a sensor design, from exact projections.
//
// Board views are drawn around the sensor as in the rendered stage (calibration.cpp), their
// corners projected exactly through the real mirror (CatadioptricSensor::project_exact, the
// renderer's forward map) plus Gaussian noise per axis: no rendering or detection, so a design
// study can calibrate every design in a fraction of a second. The estimator (calibrate(), eq 7,
// no guess but the image centre as the principal point) sees only these pixels. Table 1: the
// projections of board points by the estimated model and board poses against their exact,
// noise-free projections, on `table1_points` points spread over the views.
//
//   params:
//     sensor: {mirror: {a, b, rim_radius}, camera: {focal_px, width, height, principal_point}}
//     noise_px: 0.2                      # std of the noise on every corner pixel, per axis
//     board: {cols: 9, rows: 6, square: 0.04}
//     calibration_views: 8
//     poses: {distance_m: [0.45, 0.9], zs: [-0.15, 0.45], max_tilt_deg: 35}
//     table1_points: 150
#include <random>

#include "board_views.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/io/error.h"
#include "omni3d/reports/format.h"
#include "omni3d/reports/paper_values.h"
#include "stages.h"
#include "stereo_scene.h"

namespace omni3d {
namespace {

using nlohmann::json;

}  // namespace

json run_calibration_projections_stage(const ConfigNode& params, StageContext& ctx) {
  const CatadioptricSensor sensor = stages::read_sensor(params.at("sensor"));
  const double noise_px = stages::read_noise_px(params);
  const ConfigNode board_node = params.at("board");
  const BoardSpec board{board_node.at("cols").as_int(2, 100), board_node.at("rows").as_int(2, 100),
                        board_node.at("square").as_double(1e-3, 10.0)};
  const int views = params.at("calibration_views").as_int(2, 1000);
  const stages::PoseSampling sampling = stages::read_sampling(params);
  const int table1_points = params.get_or<int>("table1_points", paper::kTable1NumPoints);
  ctx.params_read();

  const std::vector<Rigid3d> poses =
      stages::draw_board_poses(sensor, board, views, sampling, ctx.seed, "calibration_projections");
  std::mt19937_64 noise_rng(ctx.seed + 1);
  std::vector<CalibrationView> observed;
  for (size_t v = 0; v < poses.size(); ++v) {
    CalibrationView view{"view" + std::to_string(v), {}};
    for (const Eigen::Vector3d& p : board.points()) {
      const auto px = stages::observe_point(sensor, poses[v] * p, noise_px, noise_rng);
      if (!px)
        throw EstimationError("calibration_projections: noise pushed a corner off the image");
      view.corners_px.push_back(*px);
    }
    observed.push_back(std::move(view));
  }
  CalibrationOptions options;
  options.init.principal_point =
      Eigen::Vector2d((sensor.camera().width - 1) / 2.0, (sensor.camera().height - 1) / 2.0);
  options.compute_covariance = false;
  const CalibrationReport report = calibrate(observed, board, options);

  // Scoring: the estimated model and poses against the exact, noise-free projections.
  std::vector<double> errors;
  for (const ViewResult& view : report.views) {
    const size_t v = std::stoul(view.name.substr(4));
    for (const Eigen::Vector3d& p : board.points()) {
      Eigen::Vector2d estimated, exact;
      if (report.camera.project(view.sensor_from_board * p, &estimated) &&
          sensor.project_exact(poses[v] * p, &exact)) {
        errors.push_back((estimated - exact).norm());
      }
    }
  }
  const stages::Stats table1 = stages::stats(stages::table1_subset(errors, table1_points));
  const json metrics = {{"views", views},
                        {"views_used", static_cast<int>(report.views.size())},
                        {"rms_px", report.rms_px},
                        {"table1", stages::stats_json(table1)},
                        {"all_corners", stages::stats_json(stages::stats(errors))}};
  const std::string note =
      std::to_string(table1.count) + " board points of " + std::to_string(report.views.size()) +
      " views: estimated model and board poses vs the exact projection through the mirror. "
      "Corners: exact projections + " +
      reports::format_number(noise_px) + " px Gaussian noise per axis (no rendering/detection).";
  return {{"metrics", metrics},
          {"tables", json::array({stages::table1_table(table1, note)})},
          {"files", json::array()}};
}

}  // namespace omni3d
