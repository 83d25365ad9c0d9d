// Stage "corner_accuracy": corner refinement against truth on degraded renders (issue 12).
//
// Boards stand around the sensor (one image, `boards` of them at equal azimuth steps, their
// centres `distance_m` away at the given elevations, each turned `tilt_deg` about its vertical
// axis); the image is rendered with the `render` effects (noise, blur, degradation: defocus, JPEG,
// ...). The estimator's side, as in detection: the mirror circle (the sensor's rim) -> the
// approximate model; each board's exact corners displaced by `start_offset_px` (a detector's
// start) are refined by
//   - subpix:   cv::cornerSubPix in the raw image (refine_corners, the detector's first step),
//   - gnomonic: then the point-symmetry fit in gnomonic patches (refine_corners_gnomonic),
//   - chosen:   the detector's default (refine_detected_corners: the gnomonic grid since issue 26),
//   - smoother: the former default, per board the smoother of the two grids (choose_smoother_grid).
// Scoring: distance to the exact corner pixels (truth), mean and 95th percentile per method, and
// per board its mean: the largest, the median and their ratio (`boards_mean`).
//
//   params:
//     design: designs/paper_stereo_10cm.yaml
//     sensor: low
//     board: {cols: 9, rows: 6, square: 0.04}
//     boards: 6
//     distance_m: 0.6
//     elevations_deg: [-25, 5]       # board k at elevations[k % size] (rig frame, z up)
//     tilt_deg: 0
//     start_offset_px: 0.7
//     render: {samples_per_axis: 3, read_sigma: 0.004, degradation: {...}}   # render_options.h
#include <algorithm>
#include <cmath>

#include "omni3d/board/board_detect.h"
#include "omni3d/board/corner_refine.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/renamed.h"
#include "omni3d/model/hyperbolic_mirror.h"
#include "omni3d/sim/render.h"
#include "omni3d/sim/scene_io.h"
#include "render_options.h"
#include "stages.h"

namespace omni3d {
namespace {

using nlohmann::json;

struct Placement {
  int boards = 6;
  double distance_m = 0.6, tilt = 0;
  std::vector<double> elevations = {-25 * M_PI / 180, 5 * M_PI / 180};
};

// A board facing the rig origin from (azimuth, elevation), turned by `tilt` about its own
// vertical axis through its centre.
sim::SceneObject placed_board(const std::string& name, const sim::CheckerboardPattern& pattern,
                              const Placement& p, double azimuth, double elevation) {
  const Eigen::Vector3d centre =
      p.distance_m * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                     std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  const Eigen::Vector3d z_axis = -centre.normalized();
  const Eigen::Vector3d x_axis = Eigen::Vector3d::UnitZ().cross(z_axis).normalized();
  Eigen::Matrix3d facing;
  facing << x_axis, z_axis.cross(x_axis), z_axis;
  const Eigen::Matrix3d r = facing * Eigen::AngleAxisd(p.tilt, Eigen::Vector3d::UnitY()).matrix();
  const Eigen::Vector3d middle(0.5 * (pattern.inner_cols - 1) * pattern.square,
                               0.5 * (pattern.inner_rows - 1) * pattern.square, 0);
  sim::SceneObject object;
  object.name = name;
  object.world_from_object = Rigid3d(r, centre - r * middle);
  object.shape = sim::BoardObject{pattern};
  return object;
}

struct ErrorStats {
  double mean = 0, p95 = 0, max = 0;
};

double mean_of(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

// Per board its mean error: the largest, the median (the upper one of an even count) and their
// ratio.
json board_means_json(std::vector<double> means) {
  std::sort(means.begin(), means.end());
  const double median = means[means.size() / 2];
  return {{"max_px", means.back()},
          {"median_px", median},
          {"max_over_median", median > 0 ? means.back() / median : 0.0}};
}

ErrorStats error_stats(std::vector<double> errors) {
  ErrorStats s;
  if (errors.empty()) return s;
  std::sort(errors.begin(), errors.end());
  for (double e : errors) s.mean += e;
  s.mean /= static_cast<double>(errors.size());
  s.p95 = errors[static_cast<size_t>(std::ceil(0.95 * errors.size())) - 1];
  s.max = errors.back();
  return s;
}

json stats_json(const ErrorStats& s) {
  return {{"mean_px", s.mean}, {"p95_px", s.p95}, {"max_px", s.max}};
}

Placement read_placement(const ConfigNode& params) {
  Placement p;
  p.boards = params.get_or<int>("boards", p.boards);
  if (p.boards < 1 || p.boards > 12) throw params.at("boards").error("must be in [1, 12]");
  if (const auto v = params.find("distance_m")) p.distance_m = v->as_double(0.15, 10.0);
  if (const auto v = params.find("tilt_deg")) p.tilt = v->as_double(-75, 75) * M_PI / 180;
  if (const auto v = params.find("elevations_deg")) {
    p.elevations.clear();
    for (double e : v->as_doubles()) p.elevations.push_back(e * M_PI / 180);
    if (p.elevations.empty()) throw v->error("needs at least one elevation");
  }
  return p;
}

}  // namespace

json run_corner_accuracy_stage(const ConfigNode& params, StageContext& ctx) {
  const sim::SensorDesign design =
      sim::load_design(ctx.resolve(at_renamed(params, "design", "rig").as_string()));
  const std::string sensor_name = params.get_or<std::string>("sensor", "low");
  const sim::DesignSensor* sensor = design.find(sensor_name);
  if (!sensor) throw params.at("sensor").error("the design has no sensor '" + sensor_name + "'");
  const ConfigNode board_node = params.at("board");
  sim::CheckerboardPattern pattern;
  pattern.inner_cols = board_node.at("cols").as_int(4, 40);
  pattern.inner_rows = board_node.at("rows").as_int(4, 40);
  pattern.square = board_node.at("square").as_double(1e-3, 1.0);
  const BoardSpec board{pattern.inner_cols, pattern.inner_rows, pattern.square};
  const Placement placement = read_placement(params);
  const double offset_px = params.get_or<double>("start_offset_px", 0.7);
  sim::RenderOptions render;
  render.threads = ctx.threads;
  render.progress = false;
  render.seed = ctx.seed;
  if (const auto node = params.find("render")) {
    render.samples_per_axis = node->get_or<int>("samples_per_axis", 3);
    stages::read_sensor_effects(*node, &render);
    if (const std::string why = render.invalid_reason(); !why.empty()) throw node->error(why);
  }
  ctx.params_read();

  sim::Scene scene;
  scene.name = "corner_accuracy";
  scene.background = 0.75;  // brighter than the housing, so the mirror circle stands out
  scene.lighting.ambient = 1.0;
  for (int k = 0; k < placement.boards; ++k) {
    const double elevation = placement.elevations[k % placement.elevations.size()];
    scene.objects.push_back(placed_board("board" + std::to_string(k), pattern, placement,
                                         2 * M_PI * k / placement.boards, elevation));
  }
  const sim::Renderer renderer(scene);
  const Rigid3d world_from_sensor = sensor->rig_from_sensor;  // the rig at the world origin
  const sim::FrameTruth truth = sim::frame_truth(renderer, scene, design, {0.0, Rigid3d()}, 0);
  const sim::RenderedImage image = renderer.render(sensor->spec, world_from_sensor, render);
  const cv::Mat finished = sim::finish_image(image, render, render.seed);
  write_image(ctx.out_dir / "image.png", finished, ImageBits::k8);

  // The estimator's side: the detector's approximate model (xi = 1) from the mirror circle. The
  // circle is the sensor's rim (what find_mirror_circle finds on a clear view of it; here the
  // boards hide much of it), so that only the refinement is under test.
  const cv::Mat gray = to_gray_float(finished);
  const MirrorCircle circle{Eigen::Vector2d(sensor->spec.camera.cx, sensor->spec.camera.cy),
                            sensor->spec.make_sensor().rim_image_radius_px(), 1.0};
  const UnifiedCamera<double> camera = approximate_camera(circle, -0.3, true);
  BoardDetectionOptions gnomonic, chosen, smoother;
  gnomonic.choose_smoother = false;
  smoother.choose_smoother = true;

  std::vector<double> subpix_errors, gnomonic_errors, chosen_errors, smoother_errors;
  std::vector<double> subpix_means, chosen_means;
  int boards_used = 0, chosen_gnomonic = 0, smoother_gnomonic = 0;
  const size_t s = static_cast<size_t>(sensor - design.sensors.data());
  for (const sim::BoardSightTruth& sight : truth.sensors.at(s).boards) {
    if (sight.visible_count != board.corner_count()) continue;  // the whole board only
    std::vector<Eigen::Vector2d> exact, start;
    for (size_t k = 0; k < sight.corners.size(); ++k) {
      exact.push_back(sight.corners[k].pixel);
      const double angle = 0.7 * static_cast<double>(k);  // directions all around
      start.push_back(exact.back() + offset_px * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
    std::vector<Eigen::Vector2d> subpix = start, by_symmetry = start, by_default = start,
                                 by_smoothness = start;
    refine_corners(gray, board, gnomonic.max_subpix_window, &subpix);
    refine_detected_corners(gray, board, gnomonic, camera, &by_symmetry);
    chosen_gnomonic += refine_detected_corners(gray, board, chosen, camera, &by_default);
    smoother_gnomonic += refine_detected_corners(gray, board, smoother, camera, &by_smoothness);
    std::vector<double> subpix_board, chosen_board;
    for (size_t k = 0; k < exact.size(); ++k) {
      subpix_board.push_back((subpix[k] - exact[k]).norm());
      gnomonic_errors.push_back((by_symmetry[k] - exact[k]).norm());
      chosen_board.push_back((by_default[k] - exact[k]).norm());
      smoother_errors.push_back((by_smoothness[k] - exact[k]).norm());
    }
    subpix_errors.insert(subpix_errors.end(), subpix_board.begin(), subpix_board.end());
    chosen_errors.insert(chosen_errors.end(), chosen_board.begin(), chosen_board.end());
    subpix_means.push_back(mean_of(subpix_board));
    chosen_means.push_back(mean_of(chosen_board));
    ++boards_used;
  }
  if (boards_used == 0) throw EstimationError("corner_accuracy: no board is wholly visible");

  const ErrorStats sub = error_stats(subpix_errors), gno = error_stats(gnomonic_errors),
                   cho = error_stats(chosen_errors), smo = error_stats(smoother_errors);
  const json metrics = {
      {"boards", boards_used},
      {"corners", static_cast<int>(subpix_errors.size())},
      {"chosen_gnomonic_boards", chosen_gnomonic},
      {"subpix", stats_json(sub)},
      {"gnomonic", stats_json(gno)},
      {"chosen", stats_json(cho)},
      {"smoother", stats_json(smo)},
      {"smoother_gnomonic_boards", smoother_gnomonic},
      {"boards_mean",
       {{"subpix", board_means_json(subpix_means)}, {"chosen", board_means_json(chosen_means)}}},
      {"chosen_minus_subpix", {{"mean_px", cho.mean - sub.mean}, {"p95_px", cho.p95 - sub.p95}}}};
  const json table = {
      {"title", "Corner error vs truth (pixels)"},
      {"columns", {"refinement", "mean", "95th percentile", "max"}},
      {"rows",
       {{"cv::cornerSubPix (raw image)", sub.mean, sub.p95, sub.max},
        {"gnomonic point symmetry", gno.mean, gno.p95, gno.max},
        {"chosen (the detector's default)", cho.mean, cho.p95, cho.max},
        {"smoother grid per board (former default)", smo.mean, smo.p95, smo.max}}},
      {"note", std::to_string(boards_used) + " boards, " + std::to_string(subpix_errors.size()) +
                   " corners, refined from the truth displaced by " + std::to_string(offset_px) +
                   " px; the gnomonic grid was chosen on " + std::to_string(chosen_gnomonic) +
                   " boards"}};
  return {
      {"metrics", metrics}, {"tables", nlohmann::json::array({table})}, {"files", {"image.png"}}};
}

}  // namespace omni3d
