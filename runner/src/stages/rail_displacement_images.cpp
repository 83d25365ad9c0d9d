// Stage "rail_displacement_images" (paper Table 4 on rendered images): one sensor's images along
// the rail (an earlier render stage with a one-sensor rig), the expected boards detected in each
// (omni3d_board MultiBoardDetector: several boards per image, named by their inner size), each
// position's displacement from the first by the same estimator as rail_displacement
// (rail_table.h). Only the scoring reads the render's truth.json.
//
//   - name: rail_images
//     type: rail_displacement_images
//     params:
//       render_stage: render        # a sequence folder (io/SEQUENCE.md) along the rail
//       sensor_name: low            # optional, default low
//       boards: [{name: pattern1, cols: 9, rows: 6, square: 0.08}, ...]
//       sensor: {...}               # the sensor's design (stereo_scene.h): the estimator uses
//                                   # its exact unified model (calibration isolated)
#include <sstream>

#include "omni3d/io/error.h"
#include "omni3d/reports/paper_values.h"
#include "rail_table.h"
#include "rendered_sequence.h"
#include "stages.h"
#include "stereo_scene.h"

namespace omni3d {
namespace {

// Scoring only: the sensor's focus in the world at each frame of the render.
std::vector<Eigen::Vector3d> true_sensor_positions(const nlohmann::json& truth,
                                                   const std::string& sensor) {
  Rigid3d sensor_from_rig;
  for (const nlohmann::json& s : truth.at("sensors")) {
    if (s.at("name") == sensor) sensor_from_rig = stages::pose_from_json(s.at("sensor_from_rig"));
  }
  std::vector<Eigen::Vector3d> positions;
  for (const nlohmann::json& frame : truth.at("frames")) {
    const Rigid3d world_from_sensor =
        stages::pose_from_json(frame.at("world_from_rig")) * sensor_from_rig.inverse();
    positions.push_back(world_from_sensor.translation);
  }
  return positions;
}

}  // namespace

nlohmann::json run_rail_displacement_images_stage(const ConfigNode& params, StageContext& ctx) {
  const std::string render = params.at("render_stage").as_string();
  const std::string sensor_name = params.get_or<std::string>("sensor_name", "low");
  const std::vector<ExpectedBoard> boards = stages::read_expected_boards(params.at("boards"));
  const UnifiedCamera<double> unified = stages::read_sensor(params.at("sensor")).unified_camera();
  ctx.params_read();
  const std::filesystem::path folder = ctx.scenario_out_dir / render;
  const auto images = stages::frame_files(folder, sensor_name, params.at("render_stage"));
  if (images.size() < 2) throw params.at("render_stage").error("the rail needs two frames or more");

  // Estimator: detection in every image, then one stereo calibration per position.
  const std::vector<MultiBoardDetection> found =
      stages::detect_boards(images, boards, unified, ctx.threads);
  std::ostringstream missing;
  for (size_t i = 0; i < images.size(); ++i) {
    for (size_t b = 0; b < boards.size(); ++b) {
      if (!found[i].boards[b].found) {
        missing << " " << images[i].filename().string() << ": " << boards[b].name << " not found ("
                << found[i].boards[b].reason << ").";
      }
    }
  }
  const nlohmann::json truth = stages::read_truth(folder);
  const std::vector<Eigen::Vector3d> positions = true_sensor_positions(truth, sensor_name);
  if (positions.size() != images.size()) {
    throw InputError((folder / "truth.json").string(), 0, "frames",
                     "truth has " + std::to_string(positions.size()) + " frames, the folder " +
                         std::to_string(images.size()) + " images");
  }
  stages::RailTable table;
  int boards_used = 0;
  for (size_t j = 1; j < images.size(); ++j) {
    std::vector<StereoView> views;
    for (size_t b = 0; b < boards.size(); ++b) {
      const BoardDetection &first = found[0].boards[b], &here = found[j].boards[b];
      if (first.found && here.found) {
        views.push_back({boards[b].name, boards[b].spec.points(), first.corners_px, here.corners_px,
                         !first.order_unambiguous || !here.order_unambiguous});
      }
    }
    if (views.empty()) {
      throw EstimationError("rail: no board detected at both the first position and frame " +
                            std::to_string(j) + ":" + missing.str());
    }
    boards_used += static_cast<int>(views.size());
    table.add_step((positions[j] - positions[0]).norm(), views, unified);
  }
  const stages::CornerAccuracy accuracy =
      stages::corner_accuracy(truth, sensor_name, boards, found);
  int detected = 0;
  for (const MultiBoardDetection& d : found) detected += d.found_count();
  table.metrics()["boards_detected"] = detected;
  table.metrics()["boards_expected"] = static_cast<int>(images.size() * boards.size());
  table.metrics()["board_views_used"] = boards_used;
  table.metrics()["corner_error_mean_px"] = accuracy.mean_px;
  table.metrics()["corner_error_max_px"] = accuracy.max_px;

  std::ostringstream note;
  note << images.size() << " rendered positions (" << render << "), " << detected << " of "
       << images.size() * boards.size()
       << " boards detected (omni3d_board, several per image), corner error vs the exact pixels "
       << "mean " << accuracy.mean_px << " px, max " << accuracy.max_px
       << " px; intrinsics: the exact unified model of the design (calibration isolated). "
       << "Paper: real images, under " << paper::kTable4MaxErrorPct << " % error." << missing.str();
  return table.result(note.str(), ctx.out_dir);
}

}  // namespace omni3d
