#pragma once
// The stages' YAML form of the renderer's sensor effects (sim/README.md "Degradations"): one
// reader for the `render` and `calibration` stages, so both accept the same keys.
//
//   degradation: {defocus: {psf: gaussian, centre_px: 1.0, edge_px: 2.0},
//                 chromatic: {lateral_px: 1.0, axial_px: 0.5}, vignetting: 0.3,
//                 gain: 1.2, gamma: 2.2, quantize_bits: 8, jpeg_quality: 85,
//                 motion_blur: {exposure_s: 0.02, samples: 5}}
#include <filesystem>

#include "omni3d/io/config.h"
#include "omni3d/runner/stage.h"
#include "omni3d/sim/render.h"
#include "omni3d/sim/scene_io.h"

namespace omni3d::stages {

// Every key is optional (absent: off); a bad value is an InputError naming its file and line.
sim::Degradation read_degradation(const ConfigNode& node);

// read_sigma, shot_scale, blur_sigma_px of `node` (absent: 0) into options->noise, and its
// `degradation` map, when present, into options->degradation.
void read_sensor_effects(const ConfigNode& node, sim::RenderOptions* options);

// The run's render cache (ctx.render_cache) for renders of this scene and design file; none (and no
// file read) when the run has none.
sim::RenderCacheUse render_cache_use(const StageContext& ctx,
                                     const std::filesystem::path& scene_file,
                                     const sim::Scene& scene,
                                     const std::filesystem::path& design_file);

// The render stage's params but its rig (render.cpp): scene, trajectory and step_m,
// samples_per_axis, bits, noise, exposure, range; the seed and the threads are ctx's.
struct RenderParams {
  std::filesystem::path scene_file;
  sim::Scene scene;
  sim::TrajectorySpec trajectory;
  sim::RenderOptions options;
};
RenderParams read_render_params(const ConfigNode& params, const StageContext& ctx);

}  // namespace omni3d::stages
