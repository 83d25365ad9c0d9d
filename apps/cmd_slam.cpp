// omni3d slam: the stereo SLAM of paper section 4 on a sequence folder (renders and captures
// alike, io/sequence.h).
//
//   omni3d slam SEQUENCE [--stereo-calib STEREO_CALIB.yaml] [--calib-low F --calib-high F]
//       --out DIR
//       [--features sift|orb|akaze] [--max-features N] [--init absolute_pose|essential]
//       [--noncentral] [--window N] [--keyframe-tracked-ratio R] [--no-global-ba] [--max-frames N]
//       [--realtime] [--no-mirror] [--no-loop-closure] [--save-map MAP | --map MAP --localise]
//   omni3d slam --live --low DEV --high DEV [--record SEQ] --stereo-calib STEREO_CALIB.yaml
//       --out DIR
//       [--size WxH --fps N --format F --frames N | --duration S --max-skew MS] ...
//
// --realtime replays the sequence at its recorded rate (data.csv's times, io/frame_source.h): a
// frame that the tracker is too slow for is overtaken by the next one and dropped, as a live
// tracker would; the late frames are counted in summary.json ("realtime") and on stdout. SIGINT
// or SIGTERM ends the replay (at once, also while it waits for a frame's time); the outputs of
// the frames tracked are written.
// --live tracks the pairs of two V4L2 cameras as they come (capture/live_source.h): the newest
// pair each time the tracker is ready, the others dropped and counted ("live"); --record writes
// every pair into a sequence folder as `omni3d capture` does. SIGINT or SIGTERM, --frames or
// --duration end it; the outputs are written as for a sequence.
//
// Writes DIR/trajectory.tum (world_from_low, world = the first low sensor frame), DIR/map.ply,
// DIR/frames.csv (features, matches, inliers, keyframe, state), DIR/summary.json (the same bytes
// from run to run), DIR/timing.json (the times measured, which are not); a progress line on
// stderr when it is a terminal (io/progress.h; --quiet: none). Lost tracking is re-initialised and
// said so; the run goes on. Loop closure is on unless --no-loop-closure. --save-map writes the
// map (pipelines/slam_map_file.h); --map MAP --localise tracks against that fixed map instead of
// mapping. A run that gave a pose to fewer than kMinTrackedShare of its frames (none, at worst) is
// a failed estimation: its outputs are written, then exit 3 with the reason.
// This file parses and checks the flags (the outputs first: io/output_path.h); the command itself
// is pipelines::run_slam_command (pipelines/slam.h: the rig, the odometry and the map read, the
// source opened, the run and its outputs).
#include <unistd.h>

#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "capture_flags.h"
#include "commands.h"
#include "flag_checks.h"
#include "omni3d/io/error.h"
#include "omni3d/io/frame_source.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/slam.h"

namespace omni3d::apps {
namespace {

struct SlamArgs {
  std::string sequence, stereo_calib, calib_low, calib_high, out;
  std::string features = "sift", init = "absolute_pose";
  int max_features = 2000, window = 5, max_frames = 0;
  int threads = 0;  // --threads: 0 all cores, 1 everything in turn on one thread
  double keyframe_tracked_ratio = SlamOptions{}.keyframe_tracked_ratio;
  bool noncentral = false, sift_upsample = false, opencv_sift = false, no_global_ba = false;
  bool realtime = false, quiet = false;
  bool live = false;
  bool no_mirror = false;  // wide-angle lenses: no mirror circle for the features' mask
  std::string odometry;    // --odometry, else SEQUENCE/odometry.tum when there
  bool no_odometry = false;
  // --odometry-*-sigma flags; < 0: not given (the file's header, else OdometryNoise's defaults)
  double distance_sigma = -1, heading_sigma_per_m = -1, heading_sigma_per_rad = -1,
         out_of_plane_sigma = -1;
  capture::CaptureOptions capture;  // --live: devices, stream, limits
  StreamFlags stream;
  std::string record;
  bool loop_closure = true, localise = false;
  std::string save_map, map;
};

void check_source_flags(const SlamArgs& args) {
  if (args.live && (args.capture.low_device.empty() || args.capture.high_device.empty())) {
    throw FlagError("--live", "needs --low DEV and --high DEV");
  }
  if (!args.live && args.sequence.empty()) {
    throw FlagError("SEQUENCE", "give a sequence folder, or --live");
  }
  if (!args.record.empty()) {
    check_distinct_outputs({{"--out", args.out}, {"--record", args.record}});
  }
}

void run(const SlamArgs& args) {
  check_source_flags(args);
  check_output_folder(args.out, "--out");
  if (!args.save_map.empty()) {
    check_output_folder(args.save_map, "--save-map");
    check_distinct_outputs({{"--out", args.out}, {"--save-map", args.save_map}});
  }
  if (!args.record.empty()) check_output_folder(args.record, "--record");
  check_outputs_against_inputs(
      {{"--out", args.out}, {"--record", args.record}, {"--save-map", args.save_map}},
      {{"SEQUENCE", args.sequence},
       {"--map", args.map},
       {"--stereo-calib", args.stereo_calib},
       {"--odometry", args.odometry},
       {"--calib-low", args.calib_low},
       {"--calib-high", args.calib_high},
       {"--low", args.capture.low_device},
       {"--high", args.capture.high_device}});
  pipelines::SlamCommandOptions o;
  SequenceSlamOptions& options = o.slam;
  try {
    options.features.type = feature_type_from_string(args.features);
    options.slam.initialisation = motion_initialisation_from_string(args.init);
  } catch (const std::invalid_argument& e) {
    throw FlagError("--features/--init", e.what());
  }
  options.features.max_features = args.max_features;
  options.features.sift_upsample = args.sift_upsample;
  options.features.opencv_sift = args.opencv_sift;
  options.slam.absolute.noncentral = args.noncentral;
  options.slam.local_window = args.window;
  options.slam.keyframe_tracked_ratio = args.keyframe_tracked_ratio;
  options.global_bundle_adjustment = !args.no_global_ba;
  options.no_mirror = args.no_mirror;
  options.slam.loop_closure = args.loop_closure;
  options.keep_keyframe_features = !args.save_map.empty();
  options.prepare_threads = resolved_thread_count(args.threads, "--threads");
  options.pipelined = options.prepare_threads > 1;
  o.source = {args.sequence, args.max_frames, args.realtime, args.live, args.capture, args.record};
  if (args.live) apply_stream_flags(args.stream, &o.source.capture);
  o.stereo_calib = args.stereo_calib;
  o.calib_low = args.calib_low;
  o.calib_high = args.calib_high;
  o.odometry = args.odometry;
  o.no_odometry = args.no_odometry;
  o.distance_sigma_per_m = args.distance_sigma;
  o.heading_sigma_per_m = args.heading_sigma_per_m;
  o.heading_sigma_per_rad = args.heading_sigma_per_rad;
  o.out_of_plane_sigma_per_m = args.out_of_plane_sigma;
  o.map = args.map;
  o.outputs = {args.out, args.save_map, args.features, !args.map.empty(), args.quiet};
  pipelines::run_slam_command(std::move(o), stop_on_signals(), std::cout);  // live starts there
}

}  // namespace

void add_slam_command(CLI::App& app) {
  auto args = std::make_shared<SlamArgs>();
  CLI::App* cmd = app.add_subcommand("slam", "stereo SLAM on a sequence folder (paper section 4)");
  CLI::Option* sequence = cmd->add_option("sequence", args->sequence, "sequence folder");
  cmd->add_option("--stereo-calib", args->stereo_calib,
                  "STEREO_CALIB.yaml: both calibrations and high_from_low (default: "
                  "SEQUENCE/stereo_calib.yaml, "
                  "which omni3d render writes)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--calib-low", args->calib_low,
                  "calibration of the low sensor (overrides STEREO_CALIB)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--calib-high", args->calib_high,
                  "calibration of the high sensor (overrides STEREO_CALIB)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output folder (replaced as a whole)")->required();
  cmd->add_option("--features", args->features, "sift (default), orb or akaze");
  cmd->add_option("--max-features", args->max_features, "features per image, default 2000")
      ->check(CLI::Range(8, 100000));
  cmd->add_flag("--sift-upsample", args->sift_upsample,
                "SIFT's first octave on the image doubled (OpenCV's choice; about 3x slower)");
  cmd->add_flag("--opencv-sift", args->opencv_sift,
                "OpenCV's cv::SIFT instead of omni3d's (the same features, slower)");
  cmd->add_option(
      "--init", args->init,
      "motion initialisation: absolute_pose (default, OpenGV) or essential (the paper)");
  cmd->add_flag("--noncentral", args->noncentral, "absolute pose from rays of both sensors (GP3P)");
  cmd->add_option("--window", args->window, "keyframes in the local BA, default 5")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--keyframe-tracked-ratio", args->keyframe_tracked_ratio,
                  "a frame tracking less than this share of its keyframe's landmarks becomes "
                  "one, default 0.5 (docs/slam.md: the façade's ATE against it)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--no-global-ba", args->no_global_ba, "skip the global BA at the end");
  cmd->add_flag("--no-mirror", args->no_mirror,
                "wide-angle lenses without a mirror: features in the whole image, or in the "
                "sequence's mask files (a render's: the lens's image circle)");
  CLI::Option* odometry =
      cmd->add_option("--odometry", args->odometry,
                      "wheel odometry, TUM (world_from_body; noise and body_from_low in its "
                      "header, docs/slam.md): the motion prior (default: SEQUENCE/odometry.tum)")
          ->check(CLI::ExistingFile);
  cmd->add_flag("--no-odometry", args->no_odometry, "vision alone, even with odometry.tum")
      ->excludes(odometry);
  const std::pair<const char*, double*> sigmas[] = {
      {"--odometry-distance-sigma", &args->distance_sigma},
      {"--odometry-heading-sigma-per-m", &args->heading_sigma_per_m},
      {"--odometry-heading-sigma-per-rad", &args->heading_sigma_per_rad},
      {"--odometry-out-of-plane-sigma", &args->out_of_plane_sigma}};
  for (const auto& [flag, value] : sigmas) {
    cmd->add_option(flag, *value,
                    "odometry noise per sqrt(m) or sqrt(rad) of a step (default: the file's "
                    "header, else 0.02, 0.01, 0.02, 0.01)")
        ->check(FiniteNonNegative);
  }
  cmd->add_flag("--loop-closure,!--no-loop-closure", args->loop_closure,
                "loop closure (place recognition, pose graph, global BA): on by default");
  CLI::Option* map =
      cmd->add_option("--map", args->map, "a map folder of --save-map to localise in (--localise)")
          ->check(CLI::ExistingDirectory);
  CLI::Option* localise = cmd->add_flag(
      "--localise", args->localise,
      "track against the fixed --map: no new landmarks, no map change, the map searched on "
      "every frame that loses track");
  map->needs(localise);
  localise->needs(map);
  cmd->add_option("--save-map", args->save_map,
                  "write the map (keyframes, landmarks, descriptors, rig) into this folder")
      ->excludes(map);
  cmd->add_flag("--quiet", args->quiet, "no progress line (shown only when stderr is a terminal)");
  cmd->add_option("--max-frames", args->max_frames, "first N frames only (0: all)")
      ->check(FiniteNonNegative);
  add_threads_option(cmd, "--threads", &args->threads,
                     "threads (0: all cores; 1: in turn on one; features of N frames at once "
                     "while one is tracked; same bytes for any)");
  CLI::Option* live =
      cmd->add_flag("--live", args->live,
                    "track two V4L2 cameras (--low, --high) as their frames come; frames the "
                    "tracker is too slow for are dropped and counted")
          ->excludes(sequence);
  cmd->add_flag("--realtime", args->realtime,
                "replay at the recorded rate (data.csv times); frames the tracker is too slow "
                "for are dropped, as live, and counted")
      ->excludes(live);
  std::vector<CLI::Option*> live_only = add_stream_flags(cmd, &args->capture, &args->stream);
  live_only.push_back(
      cmd->add_option("--low", args->capture.low_device, "--live: the low sensor's device"));
  live_only.push_back(
      cmd->add_option("--high", args->capture.high_device, "--live: the high sensor's device"));
  live_only.push_back(cmd->add_option("--record", args->record,
                                      "--live: record every pair into this sequence folder"));
  for (CLI::Option* option : live_only) option->needs(live);
  cmd->callback([args] { run(*args); });
}

}  // namespace omni3d::apps
