// omni3d export-pov SCENE.yaml --design DESIGN.yaml [--trajectory T.yaml] [--frame N] [--sensor S]
//                   --out DIR
// Writes, per frame and sensor, a self-contained POV-Ray 3.7 scene NNNNNN_<sensor>.pov and a
// NNNNNN_<sensor>.ini that renders it (linear EXR, POV-Ray's own anti-aliasing), plus the image
// maps of the procedural textures, all in one folder (POV-Ray reads only its own folder):
//   cd DIR && povray 000000_low.ini
// This file parses and checks the flags (the output first: io/output_path.h); the command itself
// is pipelines::run_export_pov_command (pipelines/export_pov.h).
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "flag_checks.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/export_pov.h"
#include "scene_flags.h"

namespace omni3d::apps {

void add_export_pov_command(CLI::App& app) {
  struct Flags {
    SceneFlags scene;
    std::string out;
    sim::PovExportOptions options;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = app.add_subcommand(
      "export-pov", "Export the scene as each sensor sees it to POV-Ray 3.7 (.pov + .ini)");
  flags->scene.add_to(cmd);
  cmd->add_option("--out", flags->out, "output folder (replaced as a whole)")->required();
  cmd->add_option("--samples", flags->options.samples_per_axis,
                  "anti-aliasing depth n (n x n rays per pixel) written to the .ini files")
      ->check(CLI::Range(1, 9))
      ->capture_default_str();
  cmd->add_option("--texels-per-metre", flags->options.texels_per_metre,
                  "resolution of the image maps of procedural textures")
      ->check(FinitePositive & CLI::Range(1.0, limits::kMaxTexelsPerMetre))
      ->capture_default_str();
  cmd->add_option("--exposure", flags->options.exposure, "image value = exposure * radiance")
      ->check(FinitePositive)
      ->capture_default_str();
  cmd->callback([flags]() {
    check_output_folder(flags->out, "--out");
    check_outputs_against_inputs({{"--out", flags->out}}, flags->scene.inputs());
    pipelines::run_export_pov_command({flags->scene.selection(), flags->options, flags->out},
                                      std::cout);
  });
}

}  // namespace omni3d::apps
