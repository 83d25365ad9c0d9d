// Stage `slam`: the stereo SLAM (estimator/slam) on an earlier render stage's sequence, scored
// against truth and beside the simulated wheel odometry (paper section 5.4, Fig 18).
//
//   - name: slam
//     type: slam
//     params:
//       render_stage: render             # an earlier render stage's sequence, or
//       render: {scene: ..., design: ..., trajectory: ..., step_m: ..., noise: {...}}
//                                        # the render stage's params: this stage renders its own
//                                        # sequence into render/ (a sweep varies its keys)
//       design: {sensor: {mirror: {...}, camera: {...}}, baseline: 0.10}  # the design's exact
//                                        # unified models and relative pose, or
//       stereo_calib: stereo/stereo_calib.yaml   # an estimated stereo calibration (relative to
//                                        # the scenario's output)
//       calib_low: calib_low/calib.yaml  # optional estimated intrinsics (ditto)
//       calib_high: calib_high/calib.yaml
//       features: sift      max_features: 2000     init: absolute_pose     noncentral: false
//       sift_upsample: false                       # SIFT's first octave on the image doubled
//       sift_octave_layers: 3                      # SIFT's scales per octave (2: faster, worse)
//       opencv_sift: false                         # cv::SIFT (the same features, slower)
//       window: 5           compare_init: true     # also run the paper's essential init
//       loop_closure: false                        # place recognition, pose graph, global BA
//       odometry: true                             # the render's odometry.tum as motion prior
//       rpe_lengths: [2, 5, 10]
//   (`rig` and `rig_file`, the old names of `design` and `stereo_calib`, still work, with a
//   warning.)
//
// The estimator sees the images and the stereo calibration only. Scoring reads
// trajectory_truth.tum, odometry.tum and truth.json's rig_from_sensor of the low sensor (the
// estimate is the low sensor's trajectory, world = its first frame), and writes that truth of the
// low sensor beside the estimate (trajectory_truth_low.tum): `omni3d eval
// slam/trajectory_truth_low.tum slam/trajectory.tum --out DIR` gives the ATE of metrics.json.
#include <sstream>

#include "omni3d/camera_files/files.h"
#include "omni3d/eval/trajectory_metrics.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/renamed.h"
#include "omni3d/io/sequence.h"
#include "omni3d/pipelines/odometry_file.h"
#include "omni3d/pipelines/slam.h"
#include "omni3d/pipelines/stereo_calib_file.h"
#include "omni3d/pipelines/tum.h"
#include "omni3d/reports/paper_values.h"
#include "rendered_sequence.h"
#include "slam_figures.h"
#include "slam_scoring.h"
#include "stages.h"
#include "stereo_scene.h"

namespace omni3d {
namespace stages {

// Scoring only: a trajectory of the rig (TUM) as the trajectory of the low sensor.
eval::Trajectory low_sensor_trajectory(const eval::Trajectory& rig, const Rigid3d& rig_from_low) {
  eval::Trajectory out = rig;
  for (eval::TimedPose& p : out) p.world_from_body = p.world_from_body * rig_from_low;
  return out;
}

nlohmann::json score_trajectory(const eval::Trajectory& estimate, const eval::Trajectory& truth,
                                const std::vector<double>& lengths) {
  const eval::AssociatedPairs pairs = eval::associate(estimate, truth);
  const eval::AbsoluteError ate =
      eval::absolute_trajectory_error(pairs, eval::align(pairs, eval::AlignmentKind::kSE3));
  const eval::Drift drift = eval::drift(pairs);
  const eval::RelativeError rpe = eval::relative_pose_error(pairs, lengths);
  nlohmann::json j = {{"poses", pairs.size()},
                      {"ate_rmse_m", ate.rmse_m},
                      {"ate_max_m", ate.max_m},
                      {"ate_alignment", eval::to_string(ate.alignment.kind)},
                      {"ate_rotation_rmse_deg", ate.rotation_rmse_deg},
                      {"drift_final_pct", drift.final_pct},
                      {"drift_mean_pct", drift.mean_pct},
                      {"final_error_m", drift.final_error_m},
                      {"path_length_m", drift.path_length_m},
                      {"rpe_translation_pct", rpe.translation_pct},
                      {"rpe_rotation_deg_per_m", rpe.rotation_deg_per_m}};
  for (const eval::RelativeErrorAtLength& at : rpe.lengths) {
    std::ostringstream key;
    key << "rpe_" << at.length_m << "m";
    j[key.str()] = {{"translation_pct", at.translation_pct},
                    {"rotation_deg_per_m", at.rotation_deg_per_m},
                    {"segments", at.segments}};
  }
  return j;
}

LowSensorTruth read_low_sensor_truth(const std::filesystem::path& folder) {
  const nlohmann::json truth = stages::read_truth(folder);
  Rigid3d rig_from_low;
  for (const nlohmann::json& s : truth.at("sensors")) {
    if (s.at("name") == "low")
      rig_from_low = stages::pose_from_json(s.at("sensor_from_rig")).inverse();
  }
  return {low_sensor_trajectory(pipelines::read_tum_file(folder / "trajectory_truth.tum"),
                                rig_from_low),
          low_sensor_trajectory(pipelines::read_tum_file(folder / "odometry.tum"), rig_from_low)};
}

}  // namespace stages

namespace {

using stages::LowSensorTruth;
using stages::read_low_sensor_truth;
using stages::score_trajectory;

StereoRig read_estimator_rig(const ConfigNode& params, const StageContext& ctx) {
  StereoRig rig;
  const auto file = find_renamed(params, "stereo_calib", "rig_file");
  const auto calib_low = params.find("calib_low"), calib_high = params.find("calib_high");
  if (!file) {
    const ConfigNode design = at_renamed(params, "design", "rig");
    const CatadioptricSensor sensor = stages::read_sensor(design.at("sensor"));
    const double baseline = design.at("baseline").as_double(1e-3, 10.0);
    rig.low = rig.high = sensor.unified_camera();
    rig.high_from_low =
        stages::rig_from_sensor_at(baseline).inverse() * stages::rig_from_sensor_at(0.0);
  }
  if (ctx.check_only) return rig;  // the check pass: earlier stages' files do not exist yet
  if (file) rig = pipelines::read_stereo_calib(ctx.scenario_out_dir / file->as_string());
  if (calib_low) rig.low = read_calibration_file(ctx.scenario_out_dir / calib_low->as_string());
  if (calib_high) rig.high = read_calibration_file(ctx.scenario_out_dir / calib_high->as_string());
  return rig;
}

SequenceSlamOptions read_options(const ConfigNode& params) {
  SequenceSlamOptions o;
  if (auto v = params.find("features")) {
    o.features.type = feature_type_names().parse(*v);
  }
  if (auto v = params.find("max_features")) o.features.max_features = v->as_int(8, 100000);
  o.features.sift_upsample = params.get_or("sift_upsample", false);
  if (auto v = params.find("sift_octave_layers")) o.features.sift_octave_layers = v->as_int(1, 8);
  o.features.opencv_sift = params.get_or("opencv_sift", false);
  if (auto v = params.find("init")) {
    o.slam.initialisation = motion_initialisation_names().parse(*v);
  }
  o.slam.absolute.noncentral = params.get_or("noncentral", false);
  if (auto v = params.find("window")) o.slam.local_window = v->as_int(1, 1000);
  o.slam.loop_closure = params.get_or("loop_closure", false);
  return o;
}

// The loop: the SLAM with loop closure against the same SLAM without it ("before", the trajectory
// that no closure corrected), and the first closure's frames.
nlohmann::json loop_metrics(const SequenceSlamResult& with, const SequenceSlamResult& without,
                            const eval::Trajectory& truth, const std::vector<double>& lengths) {
  nlohmann::json j = {{"closures", with.loops.size()},
                      {"before", score_trajectory(without.trajectory, truth, lengths)},
                      {"after", score_trajectory(with.trajectory, truth, lengths)}};
  if (!with.loops.empty()) {
    const StereoSlam::LoopClosure& first = with.loops.front();
    j["first_frame"] = first.frame;
    j["first_matched_frame"] = first.matched_frame;
    j["first_closure"] = {
        {"before", score_trajectory(first.before, truth, lengths)},
        {"after_pose_graph", score_trajectory(first.after_pose_graph, truth, lengths)},
        {"after", score_trajectory(first.after, truth, lengths)}};
  }
  j["after_ate_rmse_pct_of_path"] =
      j["after"]["ate_rmse_m"].get<double>() / j["after"]["path_length_m"].get<double>() * 100.0;
  return j;
}

nlohmann::json table_row(const std::string& name, const nlohmann::json& m) {
  return nlohmann::json::array({name, m["drift_final_pct"], m["drift_mean_pct"], m["ate_rmse_m"],
                                m["rpe_translation_pct"], m["rpe_rotation_deg_per_m"]});
}

std::string table_note(const SequenceSlamResult& result, const std::filesystem::path& folder,
                       std::size_t lengths) {
  std::ostringstream note;
  note << result.frames.size() << " frames of " << folder.filename().string() << ", "
       << result.map.keyframes.size() << " keyframes, " << result.map.landmarks.size()
       << " landmarks; " << result.count(TrackState::kSkipped) << " skipped, "
       << result.count(TrackState::kLost) << " lost. Drift: the first pose put on the truth's, "
       << "end-point error over the distance travelled; mean: the same at every pose past 10 % "
       << "of the path. ATE after SE3 (Umeyama) alignment. RPE as KITTI over " << lengths
       << " lengths. The paper reports a mean error around 12 % on its real run.";
  if (!result.loops.empty()) {
    note << " " << result.loops.size() << " loop closures, the first at frame "
         << result.loops.front().frame << " with frame " << result.loops.front().matched_frame
         << "; 'before loop closure' is the same SLAM without loop closure; the rows 'up to the "
         << "first closure' score the trajectory of the frames up to it as it was just before, "
         << "after the pose graph, and after the global BA that follows.";
  }
  return note.str();
}

}  // namespace

// The stage's sequence: an earlier render stage's folder, or its own `render` (rendered after
// every other key is read: the render stage's params_read ends the check pass).
std::filesystem::path slam_sequence(const ConfigNode& params, const StageContext& ctx) {
  if (auto render = params.find("render")) {
    if (params.find("render_stage")) {
      throw InputError(ctx.scenario_file.string(), render->line(), "render",
                       "give render_stage or render, not both");
    }
    StageContext own = ctx;
    own.out_dir = ctx.out_dir / "render";
    if (!ctx.check_only) std::filesystem::create_directories(own.out_dir);
    run_render_stage(*render, own);
    return own.out_dir;
  }
  return ctx.scenario_out_dir / params.at("render_stage").as_string();
}

nlohmann::json run_slam_stage(const ConfigNode& params, StageContext& ctx) {
  const StereoRig rig = read_estimator_rig(params, ctx);
  std::vector<double> lengths = {2.0, 5.0, 10.0};
  if (auto v = params.find("rpe_lengths")) lengths = v->as_doubles();
  const bool compare_init = params.get_or("compare_init", false);
  const bool use_odometry = params.get_or("odometry", true);
  SequenceSlamOptions options = read_options(params);
  const std::filesystem::path folder = slam_sequence(params, ctx);
  ctx.params_read();
  const Sequence sequence = read_sequence(folder);
  if (use_odometry && !sequence.odometry_file.empty()) {
    options.odometry = pipelines::read_odometry(sequence.odometry_file);
  }

  const SequenceSlamResult result = pipelines::run_sequence_slam(sequence, rig, options);
  pipelines::write_slam_outputs(ctx.out_dir, result);

  // Scoring.
  const LowSensorTruth truth = read_low_sensor_truth(folder);
  // The truth of the body that trajectory.tum holds, for `omni3d eval` (scoring's file only).
  write_file_atomic(ctx.out_dir / "trajectory_truth_low.tum", pipelines::tum_text(truth.truth));
  nlohmann::json metrics;
  metrics["slam"] = score_trajectory(result.trajectory, truth.truth, lengths);
  metrics["odometry"] = score_trajectory(truth.odometry, truth.truth, lengths);
  metrics["slam_over_odometry_ate"] =
      metrics["slam"]["ate_rmse_m"].get<double>() /
      std::max(1e-12, metrics["odometry"]["ate_rmse_m"].get<double>());
  metrics["odometry_over_slam_drift"] =
      metrics["odometry"]["drift_final_pct"].get<double>() /
      std::max(1e-9, metrics["slam"]["drift_final_pct"].get<double>());
  metrics["paper_mean_error_pct"] = paper::kSlamMeanErrorPct;
  metrics["frames"] = static_cast<int>(result.frames.size());
  metrics["keyframes"] = static_cast<int>(result.map.keyframes.size());
  metrics["landmarks"] = static_cast<int>(result.map.landmarks.size());
  metrics["skipped"] = result.count(TrackState::kSkipped);
  metrics["lost"] = result.count(TrackState::kLost);
  metrics["relocalised"] = result.count(TrackState::kRelocalised);
  metrics["odometry_prior"] = result.odometry_prior;
  if (result.global_done) metrics["global_ba_final_rms_px"] = result.global.final_rms_px;
  if (options.slam.loop_closure) {
    SequenceSlamOptions open_loop = options;
    open_loop.slam.loop_closure = false;
    const SequenceSlamResult without = pipelines::run_sequence_slam(sequence, rig, open_loop);
    pipelines::write_slam_outputs(ctx.out_dir / "without_loop_closure", without);
    metrics["loop_closures"] = static_cast<int>(result.loops.size());
    metrics["loop"] = loop_metrics(result, without, truth.truth, lengths);
  }

  const std::string ours = "SLAM (" + to_string(options.slam.initialisation) + ")";
  nlohmann::json rows = nlohmann::json::array();
  if (metrics.contains("loop")) {
    rows.push_back(table_row(ours + ", before loop closure", metrics["loop"]["before"]));
    rows.push_back(table_row(ours + ", after loop closure", metrics["loop"]["after"]));
    if (metrics["loop"].contains("first_closure")) {
      const nlohmann::json& first = metrics["loop"]["first_closure"];
      const std::string at = "up to the first closure (frame " +
                             std::to_string(metrics["loop"]["first_frame"].get<int>()) + "): ";
      rows.push_back(table_row(at + "before it", first["before"]));
      rows.push_back(table_row(at + "after the pose graph", first["after_pose_graph"]));
      rows.push_back(table_row(at + "after pose graph + global BA", first["after"]));
    }
  } else {
    rows.push_back(table_row(ours, metrics["slam"]));
  }
  stages::NamedTrajectories plotted = {{ours, result.trajectory}};
  if (compare_init) {
    SequenceSlamOptions other = options;
    other.slam.initialisation = options.slam.initialisation == MotionInitialisation::kEssential
                                    ? MotionInitialisation::kAbsolutePose
                                    : MotionInitialisation::kEssential;
    const std::string name = to_string(other.slam.initialisation);
    SequenceSlamResult r2 = pipelines::run_sequence_slam(sequence, rig, other);
    pipelines::write_slam_outputs(ctx.out_dir / name, r2);
    metrics["slam_" + name] = score_trajectory(r2.trajectory, truth.truth, lengths);
    rows.push_back(table_row("SLAM (" + name + ")", metrics["slam_" + name]));
    plotted.emplace_back("SLAM (" + name + ")", std::move(r2.trajectory));
  }
  rows.push_back(table_row("wheel odometry (simulated)", metrics["odometry"]));
  rows.push_back(
      nlohmann::json::array({"paper, SLAM on the real 30 m run", paper::kSlamMeanErrorPct, nullptr,
                             nullptr, nullptr, nullptr}));
  plotted.emplace_back("wheel odometry (simulated)", truth.odometry);

  return {{"metrics", metrics},
          {"tables",
           {{{"title", "Section 5.4 / Fig 18: SLAM against truth, beside the wheel odometry"},
             {"columns",
              {"", "drift (% of distance)", "mean drift (%)", "ATE RMSE (m)", "RPE (%)",
               "RPE (deg/m)"}},
             {"rows", rows},
             {"note", table_note(result, folder, lengths.size())}}}},
          {"figures", nlohmann::json::array({stages::slam_top_view_figure(ctx.out_dir, truth.truth,
                                                                          plotted, result.map)})},
          {"files",
           {"trajectory.tum", "trajectory_truth_low.tum", "map.ply", "frames.csv", "timing.json"}}};
}

}  // namespace omni3d
