// Stage "calibration": paper Tables 1 and 2 on rendered images.
//
// 1. Two sets of board views (calibration, test) are rendered with the sim (the board fixed in
//    the scene, the rig moved so the board is seen by `sensor` at random directions, distances,
//    tilts and rolls; every corner inside the mirror's image).
// 2. The estimator runs as on captured images: board detection, calibration (no guess).
// 3. Scoring (the only part that reads truth):
//    - Table 1 analogue: distance between the projections of board points by the estimated model
//      (and the estimated board poses) and their exact projections through the real mirror, on
//      `table1_points` points spread over the calibration views; and over all corners.
//    - every parameter against the exact unified model of the rendered sensor;
//    - true rays (sensor frame) through the estimated model vs the exact map (includes the small
//      frame tilt that u0, v0, k3, k4 trade with the poses);
//    - Table 2 protocol: the calibrated model on the test set (a pose per view from its detected
//      corners): estimated projections vs the detected corners (the paper's measure) and vs the
//      exact ones;
//    - detection: views found, corner error vs truth, order agreement with the truth's indices.
//
//   params:
//     scene: scenes/calib_room.yaml      # one board (name `board`), any clutter
//     design: designs/paper_stereo_10cm.yaml
//     sensor: low
//     calibration_views: 20
//     test_views: 10
//     poses: {distance_m: [0.45, 0.9], zs: [-0.15, 0.45], max_tilt_deg: 35}
//     render: {samples_per_axis: 3, read_sigma: 0.004, blur_sigma_px: 0.4}
//                                          # and degradation: {...} (render_options.h)
//     fix: []                              # names of intrinsics held fixed
//     free: []                             # held by default but freed here: [k5]
//     radial_terms: auto                   # or all (CalibrationOptions::select_radial_terms)
//     table1_points: 150
//     corner_refinement: gnomonic         # or raw: cornerSubPix in the raw image only
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "board_views.h"
#include "figure_data.h"
#include "omni3d/board/board_detect.h"
#include "omni3d/board/board_pose.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/renamed.h"
#include "omni3d/pipelines/calibrate.h"
#include "omni3d/pipelines/detect_images.h"
#include "omni3d/reports/format.h"
#include "omni3d/reports/paper_values.h"
#include "omni3d/sim/render.h"
#include "omni3d/sim/scene_io.h"
#include "render_options.h"
#include "stages.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;
using Camera = UnifiedCamera<double>;
using nlohmann::json;
using stages::fully_visible;
using stages::PoseSampling;
using stages::read_sampling;
using stages::sample_sensor_from_board;
using stages::Stats;
using stages::stats;
using stages::stats_json;

struct RenderedSet {
  sim::SequenceTruth truth;
  std::vector<std::filesystem::path> images;
};

const sim::SceneObject& find_board(const sim::Scene& scene, const ConfigNode& where) {
  for (const sim::SceneObject& object : scene.objects) {
    if (std::holds_alternative<sim::BoardObject>(object.shape)) return object;
  }
  throw where.error("the scene has no board object");
}

RenderedSet render_set(const sim::Scene& scene, const sim::SensorDesign& design,
                       const sim::DesignSensor& sensor, const sim::SceneObject& board_object,
                       const BoardSpec& board, int views, const PoseSampling& sampling,
                       const sim::RenderOptions& render, std::uint64_t seed,
                       const std::filesystem::path& out_dir, const sim::RenderCacheUse& cache) {
  std::mt19937 rng(static_cast<std::mt19937::result_type>(seed));
  const CatadioptricSensor exact = sensor.spec.make_sensor();
  sim::TrajectorySpec trajectory;
  trajectory.name = out_dir.filename().string();
  trajectory.kind = sim::TrajectorySpec::Kind::kPoses;
  for (int attempts = 0; static_cast<int>(trajectory.poses.size()) < views; ++attempts) {
    if (attempts > 1000 * views) throw EstimationError("calibration: cannot place the boards");
    const Rigid3d sensor_from_board = sample_sensor_from_board(rng, board, sampling);
    if (!fully_visible(exact, sensor_from_board, board, 0.8)) continue;
    // world_from_rig = world_from_board * board_from_sensor * sensor_from_rig.
    trajectory.poses.push_back(board_object.world_from_object * sensor_from_board.inverse() *
                               sensor.rig_from_sensor.inverse());
  }
  RenderedSet set;
  set.truth = sim::render_sequence(scene, design, trajectory, render, out_dir, nullptr, cache);
  for (const sim::FrameTruth& frame : set.truth.frames) {
    for (const sim::SensorFrameTruth& s : frame.sensors) {
      if (s.sensor == sensor.name) set.images.push_back(out_dir / s.image);
    }
  }
  return set;
}

// Exact corner pixels of the frame whose image is `name`.
// The stage's files name each view by its image relative to the stage's folder: the folder's
// absolute path is a staging folder (OUT.partial-PID-RANDOM) that differs from run to run.
std::string name_within(const std::string& name, const fs::path& folder) {
  return fs::path(name).lexically_relative(folder).generic_string();
}

void write_stage_files(const fs::path& folder, pipelines::CornersFile corners,
                       CalibrationReport report) {
  for (CalibrationView& v : corners.views) v.name = name_within(v.name, folder);
  for (RejectedView& v : corners.rejected) v.name = name_within(v.name, folder);
  for (ViewResult& v : report.views) v.name = name_within(v.name, folder);
  for (RejectedView& v : report.rejected) v.name = name_within(v.name, folder);
  pipelines::write_corners_file(folder / "corners.yaml", corners);
  pipelines::write_calibration_yaml(folder / "calib.yaml", report, corners.image_width,
                                    corners.image_height);
}

const std::vector<sim::CornerTruth>& truth_corners(const RenderedSet& set, const std::string& name,
                                                   const std::string& sensor) {
  for (size_t f = 0; f < set.images.size(); ++f) {
    if (set.images[f].string() != name) continue;
    for (const sim::SensorFrameTruth& s : set.truth.frames[f].sensors) {
      if (s.sensor == sensor) return s.boards.at(0).corners;
    }
  }
  throw EstimationError("calibration stage: no truth for " + name);
}

// For every detected corner: its distance to the truth corner of the same index and whether the
// nearest truth corner has that index.
void detection_errors(const std::vector<Eigen::Vector2d>& detected,
                      const std::vector<sim::CornerTruth>& truth, std::vector<double>* errors,
                      int* order_mismatches) {
  for (size_t k = 0; k < detected.size(); ++k) {
    size_t nearest = 0;
    for (size_t j = 1; j < truth.size(); ++j) {
      if ((truth[j].pixel - detected[k]).norm() < (truth[nearest].pixel - detected[k]).norm()) {
        nearest = j;
      }
    }
    if (nearest != k) ++*order_mismatches;
    errors->push_back((truth[k].pixel - detected[k]).norm());
  }
}

// An intrinsic's name in `fix` or `free` (the file, line and key for another name).
std::string intrinsic(const ConfigNode& name) {
  const std::string text = name.as_string();
  if (const std::string why = unknown_intrinsic_reason(text); !why.empty()) throw name.error(why);
  return text;
}

sim::RenderOptions read_render(const ConfigNode& params, int threads) {
  sim::RenderOptions render;
  render.threads = threads;
  render.progress = false;
  render.write_mask = false;
  if (const auto node = params.find("render")) {
    render.samples_per_axis = node->get_or<int>("samples_per_axis", 3);
    stages::read_sensor_effects(*node, &render);
    render.exposure = node->get_or<double>("exposure", 1.0);
  }
  if (const std::string reason = render.invalid_reason(); !reason.empty()) {
    throw params.at("render").error(reason);
  }
  return render;
}

// The report's calibration figures (estimator outputs only): the first view used, with its
// detected corners and their reprojections by the calibrated model; and the residual of every
// corner of every view over the image disc.
json calibration_figures(const std::filesystem::path& out_dir,
                         const pipelines::CornersFile& corners, const CalibrationReport& report,
                         const BoardSpec& board) {
  const std::vector<Eigen::Vector3d> points = board.points();
  std::vector<Eigen::Vector2d> first_detected, first_reprojected;
  json x = json::array(), y = json::array(), dx = json::array(), dy = json::array();
  double largest = 0.0;
  for (const ViewResult& view : report.views) {
    const auto detected =
        std::find_if(corners.views.begin(), corners.views.end(),
                     [&](const CalibrationView& v) { return v.name == view.name; });
    if (detected == corners.views.end()) continue;
    const bool first = first_detected.empty();
    for (size_t k = 0; k < points.size(); ++k) {
      Eigen::Vector2d px;
      if (!report.camera.project(view.sensor_from_board * points[k], &px)) continue;
      const Eigen::Vector2d& seen = detected->corners_px[k];
      if (first) first_detected.push_back(seen), first_reprojected.push_back(px);
      x.push_back(seen.x()), y.push_back(seen.y());
      dx.push_back(px.x() - seen.x()), dy.push_back(px.y() - seen.y());
      largest = std::max(largest, (px - seen).norm());
    }
  }
  if (first_detected.empty()) return json::array();
  const std::string image = stages::relative_to(report.views[0].name, out_dir);
  const json view_panel = {
      {"kind", "image"},
      {"image", image},
      {"overlays",
       {{{"label", "detected"}, {"points", stages::points_json(first_detected)}, {"marker", "+"}},
        {{"label", "reprojected"},
         {"points", stages::points_json(first_reprojected)},
         {"marker", "x"}}}}};
  const double scale = largest > 0 ? 0.04 * corners.image_width / largest : 1.0;
  const json residual_panel = {{"kind", "quiver"},
                               {"x", x},
                               {"y", y},
                               {"dx", dx},
                               {"dy", dy},
                               {"scale", scale},
                               {"image_size", {corners.image_width, corners.image_height}},
                               {"xlabel", "u (px)"},
                               {"ylabel", "v (px)"}};
  return {stages::figure(out_dir, "calibration_view", "Detected corners and reprojections",
                         image + ": detected corners (+) and their reprojection (x) by the "
                                 "calibrated model and the view's estimated pose.",
                         {view_panel}),
          stages::figure(out_dir, "residual_map", "Calibration residuals over the image",
                         "Reprojected minus detected corner, every corner of the " +
                             std::to_string(report.views.size()) + " views, arrows magnified " +
                             reports::format_number(scale) + " times (colour: length in px).",
                         {residual_panel})};
}

// The radial models compared (CalibrationOptions::select_radial_terms) and the chosen one.
json radial_terms_json(const CalibrationReport& report) {
  json compared = json::array();
  for (const RadialModel& model : report.radial_models) {
    compared.push_back({{"terms", model.terms}, {"rms_px", model.rms_px}, {"bic", model.bic}});
  }
  return {
      {"chosen", report.radial_choice >= 0
                     ? json(report.radial_models[static_cast<size_t>(report.radial_choice)].terms)
                     : json("all free")},
      {"compared", compared}};
}

}  // namespace

json run_calibration_stage(const ConfigNode& params, StageContext& ctx) {
  const std::filesystem::path scene_file = ctx.resolve(params.at("scene").as_string());
  const std::filesystem::path design_file =
      ctx.resolve(at_renamed(params, "design", "rig").as_string());
  const sim::Scene scene = sim::load_scene(scene_file);
  const sim::SensorDesign design = sim::load_design(design_file);
  const std::string sensor_name = params.get_or<std::string>("sensor", "low");
  const sim::DesignSensor* sensor = design.find(sensor_name);
  if (!sensor) throw params.at("sensor").error("the design has no sensor '" + sensor_name + "'");
  const sim::SceneObject& board_object = find_board(scene, params.at("scene"));
  const auto& pattern = std::get<sim::BoardObject>(board_object.shape).pattern;
  const BoardSpec board{pattern.inner_cols, pattern.inner_rows, pattern.square};
  const int calibration_views = params.at("calibration_views").as_int(2, 1000);
  const int test_views = params.get_or<int>("test_views", 10);
  BoardDetectionOptions detector;  // corner_refinement: gnomonic (default) or raw
  if (const auto node = params.find("corner_refinement")) {
    detector.gnomonic_refinement = node->as_choice({"gnomonic", "raw"}) == "gnomonic";
  }
  const int table1_points = params.get_or<int>("table1_points", paper::kTable1NumPoints);
  const PoseSampling sampling = read_sampling(params);
  const sim::RenderOptions render = read_render(params, ctx.threads);
  CalibrationOptions options;
  if (const auto free = params.find("free")) {
    for (const ConfigNode& name : free->items()) options.unfix(intrinsic(name));
  }
  if (const auto fix = params.find("fix")) {
    for (const ConfigNode& name : fix->items()) options.fix(intrinsic(name));
  }
  if (const auto node = params.find("radial_terms")) {
    options.select_radial_terms = node->as_choice({"auto", "all"}) == "auto";
  }
  const int threads = ctx.threads > 0 ? ctx.threads : 2;
  ctx.params_read();

  // 1. Render.
  const sim::RenderCacheUse cache = stages::render_cache_use(ctx, scene_file, scene, design_file);
  const RenderedSet calib_set =
      render_set(scene, design, *sensor, board_object, board, calibration_views, sampling, render,
                 ctx.seed, ctx.out_dir / "calibration_set", cache);
  const RenderedSet test_set =
      render_set(scene, design, *sensor, board_object, board, test_views, sampling, render,
                 ctx.seed + 7919, ctx.out_dir / "test_set", cache);

  // 2. Estimate, as on captured images.
  const auto t0 = std::chrono::steady_clock::now();
  pipelines::CornersFile corners =
      pipelines::detect_boards_in_images(calib_set.images, board, detector, threads);
  const auto t1 = std::chrono::steady_clock::now();
  options.threads = 1;
  pipelines::check_boards_found(corners, 2,
                                "calibration stage: boards found in fewer than 2 images");
  // From the mirror circle's principal point, as `omni3d calibrate` on the same images.
  const CalibrationReport report =
      pipelines::calibrate_corners(corners, board, options, corners.principal_point);
  const auto t2 = std::chrono::steady_clock::now();
  write_stage_files(ctx.out_dir, corners, report);
  const pipelines::CornersFile test_corners =
      pipelines::detect_boards_in_images(test_set.images, board, detector, threads);

  // 3. Score.
  const Camera& truth = calib_set.truth.sensors.at(0).name == sensor_name
                            ? calib_set.truth.sensors.at(0).unified
                            : calib_set.truth.sensors.at(1).unified;
  const std::vector<Eigen::Vector3d> points = board.points();
  std::vector<double> detection, all_points, table1, rays, test_vs_detected, test_vs_truth;
  int order_mismatches = 0;
  for (const CalibrationView& view : corners.views) {
    detection_errors(view.corners_px, truth_corners(calib_set, view.name, sensor_name), &detection,
                     &order_mismatches);
  }
  for (const ViewResult& view : report.views) {
    const auto& exact = truth_corners(calib_set, view.name, sensor_name);
    for (size_t k = 0; k < points.size(); ++k) {
      Eigen::Vector2d px;
      if (!report.camera.project(view.sensor_from_board * points[k], &px)) continue;
      all_points.push_back((px - exact[k].pixel).norm());
    }
  }
  table1 = stages::table1_subset(all_points, table1_points);
  // True rays: the board corners of the calibration set in the true sensor frame.
  for (const sim::FrameTruth& frame : calib_set.truth.frames) {
    const Rigid3d sensor_from_world = (frame.world_from_rig * sensor->rig_from_sensor).inverse();
    for (const Eigen::Vector3d& p : calib_set.truth.boards.at(0).corners_in_world) {
      Eigen::Vector2d estimated, exact;
      if (truth.project(sensor_from_world * p, &exact) &&
          report.camera.project(sensor_from_world * p, &estimated)) {
        rays.push_back((estimated - exact).norm());
      }
    }
  }
  int test_failures = 0;
  for (const CalibrationView& view : test_corners.views) {
    const auto& exact = truth_corners(test_set, view.name, sensor_name);
    try {
      const Rigid3d pose = estimate_board_pose(report.camera, view.corners_px, points);
      for (size_t k = 0; k < points.size(); ++k) {
        Eigen::Vector2d px;
        if (!report.camera.project(pose * points[k], &px)) continue;
        test_vs_detected.push_back((px - view.corners_px[k]).norm());
        test_vs_truth.push_back((px - exact[k].pixel).norm());
      }
    } catch (const EstimationError&) {
      ++test_failures;
    }
  }

  json parameters = json::object();
  json parameter_rows = json::array();
  for (int i = 0; i < Camera::N; ++i) {
    const double error = report.camera.params()[i] - truth.params()[i];
    parameters[Camera::names()[i]] = {{"estimate", report.camera.params()[i]},
                                      {"truth", truth.params()[i]},
                                      {"error", error},
                                      {"std", report.std_dev[i]}};
    parameter_rows.push_back({Camera::names()[i], truth.params()[i], report.camera.params()[i],
                              error, report.std_dev[i]});
  }
  // Issue 12: parameters that the views hardly tell apart (|correlation| > 0.99) are named.
  json correlations = json::object();
  for (const auto& [a, b] : {std::pair{Camera::kXi, Camera::kGammaU},
                             {Camera::kXi, Camera::kK1},
                             {Camera::kGammaU, Camera::kK1}}) {
    const double c = report.correlation(a, b);
    correlations[std::string(Camera::names()[a]) + "_" + Camera::names()[b]] =
        std::isfinite(c) ? json(c) : json(nullptr);
  }
  const Stats t1s = stats(table1), t2s = stats(test_vs_detected);
  json metrics = {
      {"views", calibration_views},
      {"views_detected", static_cast<int>(corners.views.size())},
      {"detected_fraction", static_cast<double>(corners.views.size()) / calibration_views},
      {"views_used", static_cast<int>(report.views.size())},
      {"rms_px", report.rms_px},
      {"table1", stats_json(t1s)},
      {"all_corners", stats_json(stats(all_points))},
      {"true_rays", stats_json(stats(rays))},
      {"table2", stats_json(t2s)},
      {"table2_vs_truth", stats_json(stats(test_vs_truth))},
      {"test_views_detected", static_cast<int>(test_corners.views.size())},
      {"test_pose_failures", test_failures},
      {"detection", stats_json(stats(detection))},
      {"order_mismatches", order_mismatches},
      {"covariance_ok", report.covariance_ok},
      {"correlations", correlations},
      {"correlation_warnings", report.correlation_warnings},
      {"radial_terms", radial_terms_json(report)},
      {"parameters", parameters}};
  const json table1_table = stages::table1_table(
      t1s, std::to_string(t1s.count) +
               " board points: estimated model and board poses vs the exact projection "
               "through the rendered mirror; " +
               std::to_string(report.views.size()) + " views, detected automatically");
  json table2_table = {
      {"title", "Table 2: calibration checked on a second set (pixels)"},
      {"columns", {"", "paper (real images)", "omni3d (renders)"}},
      {"rows",
       {{"Mean error (pixels)", paper::kTable2MeanErrorPx, t2s.mean},
        {"Standard deviation (pixels)", paper::kTable2StdErrorPx, t2s.std}}},
      {"note",
       "calibrated on the first set; a pose per view of the second set from its detected "
       "corners; estimated projections vs detected corners"}};
  json parameter_table = {{"title", "Parameters against the exact unified model"},
                          {"columns", {"parameter", "truth", "estimate", "error", "std"}},
                          {"rows", parameter_rows}};
  std::string correlation_note = "correlation xi-gamma_u " + correlations["xi_gamma_u"].dump() +
                                 ", xi-k1 " + correlations["xi_k1"].dump() + ", gamma_u-k1 " +
                                 correlations["gamma_u_k1"].dump();
  for (const std::string& w : report.correlation_warnings) correlation_note += "; warning: " + w;
  for (size_t m = 0; m < report.radial_models.size(); ++m) {
    const RadialModel& model = report.radial_models[m];
    correlation_note += (m == 0 ? "; radial terms by BIC: " : ", ") + model.terms + " " +
                        reports::format_number(model.bic) +
                        (static_cast<int>(m) == report.radial_choice ? " (chosen)" : "");
  }
  parameter_table["note"] = correlation_note;
  // Times vary from run to run, so they stay out of the metrics (same seed, same bytes).
  write_json_atomic(ctx.out_dir / "timings.json",
                    {{"detect_seconds", std::chrono::duration<double>(t1 - t0).count()},
                     {"calibrate_seconds", std::chrono::duration<double>(t2 - t1).count()}});
  return {{"metrics", metrics},
          {"tables", {table1_table, table2_table, parameter_table}},
          {"files", {"calib.yaml", "corners.yaml", "timings.json"}},
          {"figures", calibration_figures(ctx.out_dir, corners, report, board)}};
}

}  // namespace omni3d
