#include "render_options.h"

#include "omni3d/io/limits.h"
#include "omni3d/sim/render_cache.h"

namespace omni3d::stages {

sim::Degradation read_degradation(const ConfigNode& node) {
  sim::Degradation d;
  if (const auto defocus = node.find("defocus")) {
    if (const auto psf = defocus->find("psf")) {
      d.defocus.psf = sim::defocus_psf_names().parse(*psf);
    }
    d.defocus.centre_px = defocus->at("centre_px").as_double(0.0, 20.0);
    d.defocus.edge_px = defocus->get_or<double>("edge_px", d.defocus.centre_px);
  }
  if (const auto chromatic = node.find("chromatic")) {
    if (const auto v = chromatic->find("lateral_px"))
      d.chromatic.lateral_px = v->as_double(0.0, 10.0);
    if (const auto v = chromatic->find("axial_px")) d.chromatic.axial_px = v->as_double(0.0, 10.0);
  }
  if (const auto v = node.find("vignetting")) d.vignetting = v->as_double(0.0, 0.99);
  if (const auto v = node.find("gain")) d.gain = v->as_double(1e-3, 100.0);
  if (const auto v = node.find("frame_gain_change")) d.frame_gain_change = v->as_double(0.0, 10.0);
  if (const auto v = node.find("gamma")) d.gamma = v->as_double(0.1, 10.0);
  if (const auto v = node.find("quantize_bits")) d.quantize_bits = v->as_int(0, 16);
  if (const auto v = node.find("jpeg_quality")) d.jpeg_quality = v->as_int(0, 100);
  if (const auto motion = node.find("motion_blur")) {
    d.motion.exposure_s = motion->at("exposure_s").as_double(0.0, 10.0);
    if (const auto v = motion->find("samples")) d.motion.samples = v->as_int(2, 64);
  }
  if (const std::string reason = d.invalid_reason(); !reason.empty()) throw node.error(reason);
  return d;
}

void read_sensor_effects(const ConfigNode& node, sim::RenderOptions* options) {
  if (const auto v = node.find("read_sigma")) options->noise.read_sigma = v->as_double(0.0, 1.0);
  if (const auto v = node.find("shot_scale")) options->noise.shot_scale = v->as_double(0.0, 1.0);
  if (const auto v = node.find("blur_sigma_px")) {
    options->noise.blur_sigma_px = v->as_double(0.0, limits::kMaxBlurSigmaPx);
  }
  if (const auto v = node.find("degradation")) options->degradation = read_degradation(*v);
}

sim::RenderCacheUse render_cache_use(const StageContext& ctx,
                                     const std::filesystem::path& scene_file,
                                     const sim::Scene& scene,
                                     const std::filesystem::path& design_file) {
  if (ctx.render_cache == nullptr) return {};
  return {ctx.render_cache, sim::render_inputs_digest(scene_file, scene, design_file)};
}

}  // namespace omni3d::stages
