// omni3d render SCENE.yaml --design DESIGN.yaml [--trajectory T.yaml] --out DIR: renders a sequence
// with its ground truth (sim/README.md describes the folder).
// This file parses and checks the flags (the output first: io/output_path.h); the command itself
// is pipelines::run_render_command (pipelines/render.h: the files loaded, the sequence rendered,
// its stereo_calib.yaml written).
#include <memory>
#include <string>

#include "commands.h"
#include "flag_checks.h"
#include "omni3d/io/enum_names.h"
#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/render.h"
#include "scene_flags.h"

namespace omni3d::apps {

namespace {

struct RenderFlags {
  std::string scene, design, trajectory, out;
  int threads = 0;
  int samples = 4;
  std::string bits = "16";
  double read_noise = 0.0, shot_noise = 0.0, blur = 0.0, frame_gain_change = 0.0;
  std::uint64_t seed = 1;
  bool range = false;
  bool quiet = false;
};

void run_render(const RenderFlags& flags) {
  check_output_folder(flags.out, "--out");
  check_outputs_against_inputs({{"--out", flags.out}},
                               scene_inputs(flags.scene, flags.design, flags.trajectory));
  pipelines::RenderCommandOptions o{flags.scene, flags.design, flags.trajectory, {}, flags.out};
  sim::RenderOptions& options = o.render;
  options.threads = flags.threads;
  options.samples_per_axis = flags.samples;
  options.bits = image_bits_names().parse(flags.bits, "bits");
  options.noise.read_sigma = flags.read_noise;
  options.noise.shot_scale = flags.shot_noise;
  options.noise.blur_sigma_px = flags.blur;
  options.degradation.frame_gain_change = flags.frame_gain_change;
  options.seed = flags.seed;
  options.write_range = flags.range;
  options.progress = !flags.quiet;
  pipelines::run_render_command(o);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto flags = std::make_shared<RenderFlags>();
  CLI::App* cmd =
      app.add_subcommand("render", "Render a scene seen by a sensor design, with ground truth");
  cmd->add_option("scene", flags->scene, "scene YAML")->required()->check(CLI::ExistingFile);
  cmd->add_option("--design", flags->design, "sensor design YAML (designs/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--trajectory", flags->trajectory,
                  "trajectory YAML (default: one frame at the "
                  "world origin)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", flags->out, "output folder (replaced as a whole)")->required();
  add_threads_option(cmd, "--threads", &flags->threads,
                     "threads (0: all cores; same bytes for any)");
  cmd->add_option("--spp-axis", flags->samples, "n: n x n samples per pixel")
      ->check(CLI::Range(1, limits::kMaxSamplesPerAxis));
  cmd->add_option("--bits", flags->bits, "8, 16 (PNG) or float (EXR)")
      ->check(CLI::IsMember(image_bits_names().names()));
  cmd->add_option("--read-noise", flags->read_noise, "Gaussian read noise std (image units)")
      ->check(FiniteNonNegative);
  cmd->add_option("--shot-noise", flags->shot_noise, "shot noise: variance = this * value")
      ->check(FiniteNonNegative);
  cmd->add_option("--blur", flags->blur, "Gaussian blur sigma, pixels (at most 50)")
      ->check(FiniteNonNegative & CLI::Range(0.0, limits::kMaxBlurSigmaPx));
  cmd->add_option("--frame-gain-change", flags->frame_gain_change,
                  "exposure change between frames: consecutive frames' gains differ by 1 + this")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--seed", flags->seed, "seed of noise and odometry")->check(FiniteNonNegative);
  cmd->add_flag("--range", flags->range, "also write range and 3D point EXRs");
  cmd->add_flag("--quiet", flags->quiet, "no progress line");
  cmd->callback([flags]() { run_render(*flags); });
}

}  // namespace omni3d::apps
