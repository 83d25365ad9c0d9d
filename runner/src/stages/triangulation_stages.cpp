// Stages "triangulation_grids" and "triangulation_distance" (paper Table 5 and the error as a
// function of distance in section 5.3): bearing pairs triangulated with the rig, by midpoint and
// by the optimal angular method (omni3d_geometry).
//
//   - name: grids
//     type: triangulation_grids
//     params:
//       sensor: {...}; baseline: 0.10; noise_px: 0.3
//       grids: [{cols, rows, square, centre, facing}, ...]   # on the walls (stereo_scene.h)
//       stereo_calib_from_stage: relpose   # optional: that stage's stereo_calib.yaml (the old
//                                          # key rig_from_stage still works); else the exact rig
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

#include "figure_data.h"
#include "omni3d/geometry/epipolar_curve.h"
#include "omni3d/geometry/triangulation.h"
#include "omni3d/io/error.h"
#include "omni3d/io/renamed.h"
#include "omni3d/pipelines/stereo_calib_file.h"
#include "omni3d/reports/paper_values.h"
#include "omni3d/stereo/board_order.h"
#include "rendered_sequence.h"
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
  if (const auto from = find_renamed(params, "stereo_calib_from_stage", "rig_from_stage")) {
    if (ctx.check_only) return {};  // the check pass: the earlier stage has not run yet
    const auto file = ctx.scenario_out_dir / from->as_string() / "stereo_calib.yaml";
    return {pipelines::read_stereo_calib(file),
            "estimated (" + from->as_string() + "/stereo_calib.yaml)"};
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

// One grid seen by both sensors: corner pixels in BoardSpec order, and (scoring only) its true
// corners and wall plane in the low sensor's frame.
struct GridSight {
  std::string name;
  std::vector<Eigen::Vector2d> low, high;
  std::vector<Eigen::Vector3d> truth_in_low;
  Eigen::Vector3d normal_in_low, on_plane_in_low;
};

struct GridScore {
  Stats plane_mid, plane_opt, point_opt, range;
  std::vector<Eigen::Vector3d> optimal_in_low;  // per corner, for the figures
  std::vector<double> plane_opt_mm;
};

// Triangulates every corner with the estimator's rig and scores it: distance to the TRUE wall
// plane (as the paper's laser walls) and 3-D error. Range: from the low sensor's focus.
GridScore score_grid(const StereoRig& rig, const GridSight& grid) {
  GridScore s;
  for (size_t k = 0; k < grid.truth_in_low.size(); ++k) {
    const Triangulated t = triangulate_pixels(rig, grid.low[k], grid.high[k]);
    if (!t.ok) throw EstimationError("grid '" + grid.name + "': a corner does not triangulate");
    const Eigen::Vector3d& truth = grid.truth_in_low[k];
    s.plane_mid.add(std::abs(grid.normal_in_low.dot(t.midpoint_in_low - grid.on_plane_in_low)) *
                    1e3);
    const double plane_opt_mm =
        std::abs(grid.normal_in_low.dot(t.optimal_in_low - grid.on_plane_in_low)) * 1e3;
    s.plane_opt.add(plane_opt_mm);
    s.plane_opt_mm.push_back(plane_opt_mm);
    s.optimal_in_low.push_back(t.optimal_in_low);
    s.point_opt.add((t.optimal_in_low - truth).norm() * 1e3);
    s.range.add(truth.norm());
  }
  return s;
}

// Fig 16: the triangulated corners against their true walls seen from above (the low sensor's
// x-y plane), and the error of each corner.
nlohmann::json grid_figures(const std::filesystem::path& out_dir,
                            const std::vector<GridSight>& sights,
                            const std::vector<std::pair<std::string, GridScore>>& scores) {
  nlohmann::json top = nlohmann::json::array(), errors = nlohmann::json::array();
  nlohmann::json wall_x = nlohmann::json::array(), wall_y = nlohmann::json::array();
  int index = 0;
  for (size_t g = 0; g < scores.size(); ++g) {
    nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
    nlohmann::json corner = nlohmann::json::array();
    for (const Eigen::Vector3d& p : scores[g].second.optimal_in_low) {
      x.push_back(p.x()), y.push_back(p.y()), corner.push_back(index++);
    }
    for (const Eigen::Vector3d& p : sights[g].truth_in_low) {
      wall_x.push_back(p.x()), wall_y.push_back(p.y());
    }
    top.push_back({{"label", scores[g].first}, {"x", x}, {"y", y}, {"style", "points"}});
    errors.push_back({{"label", scores[g].first},
                      {"x", corner},
                      {"y", scores[g].second.plane_opt_mm},
                      {"style", "points"}});
  }
  top.push_back({{"label", "true corners (walls)"},
                 {"x", wall_x},
                 {"y", wall_y},
                 {"style", "points"},
                 {"marker", "."},
                 {"color", "#999999"}});
  const nlohmann::json top_panel = {{"kind", "xy"},      {"series", top}, {"xlabel", "x (m)"},
                                    {"ylabel", "y (m)"}, {"equal", true}, {"title", "top view"}};
  const nlohmann::json error_panel = {{"kind", "xy"},
                                      {"series", errors},
                                      {"xlabel", "corner"},
                                      {"ylabel", "distance to the true wall (mm)"},
                                      {"title", "error per corner"}};
  return nlohmann::json::array(
      {stages::figure(out_dir, "grids", "Triangulated grids against their walls (Fig 16)",
                      "Optimal angular triangulation, in the low sensor's frame; the error is the "
                      "distance of each corner to its true wall plane.",
                      {top_panel, error_panel})});
}

// Fig 14 on the rendered pair: a few detected corners of the low image (the first, middle and
// last of each grid) and their epipolar curves in the high image, through the estimator's rig,
// with the corners detected there (each should lie on its curve).
nlohmann::json epipolar_figure(const std::filesystem::path& out_dir, const StereoRig& rig,
                               const std::filesystem::path& low_image,
                               const std::filesystem::path& high_image,
                               const std::vector<GridSight>& sights) {
  std::vector<Eigen::Vector2d> picked_low, picked_high;
  nlohmann::json curves = nlohmann::json::array();
  for (const GridSight& grid : sights) {
    for (const size_t k : {size_t{0}, grid.low.size() / 2, grid.low.size() - 1}) {
      picked_low.push_back(grid.low[k]);
      picked_high.push_back(grid.high[k]);
      for (const Polyline& line : epipolar_curve(rig.low, rig.high, rig.high_from_low, grid.low[k]))
        curves.push_back(stages::points_json(line));
    }
  }
  const nlohmann::json low_panel = {
      {"kind", "image"},
      {"image", stages::relative_to(low_image, out_dir)},
      {"title", "low sensor"},
      {"overlays", {{{"label", "chosen corners"}, {"points", stages::points_json(picked_low)}}}}};
  const nlohmann::json high_panel = {
      {"kind", "image"},
      {"image", stages::relative_to(high_image, out_dir)},
      {"title", "high sensor"},
      {"overlays",
       {{{"label", "epipolar curves"}, {"polylines", curves}},
        {{"label", "detected corners"}, {"points", stages::points_json(picked_high)}}}}};
  return stages::figure(out_dir, "epipolar", "Epipolar curves on the rendered pair (Fig 14)",
                        "Curves through the estimator's rig; each corner detected in the high "
                        "image should lie on the curve of its match in the low one.",
                        {low_panel, high_panel});
}

// Metrics and the Table 5 table beside the paper's values, grids in the paper's order.
nlohmann::json table5_result(const std::vector<std::pair<std::string, GridScore>>& scores,
                             const std::string& note) {
  nlohmann::json rows = nlohmann::json::array(), per_grid = nlohmann::json::object();
  bool all_below_paper = true;
  for (size_t g = 0; g < scores.size(); ++g) {
    const auto& [name, s] = scores[g];
    const double paper_mean =
        g < paper::kTable5MeanErrorMm.size() ? paper::kTable5MeanErrorMm[g] : NAN;
    const double paper_std =
        g < paper::kTable5StdErrorMm.size() ? paper::kTable5StdErrorMm[g] : NAN;
    all_below_paper = all_below_paper && s.plane_opt.mean() < paper_mean;
    per_grid[name] = {{"plane_mean_mm", s.plane_opt.mean()},
                      {"plane_std_mm", s.plane_opt.std()},
                      {"midpoint_plane_mean_mm", s.plane_mid.mean()},
                      {"point_mean_mm", s.point_opt.mean()},
                      {"range_m", s.range.mean()},
                      {"paper_mean_mm", paper_mean}};
    std::ostringstream label;
    label << "grid " << g + 1 << " (" << std::setprecision(3) << s.range.mean() << " m)";
    rows.push_back({label.str(), paper_mean, s.plane_opt.mean(), paper_std, s.plane_opt.std(),
                    s.plane_mid.mean(), s.point_opt.mean()});
  }
  nlohmann::json table = {{"title", "Table 5: triangulation of five grids on three walls"},
                          {"columns",
                           {"", "paper mean (mm)", "omni3d mean (mm)", "paper std (mm)",
                            "omni3d std (mm)", "midpoint mean (mm)", "3-D error mean (mm)"}},
                          {"rows", rows},
                          {"note", note}};
  nlohmann::json metrics = {{"grids", per_grid}, {"all_below_paper", all_below_paper ? 1 : 0}};
  return {{"metrics", metrics},
          {"tables", nlohmann::json::array({table})},
          {"files", nlohmann::json::array()}};
}

}  // namespace

nlohmann::json run_triangulation_grids_stage(const ConfigNode& params, StageContext& ctx) {
  const TriangulationSetup setup = read_triangulation_setup(params, ctx);
  const CatadioptricSensor& sensor = setup.sensor;
  const Rigid3d &low_from_rig = setup.low_from_rig, &high_from_rig = setup.high_from_rig;
  const std::vector<stages::PlacedBoard> grids = stages::read_boards(params.at("grids"));
  const double noise_px = stages::read_noise_px(params);
  ctx.params_read();

  std::mt19937_64 rng(ctx.seed);
  std::vector<std::pair<std::string, GridScore>> scores;
  std::vector<GridSight> sights;
  for (const stages::PlacedBoard& grid : grids) {
    const auto low = stages::observe_board(sensor, low_from_rig, grid, noise_px, rng);
    const auto high = stages::observe_board(sensor, high_from_rig, grid, noise_px, rng);
    if (!low || !high) {
      throw params.at("grids").error("grid '" + grid.name + "' is not fully seen by both sensors");
    }
    GridSight sight{grid.name,
                    *low,
                    *high,
                    {},
                    low_from_rig.rotation * grid.normal_in_rig(),
                    low_from_rig * grid.rig_from_board.translation};
    for (const Eigen::Vector3d& p : grid.spec.points())
      sight.truth_in_low.push_back(low_from_rig * (grid.rig_from_board * p));
    scores.emplace_back(grid.name, score_grid(setup.est.rig, sight));
    sights.push_back(std::move(sight));
  }
  std::ostringstream note;
  note << "Error = distance of each triangulated corner to its TRUE wall plane. Corners: exact "
          "projections through the real mirrors + "
       << noise_px
       << " px Gaussian noise per axis (no rendering/detection). Rig: " << setup.est.source
       << ". Paper: real images, walls from a laser range-finder.";
  nlohmann::json result = table5_result(scores, note.str());
  result["figures"] = grid_figures(ctx.out_dir, sights, scores);
  return result;
}

nlohmann::json run_triangulation_grids_images_stage(const ConfigNode& params, StageContext& ctx) {
  const TriangulationSetup setup = read_triangulation_setup(params, ctx);
  const std::string render = params.at("render_stage").as_string();
  const std::vector<ExpectedBoard> grids = stages::read_expected_boards(params.at("grids"));
  ctx.params_read();
  const std::filesystem::path folder = ctx.scenario_out_dir / render;
  const auto low_files = stages::frame_files(folder, "low", params.at("render_stage"));
  const auto high_files = stages::frame_files(folder, "high", params.at("render_stage"));
  const std::string source = has_renamed(params, "stereo_calib_from_stage", "rig_from_stage")
                                 ? setup.est.source
                                 : "the design rig (exact unified model, design baseline)";

  // Estimator: every grid in the first pair of images, matched by name and corner index.
  const std::vector<MultiBoardDetection> low =
      stages::detect_boards({low_files[0]}, grids, setup.est.rig.low, ctx.threads);
  const std::vector<MultiBoardDetection> high =
      stages::detect_boards({high_files[0]}, grids, setup.est.rig.high, ctx.threads);

  // Scoring: the true walls from truth.json, in the low sensor's frame.
  const nlohmann::json truth = stages::read_truth(folder);
  Rigid3d low_from_rig;
  for (const nlohmann::json& s : truth.at("sensors")) {
    if (s.at("name") == "low") low_from_rig = stages::pose_from_json(s.at("sensor_from_rig"));
  }
  const Rigid3d low_from_world =
      low_from_rig *
      stages::pose_from_json(truth.at("frames").at(0).at("world_from_rig")).inverse();
  std::vector<std::pair<std::string, GridScore>> scores;
  std::vector<GridSight> sights;
  std::ostringstream missing;
  for (size_t g = 0; g < grids.size(); ++g) {
    const BoardDetection &l = low[0].boards[g], &h = high[0].boards[g];
    if (!l.found || !h.found) {
      missing << " " << grids[g].name << " not found in the "
              << (!l.found ? "low image (" + l.reason : "high image (" + h.reason) << ").";
      continue;
    }
    const nlohmann::json* board = nullptr;
    for (const nlohmann::json& b : truth.at("boards")) {
      if (b.at("name") == grids[g].name) board = &b;
    }
    if (!board) {
      throw params.at("grids").error("no board '" + grids[g].name + "' in the render's truth");
    }
    const Rigid3d low_from_board =
        low_from_world * stages::pose_from_json(board->at("world_from_board"));
    // A grid with cols + rows even may be numbered from opposite ends in the two images: the
    // rig decides (board_order.h).
    std::vector<StereoView> pair = {{grids[g].name, grids[g].spec.points(), l.corners_px,
                                     h.corners_px, !l.order_unambiguous || !h.order_unambiguous}};
    resolve_board_orders(setup.est.rig.low, setup.est.rig.high, setup.est.rig.high_from_low, &pair);
    GridSight sight{grids[g].name,
                    l.corners_px,
                    pair[0].corners_high,
                    {},
                    low_from_board.rotation * Eigen::Vector3d::UnitZ(),
                    low_from_board.translation};
    for (const Eigen::Vector3d& p : grids[g].spec.points())
      sight.truth_in_low.push_back(low_from_board * p);
    scores.emplace_back(grids[g].name, score_grid(setup.est.rig, sight));
    sights.push_back(std::move(sight));
  }
  if (scores.empty()) throw EstimationError("no grid detected in both images:" + missing.str());
  const stages::CornerAccuracy acc_low = stages::corner_accuracy(truth, "low", grids, low);
  const stages::CornerAccuracy acc_high = stages::corner_accuracy(truth, "high", grids, high);
  std::ostringstream note;
  note << "Error = distance of each triangulated corner to its TRUE wall plane. Corners: detected "
       << "in the rendered pair (" << render << ", omni3d_board, several grids per image; error "
       << "vs the exact pixels mean " << acc_low.mean_px << " / " << acc_high.mean_px << " px, max "
       << acc_low.max_px << " / " << acc_high.max_px
       << " px, low / high), matched by grid and corner index. Rig: " << source
       << ". Paper: real images, walls from a laser range-finder." << missing.str();
  nlohmann::json result = table5_result(scores, note.str());
  result["figures"] = grid_figures(ctx.out_dir, sights, scores);
  result["figures"].push_back(
      epipolar_figure(ctx.out_dir, setup.est.rig, low_files[0], high_files[0], sights));
  result["metrics"]["grids_found"] = static_cast<int>(scores.size());
  result["metrics"]["corner_error_max_px"] = std::max(acc_low.max_px, acc_high.max_px);
  result["metrics"]["corner_error_mean_px"] =
      (acc_low.mean_px * acc_low.corners + acc_high.mean_px * acc_high.corners) /
      std::max(1, acc_low.corners + acc_high.corners);
  return result;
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
  const double noise_px = stages::read_noise_px(params);
  ctx.params_read();

  std::mt19937_64 rng(ctx.seed);
  nlohmann::json rows = nlohmann::json::array(), metrics = nlohmann::json::object();
  for (double distance : distances) {
    Stats mid_pct, opt_pct;
    double worst_azimuth_pct = 0.0;  // the largest of the azimuths' mean optimal errors
    int failed = 0;
    for (int a = 0; a < azimuths; ++a) {
      Stats azimuth_pct;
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
        const double optimal_pct =
            ((rig_from_low * tri.optimal_in_low) - point).norm() / range * 100.0;
        opt_pct.add(optimal_pct);
        azimuth_pct.add(optimal_pct);
      }
      if (azimuth_pct.n > 0) worst_azimuth_pct = std::max(worst_azimuth_pct, azimuth_pct.mean());
    }
    std::ostringstream key;
    key << "d" << distance << "m";
    std::string k = key.str();
    std::replace(k.begin(), k.end(), '.', '_');
    metrics[k] = {{"optimal_mean_pct", opt_pct.mean()},
                  {"midpoint_mean_pct", mid_pct.mean()},
                  {"optimal_worst_azimuth_pct", worst_azimuth_pct},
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
  const nlohmann::json panel = {{"kind", "table"}, {"table", 0},
                                {"x", 0},          {"y", {2, 4, 1}},
                                {"logx", true},    {"ylabel", "relative 3-D error (%)"}};
  const nlohmann::json figure = {{"name", "error_vs_distance"},
                                 {"title", "Triangulation error against distance"},
                                 {"caption", "The table above, omni3d beside the paper's values."},
                                 {"panels", nlohmann::json::array({panel})}};
  return {{"metrics", metrics},
          {"tables", nlohmann::json::array({table})},
          {"files", nlohmann::json::array()},
          {"figures", nlohmann::json::array({figure})}};
}

}  // namespace omni3d
