// Stage `render`: renders a scene seen by a rig along a trajectory (or at one pose) into the
// stage's folder, with its ground truth (sim/README.md). Later stages find the sequence under
// ctx.scenario_out_dir / "<this stage's name>" (io/SEQUENCE.md: cam0/, cam1/, truth.json, ...).
//
//   - name: render
//     type: render
//     params: {scene: scenes/calib_board.yaml, design: designs/paper_stereo_10cm.yaml,
//              trajectory: scenes/trajectories/calib_set_a.yaml, samples_per_axis: 4,
//              bits: 16, noise: {read_sigma: 0.002, shot_scale: 0.0, blur_sigma_px: 0.0},
//              range: false, step_m: 0.5}
//   step_m (optional): the distance between frames on a path trajectory (its speed set to
//   step_m x frame_rate), the frames' spacing a sweep varies.
//   noise may also hold `degradation: {...}` (render_options.h, sim/README.md).
#include "omni3d/sim/render.h"
#include "omni3d/io/enum_names.h"
#include "omni3d/io/renamed.h"
#include "omni3d/sim/scene_io.h"
#include "render_options.h"
#include "stages.h"

namespace omni3d {

namespace stages {

RenderParams read_render_params(const ConfigNode& params, const StageContext& ctx) {
  RenderParams r;
  r.scene_file = ctx.resolve(params.at("scene").as_string());
  r.scene = sim::load_scene(r.scene_file);
  if (auto file = params.find("trajectory")) {
    r.trajectory = sim::load_trajectory(ctx.resolve(file->as_string()));
    if (auto step = params.find("step_m")) {
      r.trajectory.speed = step->as_double(1e-3, 100.0) * r.trajectory.frame_rate;
    }
  } else {
    r.trajectory.name = "static";
    r.trajectory.poses = {Rigid3d()};
  }
  sim::RenderOptions& options = r.options;
  if (auto v = params.find("samples_per_axis")) options.samples_per_axis = v->as_int(1, 64);
  if (auto v = params.find("bits")) {
    options.bits = image_bits_names().parse(*v);
  }
  if (auto noise = params.find("noise")) read_sensor_effects(*noise, &options);
  if (auto v = params.find("exposure")) options.exposure = v->as_double(1e-6, 1e6);
  options.write_range = params.get_or("range", false);
  options.seed = ctx.seed;
  options.threads = ctx.threads;
  return r;
}

}  // namespace stages

nlohmann::json run_render_stage(const ConfigNode& params, StageContext& ctx) {
  const std::filesystem::path design_file =
      ctx.resolve(at_renamed(params, "design", "rig").as_string());
  const stages::RenderParams r = stages::read_render_params(params, ctx);
  const sim::SensorDesign design = sim::load_design(design_file);
  const sim::Scene& scene = r.scene;
  const sim::TrajectorySpec& trajectory = r.trajectory;
  const sim::RenderOptions& options = r.options;
  const std::filesystem::path& scene_file = r.scene_file;
  ctx.params_read();
  const sim::SequenceTruth truth =
      sim::render_sequence(scene, design, trajectory, options, ctx.out_dir, nullptr,
                           stages::render_cache_use(ctx, scene_file, scene, design_file));

  int visible = 0, corner_views = 0;
  for (const sim::FrameTruth& frame : truth.frames) {
    for (const sim::SensorFrameTruth& sensor : frame.sensors) {
      for (const sim::BoardSightTruth& board : sensor.boards) {
        visible += board.visible_count;
        corner_views += static_cast<int>(board.corners.size());
      }
    }
  }
  nlohmann::json metrics = {{"frames", truth.frames.size()},
                            {"sensors", truth.sensors.size()},
                            {"corner_views", corner_views},
                            {"visible_corner_views", visible}};
  for (const sim::SensorTruth& sensor : truth.sensors) {
    metrics["rim_radius_px"][sensor.name] = sensor.rim_radius_px;
  }
  // The sequence folder (io/SEQUENCE.md): cam0/ for the first sensor, cam1/ for the second.
  nlohmann::json files = {"truth.json", "trajectory_truth.tum", "odometry.tum", "cam0"};
  if (truth.sensors.size() > 1) files.push_back("cam1");
  return {{"metrics", metrics}, {"tables", nlohmann::json::array()}, {"files", files}};
}

}  // namespace omni3d
