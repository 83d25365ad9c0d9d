// Stage `slam`: the stereo SLAM (estimator/slam) on an earlier render stage's sequence, scored
// against truth and beside the simulated wheel odometry (paper section 5.4, Fig 18).
//
//   - name: slam
//     type: slam
//     params:
//       render_stage: render
//       rig: {sensor: {mirror: {...}, camera: {...}}, baseline: 0.10}   # the design rig, or
//       rig_file: stereo/RIG.yaml        # an estimated rig (relative to the scenario's output)
//       calib_low: calib_low/calib.yaml  # optional estimated intrinsics (ditto)
//       calib_high: calib_high/calib.yaml
//       features: sift      max_features: 2000     init: absolute_pose     noncentral: false
//       window: 5           compare_init: true     # also run the paper's essential init
//       rpe_lengths: [2, 5, 10]
//
// The estimator sees the images and the rig only. Scoring reads trajectory_truth.tum, odometry.tum
// and truth.json's rig_from_sensor of the low sensor (the estimate is the low sensor's
// trajectory, world = its first frame).
#include <sstream>

#include "omni3d/calib/calib_files.h"
#include "omni3d/camera_files/files.h"
#include "omni3d/eval/trajectory_metrics.h"
#include "omni3d/eval/tum.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/sequence.h"
#include "omni3d/reports/paper_values.h"
#include "omni3d/slam/sequence_slam.h"
#include "omni3d/stereo/rig_file.h"
#include "rendered_sequence.h"
#include "stages.h"
#include "stereo_scene.h"

namespace omni3d {
namespace {

StereoRig read_estimator_rig(const ConfigNode& params, const StageContext& ctx) {
  StereoRig rig;
  const auto file = params.find("rig_file");
  const auto calib_low = params.find("calib_low"), calib_high = params.find("calib_high");
  if (!file) {
    const ConfigNode design = params.at("rig");
    const CatadioptricSensor sensor = stages::read_sensor(design.at("sensor"));
    const double baseline = design.at("baseline").as_double(1e-3, 10.0);
    rig.low = rig.high = sensor.unified_camera();
    rig.high_from_low =
        stages::rig_from_sensor_at(baseline).inverse() * stages::rig_from_sensor_at(0.0);
  }
  if (ctx.check_only) return rig;  // the check pass: earlier stages' files do not exist yet
  if (file) rig = read_rig_yaml(ctx.scenario_out_dir / file->as_string());
  if (calib_low) rig.low = read_calibration_file(ctx.scenario_out_dir / calib_low->as_string());
  if (calib_high) rig.high = read_calibration_file(ctx.scenario_out_dir / calib_high->as_string());
  return rig;
}

SequenceSlamOptions read_options(const ConfigNode& params) {
  SequenceSlamOptions o;
  if (auto v = params.find("features")) {
    o.features.type = feature_type_from_string(v->as_choice({"sift", "orb", "akaze"}));
  }
  if (auto v = params.find("max_features")) o.features.max_features = v->as_int(8, 100000);
  if (auto v = params.find("init")) {
    o.slam.initialisation =
        motion_initialisation_from_string(v->as_choice({"absolute_pose", "essential"}));
  }
  o.slam.absolute.noncentral = params.get_or("noncentral", false);
  if (auto v = params.find("window")) o.slam.local_window = v->as_int(1, 1000);
  return o;
}

// Scoring only: a trajectory of the rig (TUM) as the trajectory of the low sensor.
eval::Trajectory low_sensor_trajectory(const eval::Trajectory& rig, const Rigid3d& rig_from_low) {
  eval::Trajectory out = rig;
  for (eval::TimedPose& p : out) p.world_from_body = p.world_from_body * rig_from_low;
  return out;
}

nlohmann::json score(const eval::Trajectory& estimate, const eval::Trajectory& truth,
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

}  // namespace

nlohmann::json run_slam_stage(const ConfigNode& params, StageContext& ctx) {
  const std::filesystem::path folder = ctx.scenario_out_dir / params.at("render_stage").as_string();
  const StereoRig rig = read_estimator_rig(params, ctx);
  const SequenceSlamOptions options = read_options(params);
  std::vector<double> lengths = {2.0, 5.0, 10.0};
  if (auto v = params.find("rpe_lengths")) lengths = v->as_doubles();
  const bool compare_init = params.get_or("compare_init", false);
  ctx.params_read();
  const Sequence sequence = read_sequence(folder);

  const SequenceSlamResult result = run_sequence_slam(sequence, rig, options);
  write_slam_outputs(ctx.out_dir, result);

  // Scoring.
  const nlohmann::json truth = stages::read_truth(folder);
  Rigid3d rig_from_low;
  for (const nlohmann::json& s : truth.at("sensors")) {
    if (s.at("name") == "low")
      rig_from_low = stages::pose_from_json(s.at("sensor_from_rig")).inverse();
  }
  const eval::Trajectory truth_low =
      low_sensor_trajectory(eval::read_tum_file(folder / "trajectory_truth.tum"), rig_from_low);
  const eval::Trajectory odometry_low =
      low_sensor_trajectory(eval::read_tum_file(folder / "odometry.tum"), rig_from_low);
  nlohmann::json metrics;
  metrics["slam"] = score(result.trajectory, truth_low, lengths);
  metrics["odometry"] = score(odometry_low, truth_low, lengths);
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
  if (result.global_done) metrics["global_ba_final_rms_px"] = result.global.final_rms_px;

  nlohmann::json rows = nlohmann::json::array();
  auto row = [&](const std::string& name, const nlohmann::json& m) {
    rows.push_back(
        nlohmann::json::array({name, m["drift_final_pct"], m["drift_mean_pct"], m["ate_rmse_m"],
                               m["rpe_translation_pct"], m["rpe_rotation_deg_per_m"]}));
  };
  row("SLAM (" + to_string(options.slam.initialisation) + ")", metrics["slam"]);
  if (compare_init) {
    SequenceSlamOptions other = options;
    other.slam.initialisation = options.slam.initialisation == MotionInitialisation::kEssential
                                    ? MotionInitialisation::kAbsolutePose
                                    : MotionInitialisation::kEssential;
    const SequenceSlamResult r2 = run_sequence_slam(sequence, rig, other);
    write_slam_outputs(ctx.out_dir / to_string(other.slam.initialisation), r2);
    metrics["slam_" + to_string(other.slam.initialisation)] =
        score(r2.trajectory, truth_low, lengths);
    row("SLAM (" + to_string(other.slam.initialisation) + ")",
        metrics["slam_" + to_string(other.slam.initialisation)]);
  }
  row("wheel odometry (simulated)", metrics["odometry"]);
  rows.push_back(
      nlohmann::json::array({"paper, SLAM on the real 30 m run", paper::kSlamMeanErrorPct, nullptr,
                             nullptr, nullptr, nullptr}));

  // Timing apart from the metrics: wall clock is not deterministic.
  nlohmann::json timing = {{"global_ba_s", result.global.seconds}};
  double features = 0, track = 0;
  for (const FrameTiming& t : result.timing) {
    features += t.features_s;
    track += t.track_s;
  }
  timing["features_s_per_frame"] = features / std::max<std::size_t>(1, result.timing.size());
  timing["track_s_per_frame"] = track / std::max<std::size_t>(1, result.timing.size());
  write_json_atomic(ctx.out_dir / "timing.json", timing);

  std::ostringstream note;
  note << result.frames.size() << " frames of " << folder.filename().string() << ", "
       << result.map.keyframes.size() << " keyframes, " << result.map.landmarks.size()
       << " landmarks; " << result.count(TrackState::kSkipped) << " skipped, "
       << result.count(TrackState::kLost) << " lost. Drift: the first pose put on the truth's, "
       << "end-point error over the distance travelled; mean: the same at every pose past 10 % "
       << "of the path. ATE after SE3 (Umeyama) alignment. RPE as KITTI over " << lengths.size()
       << " lengths. The paper reports a mean error around 12 % on its real run.";
  return {{"metrics", metrics},
          {"tables",
           {{{"title", "Section 5.4 / Fig 18: SLAM against truth, beside the wheel odometry"},
             {"columns",
              {"", "drift (% of distance)", "mean drift (%)", "ATE RMSE (m)", "RPE (%)",
               "RPE (deg/m)"}},
             {"rows", rows},
             {"note", note.str()}}}},
          {"files", {"trajectory.tum", "map.ply", "frames.csv", "timing.json"}}};
}

}  // namespace omni3d
