// Stage "compare_renderers": the same scene, sensor and frame rendered by omni3d and by POV-Ray
// at matched anti-aliasing; metrics per sensor: PSNR in the mirror disc, board-corner agreement
// (cornerSubPix from the true corners in both images), both render times.
//
//   - name: pov_agreement
//     type: compare_renderers
//     params:
//       scene: scenes/calib_board.yaml
//       design: designs/paper_mono.yaml
//       trajectory: scenes/trajectories/calib_set_a.yaml # optional: rig at the origin
//       frame: 0                                         # optional, default 0
//       sensors: [low]                                   # optional, default every sensor
//       samples_per_axis: 4                              # optional, default 4
//       povray_threads: 1                                # optional, default 1
//       texels_per_metre: 2000                           # optional: POV-Ray image maps
//       sampling: grid                                   # optional: grid | multi-jittered
//
// Metrics: "<sensor>.psnr_db", "<sensor>.corner_rms_px", ... (AgreementReport::to_json without
// the times, which vary from run to run: they go to timings.json beside the images).
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/enum_names.h"
#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/renamed.h"
#include "omni3d/sim/renderer_agreement.h"
#include "omni3d/sim/scene_io.h"
#include "stages.h"

namespace omni3d {

nlohmann::json run_compare_renderers_stage(const ConfigNode& params, StageContext& ctx) {
  const sim::Scene scene = sim::load_scene(ctx.resolve(params.at("scene").as_string()));
  const sim::SensorDesign design =
      sim::load_design(ctx.resolve(at_renamed(params, "design", "rig").as_string()));
  std::vector<sim::TrajectoryFrame> frames(1);
  if (auto trajectory = params.find("trajectory")) {
    frames = sim::sample_trajectory(sim::load_trajectory(ctx.resolve(trajectory->as_string())));
  }
  const int frame = params.get_or<int>("frame", 0);
  if (frame < 0 || frame >= static_cast<int>(frames.size())) {
    throw params.at("frame").error("no such frame (" + std::to_string(frames.size()) + " frames)");
  }
  std::vector<const sim::DesignSensor*> sensors;
  if (auto names = params.find("sensors")) {
    for (const ConfigNode& name : names->items()) {
      const sim::DesignSensor* sensor = design.find(name.as_string());
      if (sensor == nullptr) throw name.error("the design has no such sensor");
      sensors.push_back(sensor);
    }
  } else {
    for (const sim::DesignSensor& sensor : design.sensors) sensors.push_back(&sensor);
  }
  sim::AgreementOptions options;
  if (auto n = params.find("samples_per_axis")) options.samples_per_axis = n->as_int(1, 9);
  if (auto n = params.find("povray_threads")) options.povray.threads = n->as_int(1, 64);
  if (auto sampling = params.find("sampling")) {
    options.sampling = sim::pixel_sampling_names().parse(*sampling);
  }
  if (auto x = params.find("texels_per_metre")) {
    options.pov_export.texels_per_metre = x->as_double(1.0, limits::kMaxTexelsPerMetre);
  }
  options.threads = ctx.threads;
  ctx.params_read();

  nlohmann::json metrics = nlohmann::json::object();
  nlohmann::json table = {
      {"title", "omni3d vs POV-Ray (" + std::to_string(options.samples_per_axis) + "x" +
                    std::to_string(options.samples_per_axis) + " rays per pixel, frame " +
                    std::to_string(frame) + ")"},
      {"columns", {"", "target", "omni3d vs POV-Ray"}},
      {"rows", nlohmann::json::array()},
      {"note",
       "PSNR inside the mirror disc; corners refined with cv::cornerSubPix from the "
       "true corners in both images"}};
  nlohmann::json files = nlohmann::json::array({"timings.json"});
  nlohmann::json timings = nlohmann::json::object();
  for (const sim::DesignSensor* sensor : sensors) {
    const sim::AgreementReport report =
        sim::compare_renderers(scene, design, *sensor, frames[frame], ctx.out_dir, options);
    metrics[sensor->name] = report.to_json(false);
    timings[sensor->name] = {{"omni3d_seconds", report.omni3d_seconds},
                             {"povray_seconds", report.povray_seconds},
                             {"povray_parse_seconds", report.povray_parse_seconds},
                             {"povray_trace_seconds", report.povray_trace_seconds}};
    table["rows"].push_back({sensor->name + ": PSNR in the disc (dB)", ">= 30", report.psnr_db});
    table["rows"].push_back(
        {sensor->name + ": corner difference, rms (px)", "<= 0.05", report.corner_rms_px});
    table["rows"].push_back({sensor->name + ": corners compared", nullptr, report.corners});
    for (const std::string prefix : {"omni3d_", "povray_", "difference_"}) {
      files.push_back(prefix + sensor->name + ".exr");
    }
  }
  write_json_atomic(ctx.out_dir / "timings.json", timings);
  return {{"metrics", metrics}, {"tables", nlohmann::json::array({table})}, {"files", files}};
}

}  // namespace omni3d
