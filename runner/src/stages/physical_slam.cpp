// Stage "physical_slam" (issue 25 part 3): the SLAM with the unified and with the physical
// (non-central) model on a rendered stereo sequence whose cameras sit off F' and are tilted. For
// each placement (both sensors' cameras moved alike):
//   - each sensor calibrated from its own board views with both models (physical_setup.h), the
//     rig's relative pose with each from the pair boards (calibrate_stereo with the mono models
//     held; calibrate_stereo_physical);
//   - the sequence rendered with the placement (the render stage's params but its rig: the
//     setup's mirror and camera, stacked `baseline` apart);
//   - the SLAM with the unified rig, and with the physical one (the same front end on the unified
//     models, each feature then lifted through the physical models: slam/stereo_slam.h);
//   - each trajectory's ATE against the truth of the low sensor (SE3 alignment).
// The estimator sees the images and the calibrations only.
//
//   params: (mono calibration: physical_setup.h) and
//     baseline: 0.10
//     pair_noise_px: 0.02           # on the pairs' corners (the rig's relative pose)
//     pairs: [{cols, rows, square, centre, facing}, ...]   # rig frame (stereo_scene.h)
//     render: {scene, trajectory, step_m, samples_per_axis, bits, noise}   # render.cpp
//     features: sift    max_features: 1500
//     rpe_lengths: [1, 2]
//     placements: [...]
#include "omni3d/io/sequence.h"
#include "omni3d/pipelines/slam.h"
#include "omni3d/sim/design.h"
#include "omni3d/stereo/physical_stereo.h"
#include "omni3d/stereo/stereo_calibration.h"
#include "physical_setup.h"
#include "render_options.h"
#include "slam_scoring.h"
#include "stages.h"
#include "stereo_scene.h"

namespace omni3d {
namespace {

using nlohmann::json;
constexpr const char* kStage = "physical_slam";

struct Params {
  stages::PhysicalSetup setup;
  double baseline = 0, pair_noise_px = 0;
  std::vector<stages::PlacedBoard> pairs;
  stages::RenderParams render;
  SequenceSlamOptions slam;
  std::vector<double> rpe_lengths = {1.0, 2.0};
  std::vector<stages::PhysicalPlacement> placements;
};

Params read_params(const ConfigNode& params, const StageContext& ctx) {
  Params p;
  p.setup = stages::read_physical_setup(params);
  p.baseline = params.at("baseline").as_double(1e-3, 10.0);
  p.pair_noise_px = params.get_or<double>("pair_noise_px", 0.02);
  if (!(p.pair_noise_px >= 0.0 && p.pair_noise_px <= 100.0)) {
    throw params.at("pair_noise_px").error("must be in [0, 100]");
  }
  p.pairs = stages::read_boards(params.at("pairs"));
  if (p.pairs.size() < 2) throw params.at("pairs").error("needs at least two boards");
  p.render = stages::read_render_params(params.at("render"), ctx);
  if (auto v = params.find("features")) p.slam.features.type = feature_type_names().parse(*v);
  if (auto v = params.find("max_features")) p.slam.features.max_features = v->as_int(8, 100000);
  if (auto v = params.find("rpe_lengths")) p.rpe_lengths = v->as_doubles();
  p.placements = stages::read_physical_placements(params.at("placements"));
  return p;
}

// The render's rig: the setup's sensor with the placement's camera, the high one `baseline` above.
sim::SensorDesign render_design(const Params& p, const stages::PhysicalPlacement& placement) {
  sim::SensorSpec sensor;
  sensor.mirror = p.setup.mirror;
  sensor.camera = p.setup.camera;
  sensor.placement.offset = placement.offset_m;
  sensor.placement.tilt = Eigen::Vector3d(placement.tilt_rad.x(), placement.tilt_rad.y(), 0.0);
  sim::SensorDesign rig;
  rig.name = std::string(kStage) + "_" + placement.name;
  rig.sensors = {{"low", sensor, sim::stacked_rig_from_sensor(0.0)},
                 {"high", sensor, sim::stacked_rig_from_sensor(p.baseline)}};
  return rig;
}

// Both models' rigs from the mono calibrations and the pairs.
struct Calibrated {
  StereoRig unified;
  PhysicalRig physical;
};
Calibrated calibrate(const Params& p, const CatadioptricSensor& sensor, std::uint64_t seed) {
  const stages::MonoCalibrations low = stages::calibrate_mono(p.setup, sensor, seed, kStage);
  const stages::MonoCalibrations high = stages::calibrate_mono(p.setup, sensor, seed + 100, kStage);
  std::mt19937_64 rng(seed + 2);
  const std::vector<StereoView> pairs = stages::observe_pairs(
      sensor, sensor, stages::rig_from_sensor_at(0.0).inverse(),
      stages::rig_from_sensor_at(p.baseline).inverse(), p.pairs, p.pair_noise_px, rng, kStage);
  StereoCalibrationOptions options;
  options.refine_intrinsics = false;  // the mono calibrations held, as for the physical rig
  return {calibrate_stereo(low.unified.camera, high.unified.camera, pairs, options).rig,
          calibrate_stereo_physical(low.physical.camera, high.physical.camera, pairs).rig};
}

json run_metrics(const SequenceSlamResult& r, const stages::LowSensorTruth& truth,
                 const std::vector<double>& lengths) {
  json m = stages::score_trajectory(r.trajectory, truth.truth, lengths);
  m["keyframes"] = static_cast<int>(r.map.keyframes.size());
  m["lost"] = r.count(TrackState::kLost);
  m["skipped"] = r.count(TrackState::kSkipped);
  if (r.global_done) m["global_ba_final_rms_px"] = r.global.final_rms_px;
  return m;
}

json placement_metrics(const Params& p, const stages::PhysicalPlacement& placement,
                       const StageContext& ctx) {
  const Calibrated rigs = calibrate(p, stages::placed_sensor(p.setup, placement), ctx.seed);
  const std::filesystem::path dir = ctx.out_dir / placement.name;
  const std::filesystem::path folder = dir / "render";
  std::filesystem::create_directories(folder);
  sim::render_sequence(p.render.scene, render_design(p, placement), p.render.trajectory,
                       p.render.options, folder);
  const Sequence sequence = read_sequence(folder);
  const stages::LowSensorTruth truth = stages::read_low_sensor_truth(folder);
  const SequenceSlamResult unified = pipelines::run_sequence_slam(sequence, rigs.unified, p.slam);
  SequenceSlamOptions with_physical = p.slam;
  with_physical.physical = std::make_shared<const PhysicalRig>(rigs.physical);
  const SequenceSlamResult physical =
      pipelines::run_sequence_slam(sequence, rigs.unified, with_physical);
  pipelines::write_slam_outputs(dir / "unified", unified);
  pipelines::write_slam_outputs(dir / "physical", physical);
  json m = {{"unified", run_metrics(unified, truth, p.rpe_lengths)},
            {"physical", run_metrics(physical, truth, p.rpe_lengths)}};
  m["unified_over_physical_ate"] =
      m["unified"]["ate_rmse_m"].get<double>() / m["physical"]["ate_rmse_m"].get<double>();
  return m;
}

json table_row(const stages::PhysicalPlacement& placement, const json& m) {
  const json& u = m["unified"];
  const json& p = m["physical"];
  return json::array({placement.name, 1e3 * u["ate_rmse_m"].get<double>(),
                      1e3 * p["ate_rmse_m"].get<double>(), m["unified_over_physical_ate"],
                      u["ate_rotation_rmse_deg"], p["ate_rotation_rmse_deg"],
                      u.value("global_ba_final_rms_px", NAN),
                      p.value("global_ba_final_rms_px", NAN), u["keyframes"], p["keyframes"]});
}

}  // namespace

json run_physical_slam_stage(const ConfigNode& params, StageContext& ctx) {
  const Params p = read_params(params, ctx);
  ctx.params_read();
  json metrics = json::object(), rows = json::array();
  for (const stages::PhysicalPlacement& placement : p.placements) {
    const json m = placement_metrics(p, placement, ctx);
    rows.push_back(table_row(placement, m));
    metrics[placement.name] = m;
  }
  const std::string note =
      "Both sensors' cameras placed alike; each sensor calibrated from " +
      std::to_string(p.setup.views) + " board views (corners exact + " +
      stages::label_number(p.setup.noise_px) + " px), the rig from " +
      std::to_string(p.pairs.size()) + " pairs (+ " + stages::label_number(p.pair_noise_px) +
      " px). The sequence rendered with that placement; the SLAM (" +
      to_string(p.slam.features.type) +
      ", absolute pose, local and global BA, no odometry) with the unified rig, and with the "
      "physical one: the same "
      "features, each lifted to a ray with its own origin on the mirror (stereo triangulation, "
      "GP3P, BA through the physical projection). ATE RMSE after SE3 alignment against the low "
      "sensor's true trajectory.";
  const json table = {
      {"title", "SLAM with the unified and the physical model, cameras off F'"},
      {"columns",
       {"camera placement", "unified ATE mm", "physical ATE mm", "unified / physical",
        "unified rotation deg", "physical rotation deg", "unified BA rms px", "physical BA rms px",
        "unified keyframes", "physical keyframes"}},
      {"rows", rows},
      {"note", note}};
  return {{"metrics", metrics}, {"tables", json::array({table})}};
}

}  // namespace omni3d
