// Stage "stereo_relative_pose_images" (paper Table 3 on rendered images): the board is detected
// in each pair of images of an earlier render stage (omni3d_board), then the stereo calibration
// of `omni3d stereo-calibrate` with both sensors' cameras given (pipelines/stereo_calibrate.h:
// closed form eqs 8-9 + joint refinement), except that a rig the command refuses is scored, not
// refused. Only the scoring reads the render's truth.json.
//
//   - name: relpose_images
//     type: stereo_relative_pose_images
//     params:
//       render_stage: render        # earlier stage: a sequence folder (io/SEQUENCE.md)
//       board: {cols: 9, rows: 6, square: 0.04}
//       sensor: {...}               # the sensors' design (stereo_scene.h): the estimator uses
//                                   # its exact unified model (calibration isolated)
//       corner_refinement: gnomonic # or raw: cornerSubPix in the raw image only (corner_refine.h)
//       calib_low: calib_low/calib.yaml   # optional: estimated intrinsics (an earlier stage's
//       calib_high: calib_high/calib.yaml #   calib.yaml, relative to the scenario's output)
// Metrics also score the detected corners against truth.json's exact pixels (corners.*).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "omni3d/camera_files/files.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/pipelines/stereo_calib_file.h"
#include "omni3d/pipelines/stereo_calibrate.h"
#include "omni3d/stereo/board_pairs.h"
#include "pair_figures.h"
#include "rendered_sequence.h"
#include "stages.h"
#include "stereo_scene.h"
#include "stereo_tables.h"

namespace omni3d {
namespace {

// Scoring only: the true high_from_low of the rendered sequence.
Rigid3d true_high_from_low(const nlohmann::json& truth, const std::filesystem::path& truth_file) {
  if (!truth.contains("high_from_low")) {
    throw InputError(truth_file.string(), 0, "high_from_low", "missing (a one-sensor render?)");
  }
  return stages::pose_from_json(truth.at("high_from_low"));
}

// Scoring only: distance of each detected corner (every image where the board was found) to the
// nearest exact corner pixel of truth.json's frame of the same number (NNNNNN_<sensor>.png).
nlohmann::json corner_errors(const nlohmann::json& truth,
                             const std::vector<std::filesystem::path>& files,
                             const std::vector<std::optional<Corners>>& corners,
                             const std::string& sensor) {
  std::vector<double> errors;
  for (size_t i = 0; i < files.size(); ++i) {
    if (!corners[i]) continue;
    const int index = std::stoi(files[i].filename().string().substr(0, 6));
    for (const nlohmann::json& frame : truth.at("frames")) {
      if (frame.at("index").get<int>() != index) continue;
      for (const nlohmann::json& s : frame.at("sensors")) {
        if (s.at("sensor").get<std::string>() != sensor) continue;
        // The nearest exact corner (the truth's index order need not be BoardSpec's).
        std::vector<Eigen::Vector2d> exact;
        for (const nlohmann::json& c : s.at("boards").at(0).at("corners")) {
          exact.emplace_back(c.at("pixel")[0].get<double>(), c.at("pixel")[1].get<double>());
        }
        for (const Eigen::Vector2d& corner : *corners[i]) {
          double nearest = 1e30;
          for (const Eigen::Vector2d& px : exact) nearest = std::min(nearest, (corner - px).norm());
          errors.push_back(nearest);
        }
      }
    }
  }
  double sum2 = 0, sum = 0, worst = 0;
  for (double e : errors) {
    sum2 += e * e;
    sum += e;
    worst = std::max(worst, e);
  }
  const double n = std::max<double>(1.0, static_cast<double>(errors.size()));
  return {{"points", static_cast<int>(errors.size())},
          {"mean_px", sum / n},
          {"rms_px", std::sqrt(sum2 / n)},
          {"max_px", worst}};
}

}  // namespace

nlohmann::json run_stereo_relative_pose_images_stage(const ConfigNode& params, StageContext& ctx) {
  const std::string render = params.at("render_stage").as_string();
  const ConfigNode b = params.at("board");
  const BoardSpec board{b.at("cols").as_int(2, 100), b.at("rows").as_int(2, 100),
                        b.at("square").as_double(1e-3, 10.0)};
  const CatadioptricSensor sensor = stages::read_sensor(params.at("sensor"));
  BoardDetectionOptions detection;
  if (const auto node = params.find("corner_refinement")) {
    detection.gnomonic_refinement = node->as_choice({"gnomonic", "raw"}) == "gnomonic";
  }
  // Calibrations written by earlier stages: named now, read once the check pass is over.
  const auto calib_low = params.find("calib_low"), calib_high = params.find("calib_high");
  ctx.params_read();
  const std::filesystem::path folder = ctx.scenario_out_dir / render;
  // The sequence pairs them by time stamp.
  const std::vector<std::filesystem::path> low =
      stages::frame_files(folder, "low", params.at("render_stage"));
  const std::vector<std::filesystem::path> high =
      stages::frame_files(folder, "high", params.at("render_stage"));

  UnifiedCamera<double> low_camera = sensor.unified_camera(), high_camera = low_camera;
  if (calib_low) low_camera = read_calibration_file(ctx.scenario_out_dir / calib_low->as_string());
  if (calib_high) {
    high_camera = read_calibration_file(ctx.scenario_out_dir / calib_high->as_string());
  }
  const BoardPairs pairs =
      pipelines::detect_board_pairs(low, high, board, low_camera, high_camera, detection);
  if (pairs.views.empty()) throw EstimationError("no pair with the board detected in both images");
  pipelines::StereoCalibratePipelineOptions options;
  options.min_pairs = 1;
  options.refuse_implausible = false;  // scored: the metrics say how wrong it is
  const StereoCalibrationReport r =
      pipelines::calibrate_stereo_pairs(pairs, {low.begin(), low.end()}, {high.begin(), high.end()},
                                        board, low_camera, high_camera, options)
          .report;
  pipelines::write_stereo_calib(ctx.out_dir / "stereo_calib.yaml", r.rig, &r);

  std::ostringstream note;
  note << pairs.views.size() << " of " << low.size() << " rendered pairs (" << render
       << "), board detected in both images (omni3d_board), "
       << (params.has("calib_low") ? "intrinsics: the calibration files given."
                                   : "intrinsics: the exact unified model of the sensors' design "
                                     "(calibration isolated).");
  for (const std::string& why : pairs.skipped) note << " Skipped " << why << ".";
  if (!r.order_note.empty()) note << " Corner order: " << r.order_note << ".";
  const std::filesystem::path truth_file = folder / "truth.json";
  const nlohmann::json truth = nlohmann::json::parse(read_text_file(truth_file));
  nlohmann::json result = table3_result(r, true_high_from_low(truth, truth_file), note.str());
  result["metrics"]["pairs_used"] = static_cast<int>(pairs.views.size());
  result["metrics"]["corners"] = {{"low", corner_errors(truth, low, pairs.low, "low")},
                                  {"high", corner_errors(truth, high, pairs.high, "high")}};
  const Eigen::Vector2i size(pairs.first_low.cols, pairs.first_low.rows);
  result["figures"] =
      nlohmann::json::array({stages::stereo_residuals_figure(ctx.out_dir, r, pairs.views, size)});
  return result;
}

}  // namespace omni3d
