// omni3d calibrate: automatic calibration of one omnidirectional sensor (paper section 3.2).
//   omni3d calibrate --images PATH... --board COLSxROWS --square METRES --out CALIB.yaml
//                    [--opencv-out F] [--kalibr-out F] [--corners-out F] [--fix NAME...]
//                    [--free k5] [--radial-terms auto|all]
//   omni3d calibrate --corners FILE --board COLSxROWS --square METRES --out CALIB.yaml
//   ... [--report DIR]   the calibration report (pipelines/calibration_reports.h): residuals,
//                        coverage, std devs
//   omni3d calibrate --sequence SEQ [--sensor low|high] ...   (a rendered or captured sequence)
//   omni3d calibrate --live --device DEV [--views-out DIR] [--target-xi-std X --target-gamma-std G]
//                    [--max-views N] [--size WxH --fps N --format F --frames N | --duration S] ...
//     views of one V4L2 camera (pipelines/calibrate_live.h), saved as a sequence and calibrated
//     from it
// A folder given to --images stands for its image files in name order: every format that
// read_image reads (is_image_file_name).
// This file parses and checks the flags (the outputs first: io/output_path.h); the command itself
// is pipelines::run_calibrate_command (pipelines/calibrate.h: the corners, the solve, the files),
// and --live's views folder pipelines::LiveViews (pipelines/calibrate_live.h).
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "calibrate_physical.h"
#include "capture_flags.h"
#include "commands.h"
#include "flag_checks.h"
#include "omni3d/board/board_detect.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/io/error.h"
#include "omni3d/io/frame_source.h"
#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/calibrate.h"
#include "omni3d/pipelines/calibrate_live.h"

namespace omni3d::apps {
namespace {

struct CalibrateArgs {
  std::vector<std::string> images;
  std::string sequence, sensor = "low";
  std::string corners, board, out, opencv_out, kalibr_out, corners_out, principal_point;
  std::vector<std::string> fix, free;
  std::string radial_terms = "auto";
  double square_m = 0.0;
  double huber_px = 0.0;
  bool no_mirror = false;
  bool verbose = false, quiet = false;
  int threads = 1;
  bool live = false, realtime = false;
  pipelines::LiveCalibrationOptions live_options;
  StreamFlags stream;
  std::string views_out;
  std::string report;
  PhysicalFlags physical;
};

// An intrinsic's name given to --fix or --free (FlagError naming the flag for another name).
const std::string& intrinsic(const std::string& name, const std::string& flag) {
  if (const std::string why = unknown_intrinsic_reason(name); !why.empty()) {
    throw FlagError(flag, why);
  }
  return name;
}

// Every output is checked before any work: a bad --opencv-out must not cost a calibration, nor
// leave CALIB.yaml written without it; none may be, hold or lie inside an input.
void check_outputs(const CalibrateArgs& args) {
  FlagPaths outputs = {{"--out", args.out}};
  if (!args.opencv_out.empty()) outputs.emplace_back("--opencv-out", args.opencv_out);
  if (!args.kalibr_out.empty()) outputs.emplace_back("--kalibr-out", args.kalibr_out);
  if (!args.corners_out.empty()) outputs.emplace_back("--corners-out", args.corners_out);
  for (const auto& [flag, path] : outputs) check_output_file(path, flag);
  if (!args.report.empty()) {
    check_output_folder(args.report, "--report");
    outputs.emplace_back("--report", args.report);
  }
  check_distinct_outputs(outputs);
  outputs.emplace_back("--views-out", args.views_out);
  FlagPaths inputs = {{"--corners", args.corners},
                      {"--sequence", args.sequence},
                      {"--device", args.live_options.capture.low_device}};
  for (const std::string& image : args.images) inputs.emplace_back("--images", image);
  check_outputs_against_inputs(outputs, inputs);
}

void run(const CalibrateArgs& args);

// --model physical and its flags, before any work (the unified model's outputs are refused).
void check_model_flags(const CalibrateArgs& args) {
  check_physical_flags(
      args.physical, args.no_mirror,
      !args.report.empty() || !args.opencv_out.empty() || !args.kalibr_out.empty());
}

void check_live_flags(const CalibrateArgs& args) {
  if (args.live && args.live_options.capture.low_device.empty()) {
    throw FlagError("--live", "needs --device DEV");
  }
  if (args.live && (!args.images.empty() || !args.corners.empty() || !args.sequence.empty())) {
    throw FlagError("--live", "give --live or --images/--sequence/--corners");
  }
  if (args.realtime && (args.sequence.empty() || !args.images.empty() || !args.corners.empty())) {
    throw FlagError("--realtime", "replays a --sequence only");
  }
}

// The views are kept as they come and saved (in --views-out, else a temporary folder), then
// calibrated as `--sequence` would calibrate them.
void run_live(CalibrateArgs args) {
  check_live_flags(args);
  check_outputs(args);
  check_model_flags(args);
  const BoardSpec board = parse_board_size(args.board, args.square_m, "--board");
  if (const std::string why = undetectable_board_reason(board); !why.empty()) {
    throw FlagError("--board", why);
  }
  pipelines::LiveViews views(args.views_out);
  args.live_options.mirror_reflection = !args.no_mirror;
  if (!args.realtime) apply_stream_flags(args.stream, &args.live_options.capture);
  {
    const std::unique_ptr<FrameSource> source = pipelines::open_live_calibration_source(
        args.realtime ? args.sequence : "", args.live_options.capture, stop_on_signals());
    views.collect(*source, args.sensor == "high" ? 1 : 0, args.live_options, board,
                  stop_on_signals());
  }
  args.live = args.realtime = false;
  args.sequence = views.path().string();
  args.views_out.clear();  // now the input
  args.sensor = "low";
  run(args);
  views.remove();
}

// The flags as the pipeline's options (pipelines/calibrate.h), after the checks of the outputs
// and of the flags' combinations.
void run(const CalibrateArgs& args) {
  check_outputs(args);
  check_model_flags(args);
  pipelines::CalibrateCommandOptions o;
  if (!args.principal_point.empty()) {
    o.principal_point = parse_pixel_flag(args.principal_point, "--principal-point");
  }
  o.board = parse_board_size(args.board, args.square_m, "--board");
  if (!args.images.empty()) {
    if (const std::string why = undetectable_board_reason(o.board); !why.empty()) {
      throw FlagError("--board", why);
    }
  }
  for (const std::string& name : args.free) o.calibration.unfix(intrinsic(name, "--free"));
  for (const std::string& name : args.fix) o.calibration.fix(intrinsic(name, "--fix"));
  o.calibration.select_radial_terms = args.radial_terms == "auto";
  o.calibration.huber_px = args.huber_px;
  // --threads is the detection's: Ceres' per-thread sums would make the solve's bytes depend on
  // the thread count (and vary from run to run on 2), so the solves (CalibrationOptions and
  // PhysicalCalibrationOptions) keep their one thread.
  o.source = {args.images, args.sequence, args.sensor == "high" ? 1 : 0, args.corners};
  o.board_text = args.board;
  o.mirror_reflection = !args.no_mirror;
  o.threads = args.threads;
  o.progress = !args.quiet;
  o.verbose = args.verbose;
  o.out = args.out;
  o.opencv_out = args.opencv_out;
  o.kalibr_out = args.kalibr_out;
  o.corners_out = args.corners_out;
  o.report = args.report;
  if (args.physical.physical()) o.physical = physical_options(args.physical);
  pipelines::run_calibrate_command(o);
}

void add_live_flags(CLI::App* cmd, CalibrateArgs& args) {
  CLI::Option* live = cmd->add_flag(
      "--live", args.live,
      "views of one V4L2 camera (--device), kept when they add coverage or a new board "
      "orientation, until the std devs of xi and gamma are under their targets or a signal");
  std::vector<CLI::Option*> live_only =
      add_stream_flags(cmd, &args.live_options.capture, &args.stream, /*stereo=*/false);
  live_only.push_back(cmd->add_option("--device", args.live_options.capture.low_device,
                                      "--live: the camera's device"));
  cmd->add_option("--views-out", args.views_out,
                  "--live, --realtime: save the kept views here (a sequence folder)");
  cmd->add_option("--target-xi-std", args.live_options.target_xi_std,
                  "--live, --realtime: stop when xi's std dev is under this")
      ->check(FinitePositive);
  cmd->add_option("--target-gamma-std", args.live_options.target_gamma_std,
                  "--live, --realtime: ... and gamma's (px) under this")
      ->check(FinitePositive);
  cmd->add_option("--max-views", args.live_options.max_views,
                  "--live, --realtime: stop after keeping N views")
      ->check(FinitePositive);
  for (CLI::Option* option : live_only) option->needs(live);
  cmd->add_flag("--realtime", args.realtime,
                "with --sequence: replay it at its recorded rate through --live's view "
                "selection (frames the detector is too slow for are dropped)")
      ->excludes(live);
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd =
      app.add_subcommand("calibrate", "calibrate one omnidirectional sensor from board images");
  cmd->add_option("--images", args->images, "images (or folders of images) of the board");
  cmd->add_option("--sequence", args->sequence,
                  "a sequence folder (io/SEQUENCE.md): a render or a capture");
  cmd->add_option("--sensor", args->sensor, "the sequence's sensor: low (cam0) or high (cam1)")
      ->check(CLI::IsMember({"low", "high"}));
  cmd->add_option("--corners", args->corners,
                  "detected corners (YAML, see calib_files.h) instead of images");
  cmd->add_option("--board", args->board, "inner corners COLSxROWS, e.g. 9x6")->required();
  cmd->add_option("--square", args->square_m, "side of a square, metres")
      ->required()
      ->check(FinitePositive);
  cmd->add_option("--out", args->out, "calibration YAML to write")->required();
  cmd->add_option("--opencv-out", args->opencv_out, "also write a cv::omnidir FileStorage YAML");
  cmd->add_option("--kalibr-out", args->kalibr_out, "also write a Kalibr omni-radtan camchain");
  cmd->add_option("--corners-out", args->corners_out, "write the detected corners");
  cmd->add_option("--report", args->report,
                  "write the calibration report in this folder (report.html: residuals per view, "
                  "coverage of the disc, every parameter with its std and correlations)");
  cmd->add_option("--fix", args->fix,
                  "hold parameters fixed: xi k1 k2 k3 k4 k5 skew gamma_u gamma_v u0 v0")
      ->delimiter(',');
  cmd->add_option("--free", args->free,
                  "let parameters held by default vary: k5 (the sixth-order radial term)")
      ->delimiter(',');
  cmd->add_option("--radial-terms", args->radial_terms,
                  "auto: the Bayesian information criterion chooses how many of k1, k2 (k5 if "
                  "freed) the views support, the others held at 0; all: estimate every free one")
      ->check(CLI::IsMember({"auto", "all"}));
  cmd->add_option("--huber", args->huber_px, "Huber loss scale in pixels (0: least squares)")
      ->check(FiniteNonNegative);
  cmd->add_option("--principal-point", args->principal_point,
                  "guess 'u,v' (default: mirror circle)");
  cmd->add_flag("--no-mirror", args->no_mirror,
                "the images are not seen through a mirror (fisheye)");
  add_threads_option(cmd, "--threads", &args->threads,
                     "threads for detection (the solve keeps one: same bytes on any count)");
  cmd->add_flag("--verbose", args->verbose, "print every parameter with its std and every view");
  cmd->add_flag("--quiet", args->quiet, "no progress line (shown only when stderr is a terminal)");
  add_live_flags(cmd, *args);
  add_physical_flags(cmd, &args->physical);
  cmd->callback([args] {
    if (args->live || args->realtime) return run_live(*args);
    const pipelines::LiveCalibrationOptions& o = args->live_options;
    if (!args->views_out.empty() || o.target_xi_std > 0 || o.target_gamma_std > 0 ||
        o.max_views > 0) {
      throw FlagError("--views-out/--target-*-std/--max-views", "only with --live or --realtime");
    }
    run(*args);
  });
}

}  // namespace omni3d::apps
