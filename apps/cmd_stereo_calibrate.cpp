// omni3d stereo-calibrate: the relative pose of the two sensors of a rig from pairs of images of
// a board (paper section 3.3), written as a stereo calibration file
// (pipelines/stereo_calib_file.h).
//
//   omni3d stereo-calibrate --low a_low.png b_low.png --high a_high.png b_high.png
//       --board 9x6 --square 0.04 [--calib-low L.yaml --calib-high H.yaml] --out STEREO_CALIB.yaml
//       [--min-pairs 2] [--no-mirror]
//   omni3d stereo-calibrate --sequence SEQ ...   (the pairs of a rendered or captured sequence)
//   omni3d stereo-calibrate --sequence SEQ --realtime ...   (replayed at its recorded rate)
//   ... [--report DIR]   the calibration report (pipelines/calibration_reports.h): per sensor and
//                        for the rig
//
// --realtime: the pairs come at their recorded times (io/frame_source.h's RealtimePacer) and each
// is detected as it comes; a pair that comes while the detector is still busy with an earlier
// one is dropped, as a live stereo calibration would drop it (counted on stdout). The pairs it
// detected are then calibrated as without --realtime. SIGINT or SIGTERM ends the replay (at once,
// also while it waits for a pair's time) and the pairs detected until then are calibrated.
//
// Each pair: the board is detected in both images (omni3d_board); pairs where either detection
// fails are left out, with the reason on stderr; a board with cols + rows even (8x6, 9x7) may be
// numbered from opposite ends in the two images: the order that makes the pair's relative pose
// agree with the other pairs (or with --stereo-calib-prior's) is taken (board_order.h); fewer than
// --min-pairs usable pairs is an error (one pair fits the pose exactly, with nothing to check).
// Without
// --calib-*, each sensor is first calibrated from its own images (omni3d_calib, principal point
// guessed at the mirror's border circle, else at the image centre; --no-mirror: wide-angle lenses,
// raw images not mirrored, the image centre). Then calibrate_stereo: closed form (eqs 8-9) and
// joint refinement with standard deviations, of the intrinsics too for a sensor calibrated here
// (set_joint_refinement; its skew and tangential terms held at 0 when the information criterion
// says the pairs do not show them; the boards found in one image of a pair only refine that
// sensor's intrinsics too, single_sensor_views). A rig that no real rig is
// (implausible_stereo_calibration: pairs in the wrong order) or whose high sensor is below the low
// one (swapped_sensors_reason:
// --low and
// --high swapped) is refused, exit 3, nothing written. The detection and the estimation are the
// pipelines layer's (pipelines/stereo_calibrate.h); this file parses the flags, checks the paths
// and calls pipelines::run_stereo_calibrate_command, which reads the calibration files, detects
// and calibrates, and writes STEREO_CALIB.yaml and the report.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "capture_flags.h"
#include "commands.h"
#include "flag_checks.h"
#include "omni3d/board/board.h"
#include "omni3d/board/board_detect.h"
#include "omni3d/io/error.h"
#include "omni3d/io/frame_source.h"
#include "omni3d/io/output_path.h"
#include "omni3d/io/sequence.h"
#include "omni3d/pipelines/stereo_calibrate.h"

namespace omni3d::apps {
namespace {

struct StereoCalibrateArgs {
  std::vector<std::string> low, high;
  std::string board, calib_low, calib_high, stereo_calib_prior, out, sequence;
  double square = 0.0;
  bool refine_intrinsics = false, quiet = false;
  double huber_px = 0.0;
  int min_pairs = 2;
  bool realtime = false;
  bool no_mirror = false;  // wide-angle lenses: no mirror reflection, no mirror circle
  std::string report;
};

// --out against every file and folder read.
void check_against_inputs(const StereoCalibrateArgs& args) {
  FlagPaths inputs = {{"--sequence", args.sequence},
                      {"--calib-low", args.calib_low},
                      {"--calib-high", args.calib_high},
                      {"--stereo-calib-prior", args.stereo_calib_prior}};
  for (const std::string& image : args.low) inputs.emplace_back("--low", image);
  for (const std::string& image : args.high) inputs.emplace_back("--high", image);
  FlagPaths outputs = {{"--out", args.out}};
  if (!args.report.empty()) outputs.emplace_back("--report", args.report);
  check_outputs_against_inputs(outputs, inputs);
}

// The pipeline's options from the flags.
pipelines::StereoCalibratePipelineOptions pipeline_options(const StereoCalibrateArgs& args) {
  pipelines::StereoCalibratePipelineOptions o;
  o.min_pairs = args.min_pairs;
  o.refine_intrinsics = args.refine_intrinsics;
  o.no_mirror = args.no_mirror;
  o.huber_px = args.huber_px;
  o.stereo_calib_prior = args.stereo_calib_prior;
  o.out = args.out;
  return o;
}

void run(StereoCalibrateArgs args) {
  check_output_file(args.out, "--out");
  if (!args.report.empty()) {
    check_output_folder(args.report, "--report");
    check_distinct_outputs({{"--out", args.out}, {"--report", args.report}});
  }
  check_against_inputs(args);
  std::optional<Sequence> sequence;
  if (!args.sequence.empty()) {
    if (!args.low.empty() || !args.high.empty()) {
      throw FlagError("--sequence", "give --sequence or --low/--high");
    }
    sequence = read_sequence(args.sequence);
    require_stereo_sequence(*sequence, args.sequence, "--sequence");
    if (!args.realtime) {
      for (const std::filesystem::path& p : sequence_images(*sequence, 0)) args.low.push_back(p);
      for (const std::filesystem::path& p : sequence_images(*sequence, 1)) args.high.push_back(p);
    }
  } else if (args.realtime) {
    throw FlagError("--realtime", "replays a --sequence only");
  }
  if (args.low.empty() && !args.realtime) {
    throw FlagError("--low", "give --low and --high images, or --sequence");
  }
  if (args.low.size() != args.high.size()) {
    throw FlagError("--high",
                    "needs as many images as --low (" + std::to_string(args.low.size()) + ")");
  }
  const BoardSpec board = parse_board_size(args.board, args.square, "--board");
  if (const std::string why = undetectable_board_reason(board); !why.empty()) {
    throw FlagError("--board", why);
  }
  pipelines::StereoCalibrateCommandOptions o;
  o.low = args.low;
  o.high = args.high;
  o.sequence = std::move(sequence);
  o.realtime = args.realtime;
  o.board = board;
  o.calib_low = args.calib_low;
  o.calib_high = args.calib_high;
  o.quiet = args.quiet;
  o.calibration = pipeline_options(args);
  o.report = args.report;
  pipelines::run_stereo_calibrate_command(std::move(o), stop_on_signals());
}

}  // namespace

void add_stereo_calibrate_command(CLI::App& app) {
  auto args = std::make_shared<StereoCalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "stereo-calibrate",
      "Relative pose of the two sensors from pairs of board images (STEREO_CALIB.yaml)");
  cmd->add_option("--low", args->low, "images of the low sensor")->check(CLI::ExistingFile);
  cmd->add_option("--high", args->high, "images of the high sensor, same order")
      ->check(CLI::ExistingFile);
  cmd->add_option("--sequence", args->sequence,
                  "a stereo sequence folder (io/SEQUENCE.md) instead of --low/--high");
  cmd->add_flag("--realtime", args->realtime,
                "with --sequence: replay it at its recorded rate, detecting each pair as it comes "
                "(pairs that come while the detector is busy are dropped)");
  cmd->add_option("--board", args->board, "inner corners COLSxROWS, e.g. 9x6")->required();
  cmd->add_option("--square", args->square, "square side, metres")
      ->required()
      ->check(FinitePositive);
  cmd->add_option("--calib-low", args->calib_low, "calibration of the low sensor (YAML)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--calib-high", args->calib_high, "calibration of the high sensor (YAML)")
      ->check(CLI::ExistingFile);
  cmd->add_option(
         "--stereo-calib-prior", args->stereo_calib_prior,
         "STEREO_CALIB.yaml whose high_from_low decides the corner order of boards with cols + "
         "rows even (default: the pairs' agreement)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--min-pairs", args->min_pairs,
                  "fewest usable pairs (board found in both images) to accept, default 2")
      ->check(CLI::Range(1, 1000));
  cmd->add_flag("--no-mirror", args->no_mirror,
                "wide-angle (fisheye) lenses without a mirror: the raw images are not mirrored and "
                "the principal point guess is the image centre (as calibrate --no-mirror)");
  cmd->add_flag("--refine-intrinsics", args->refine_intrinsics,
                "also refine the intrinsics of a sensor given by --calib-low / --calib-high in the "
                "joint refinement (a sensor calibrated here is always refined jointly, holding "
                "what its calibration held: k5, and k1 / k2 when left out by the information "
                "criterion; skew and tangential terms held at 0 when the criterion prefers it)");
  cmd->add_option("--huber", args->huber_px, "Huber loss scale, pixels (0: least squares)")
      ->check(FiniteNonNegative);
  cmd->add_option("--out", args->out, "output STEREO_CALIB.yaml")->required();
  cmd->add_flag("--quiet", args->quiet, "no progress line (shown only when stderr is a terminal)");
  cmd->add_option("--report", args->report,
                  "write the calibration report in this folder (report.html: the pose and "
                  "baseline with their std, residuals per pair and sensor, epipolar curves)");
  cmd->callback([args] { run(*args); });
}

}  // namespace omni3d::apps
