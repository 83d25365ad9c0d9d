// omni3d epipolar: draws the epipolar curves of chosen pixels on both images (paper Fig 14).
// Pixels of the low image get a red cross there and a green curve on the high image, and the
// other way round for --pixels-high.
// This file parses and checks the flags (the output first: io/output_path.h); the command itself
// is pipelines::run_epipolar_command (pipelines/epipolar.h: the rig and images read, the curves
// drawn, the PNGs written).
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "flag_checks.h"
#include "omni3d/io/error.h"
#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/epipolar.h"

namespace omni3d::apps {
namespace {

struct EpipolarArgs {
  std::string stereo_calib, low, high, out;
  std::vector<std::string> pixels_low, pixels_high;
  int thickness = 1;
};

void run(const EpipolarArgs& args) {
  check_output_folder(args.out, "--out");
  check_outputs_against_inputs(
      {{"--out", args.out}},
      {{"--stereo-calib", args.stereo_calib}, {"--low", args.low}, {"--high", args.high}});
  pipelines::EpipolarCommandOptions o{args.stereo_calib, args.low, args.high, {}, {},
                                      args.thickness,    args.out};
  for (const std::string& text : args.pixels_low) {
    o.pixels_low.push_back(parse_pixel_flag(text, "--pixels"));
  }
  for (const std::string& text : args.pixels_high) {
    o.pixels_high.push_back(parse_pixel_flag(text, "--pixels-high"));
  }
  pipelines::run_epipolar_command(o);
}

}  // namespace

void add_epipolar_command(CLI::App& app) {
  auto args = std::make_shared<EpipolarArgs>();
  CLI::App* cmd = app.add_subcommand(
      "epipolar", "Draw the epipolar curves of chosen pixels on both images (paper Fig 14)");
  cmd->add_option("--stereo-calib", args->stereo_calib,
                  "STEREO_CALIB.yaml (omni3d stereo-calibrate)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--low", args->low, "image of the low sensor")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--high", args->high, "image of the high sensor")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--pixels", args->pixels_low, "pixels u,v of the low image")->required();
  cmd->add_option("--pixels-high", args->pixels_high, "pixels u,v of the high image");
  cmd->add_option("--thickness", args->thickness, "line thickness, pixels")
      ->check(CLI::Range(1, 20));
  cmd->add_option("--out", args->out, "output folder: epipolar_low.png, epipolar_high.png")
      ->required();
  cmd->callback([args] { run(*args); });
}

}  // namespace omni3d::apps
