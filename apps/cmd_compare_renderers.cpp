// omni3d compare-renderers SCENE.yaml --design DESIGN.yaml [--trajectory T.yaml] [--frame N]
//                          [--sensor S] [--samples N] --out DIR
// Renders the same scene, sensor and frame with omni3d and with POV-Ray at matched
// anti-aliasing; prints PSNR in the mirror disc, the board-corner agreement and both times;
// writes DIR/agreement.json, the two renders and their difference.
// This file parses and checks the flags (the output first: io/output_path.h); the command itself
// is pipelines::run_compare_renderers_command (pipelines/compare_renderers.h).
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "flag_checks.h"
#include "omni3d/io/enum_names.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/compare_renderers.h"
#include "scene_flags.h"

namespace omni3d::apps {

void add_compare_renderers_command(CLI::App& app) {
  struct Flags {
    SceneFlags scene;
    std::string out;
    sim::AgreementOptions options;
    std::string sampling = "grid";
  };
  auto flags = std::make_shared<Flags>();
  flags->scene.frame = 0;
  CLI::App* cmd = app.add_subcommand(
      "compare-renderers", "Render with omni3d and POV-Ray; report PSNR, corner agreement, times");
  flags->scene.add_to(cmd);
  cmd->add_option("--out", flags->out, "output folder (replaced as a whole)")->required();
  cmd->add_option("--samples", flags->options.samples_per_axis,
                  "n: n x n stratified rays per pixel in both renderers")
      ->check(CLI::Range(1, 9))
      ->capture_default_str();
  add_threads_option(cmd, "--threads", &flags->options.threads, "omni3d threads (0: all cores)")
      ->capture_default_str();
  add_threads_option(cmd, "--povray-threads", &flags->options.povray.threads, "POV-Ray threads")
      ->check(FinitePositive)
      ->capture_default_str();
  cmd->add_option("--sampling", flags->sampling,
                  "omni3d's sample placement: grid (POV-Ray's rays exactly) or multi-jittered")
      ->check(CLI::IsMember(sim::pixel_sampling_names().names()))
      ->capture_default_str();
  cmd->add_option("--texels-per-metre", flags->options.pov_export.texels_per_metre,
                  "resolution of the POV-Ray image maps of procedural textures")
      ->check(FinitePositive & CLI::Range(1.0, limits::kMaxTexelsPerMetre))
      ->capture_default_str();
  cmd->add_option("--povray", flags->options.povray.executable,
                  "POV-Ray executable (default: $OMNI3D_POVRAY, else povray on the PATH)");
  cmd->callback([flags]() {
    flags->options.sampling = sim::pixel_sampling_names().parse(flags->sampling, "sampling");
    check_output_folder(flags->out, "--out");
    check_outputs_against_inputs({{"--out", flags->out}}, flags->scene.inputs());
    pipelines::run_compare_renderers_command({flags->scene.selection(), flags->options, flags->out},
                                             std::cout);
  });
}

}  // namespace omni3d::apps
