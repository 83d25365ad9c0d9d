// omni3d slam: the stereo SLAM of paper section 4 on a sequence folder (renders and captures
// alike, io/sequence.h).
//
//   omni3d slam SEQUENCE --rig RIG.yaml [--calib-low F --calib-high F] --out DIR
//       [--features sift|orb|akaze] [--max-features N] [--init absolute_pose|essential]
//       [--noncentral] [--window N] [--no-global-ba] [--max-frames N]
//
// Writes DIR/trajectory.tum (world_from_low, world = the first low sensor frame), DIR/map.ply,
// DIR/frames.csv (features, matches, inliers, keyframe, BA time, state), DIR/summary.json; a
// progress line on stderr when it is a terminal. Lost tracking is re-initialised and said so;
// the run goes on.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.h"
#include "omni3d/camera_files/files.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/config.h"
#include "omni3d/io/error.h"
#include "omni3d/io/output_path.h"
#include "omni3d/io/sequence.h"
#include "omni3d/slam/sequence_slam.h"
#include "omni3d/stereo/rig_file.h"

namespace omni3d::apps {
namespace {

struct SlamArgs {
  std::string sequence, rig, calib_low, calib_high, out;
  std::string features = "sift", init = "absolute_pose";
  int max_features = 2000, window = 5, max_frames = 0;
  bool noncentral = false, no_global_ba = false;
};

void print_progress(const FrameLog& f, int done, int total) {
  std::fprintf(stderr, "\rslam: frame %d/%d  %-11s features %4d/%4d  stereo %4d  inliers %4d  ",
               done, total, to_string(f.state).c_str(), f.features_low, f.features_high,
               f.stereo_matches, f.inliers);
  if (done == total) std::fprintf(stderr, "\n");
}

void run(const SlamArgs& args) {
  check_output_folder(args.out, "--out");
  const Sequence sequence = read_sequence(args.sequence);
  StereoRig rig = read_rig_yaml(args.rig);
  if (!args.calib_low.empty()) rig.low = read_calibration_file(args.calib_low);
  if (!args.calib_high.empty()) rig.high = read_calibration_file(args.calib_high);
  SequenceSlamOptions options;
  try {
    options.features.type = feature_type_from_string(args.features);
    options.slam.initialisation = motion_initialisation_from_string(args.init);
  } catch (const std::invalid_argument& e) {
    throw InputError("command line", 0, "--features/--init", e.what());
  }
  options.features.max_features = args.max_features;
  options.slam.absolute.noncentral = args.noncentral;
  options.slam.local_window = args.window;
  options.global_bundle_adjustment = !args.no_global_ba;
  options.max_frames = args.max_frames;
  const bool terminal = isatty(fileno(stderr));
  const SequenceSlamResult result =
      run_sequence_slam(sequence, rig, options, [&](const FrameLog& f, int done, int total) {
        if (terminal) print_progress(f, done, total);
        if (f.state == TrackState::kLost || f.state == TrackState::kRelocalised ||
            (f.state == TrackState::kSkipped)) {
          std::cerr << (terminal ? "\n" : "") << "slam: frame " << f.frame << " "
                    << to_string(f.state) << ": " << f.message << "\n";
        }
      });
  StagingDir out(args.out);  // the folder appears, or is replaced, only when complete
  write_slam_outputs(out.path(), result);
  nlohmann::json summary = {{"frames", result.frames.size()},
                            {"poses", result.trajectory.size()},
                            {"keyframes", result.map.keyframes.size()},
                            {"landmarks", result.map.landmarks.size()},
                            {"skipped", result.count(TrackState::kSkipped)},
                            {"lost", result.count(TrackState::kLost)},
                            {"relocalised", result.count(TrackState::kRelocalised)}};
  if (result.global_done) {
    summary["global_ba"] = {{"initial_rms_px", result.global.initial_rms_px},
                            {"final_rms_px", result.global.final_rms_px},
                            {"seconds", result.global.seconds},
                            {"solver", result.global.linear_solver}};
  }
  write_json_atomic(out.path() / "summary.json", summary);
  out.commit();
  std::cout << "slam: " << result.trajectory.size() << " poses of " << result.frames.size()
            << " frames, " << result.map.keyframes.size() << " keyframes, "
            << result.count(TrackState::kLost) << " lost, " << result.count(TrackState::kSkipped)
            << " skipped" << (result.global_done ? "; " + result.global.brief() : "") << "\n";
}

}  // namespace

void add_slam_command(CLI::App& app) {
  auto args = std::make_shared<SlamArgs>();
  CLI::App* cmd = app.add_subcommand("slam", "stereo SLAM on a sequence folder (paper section 4)");
  cmd->add_option("sequence", args->sequence, "sequence folder")->required();
  cmd->add_option("--rig", args->rig, "RIG.yaml: both calibrations and high_from_low")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--calib-low", args->calib_low, "calibration of the low sensor (overrides RIG)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--calib-high", args->calib_high,
                  "calibration of the high sensor (overrides RIG)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "output folder (replaced as a whole)")->required();
  cmd->add_option("--features", args->features, "sift (default), orb or akaze");
  cmd->add_option("--max-features", args->max_features, "features per image, default 2000")
      ->check(CLI::Range(8, 100000));
  cmd->add_option(
      "--init", args->init,
      "motion initialisation: absolute_pose (default, OpenGV) or essential (the paper)");
  cmd->add_flag("--noncentral", args->noncentral, "absolute pose from rays of both sensors (GP3P)");
  cmd->add_option("--window", args->window, "keyframes in the local BA, default 5")
      ->check(CLI::Range(1, 1000));
  cmd->add_flag("--no-global-ba", args->no_global_ba, "skip the global BA at the end");
  cmd->add_option("--max-frames", args->max_frames, "first N frames only (0: all)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args] { run(*args); });
}

}  // namespace omni3d::apps
