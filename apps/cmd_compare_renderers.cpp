// omni3d compare-renderers SCENE.yaml --design DESIGN.yaml [--trajectory T.yaml] [--frame N]
//                          [--sensor S] [--samples N] --out DIR
// Renders the same scene, sensor and frame with omni3d and with POV-Ray at matched
// anti-aliasing; prints PSNR in the mirror disc, the board-corner agreement and both times;
// writes DIR/agreement.json, the two renders and their difference.
#include <iostream>

#include "commands.h"
#include "flag_checks.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/enum_names.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/output_path.h"
#include "omni3d/sim/renderer_agreement.h"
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
    const auto loaded = flags->scene.load();
    check_disk_space(
        flags->out,
        sim::agreement_disk_bytes(loaded->scene, loaded->sensors,
                                  loaded->frames[loaded->frame_indices.front()], flags->options));
    StagingDir out(flags->out);
    nlohmann::json result = nlohmann::json::object();
    for (int frame : loaded->frame_indices) {
      for (const sim::DesignSensor* sensor : loaded->sensors) {
        const sim::AgreementReport report =
            sim::compare_renderers(loaded->scene, loaded->design, *sensor, loaded->frames[frame],
                                   out.path(), flags->options);
        std::cout << "frame " << frame << " " << report.brief() << "\n";
        result[std::to_string(frame)][sensor->name] = report.to_json();
      }
    }
    write_json_atomic(out.path() / "agreement.json", result);
    out.commit();
  });
}

}  // namespace omni3d::apps
