#pragma once
// SLAM over a whole sequence folder (io/sequence.h), as `omni3d slam` and the scenario stages
// run it: images read pair by pair, the front end, StereoSlam, the global BA; then the files.
//
//   SequenceSlamResult r = run_sequence_slam(read_sequence(dir), rig, SequenceSlamOptions{});
//   write_slam_outputs(out_dir, r);   // trajectory.tum, map.ply, frames.csv
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "omni3d/features/features.h"
#include "omni3d/io/sequence.h"
#include "omni3d/slam/stereo_slam.h"

namespace omni3d {

struct SequenceSlamOptions {
  FeatureOptions features;
  SlamOptions slam;
  bool global_bundle_adjustment = true;
  int max_frames = 0;  // 0: every frame
  // The angular gates (stereo eq 16, absolute pose and essential RANSAC) in pixels: converted to
  // radians with the low sensor's 1 / |gamma_u|, so one setting serves every resolution. <= 0
  // keeps slam's radian values.
  double gate_px = 1.5;
};

struct FrameTiming {
  double read_s = 0, features_s = 0, track_s = 0;
};

struct SequenceSlamResult {
  std::vector<FrameLog> frames;
  std::vector<FrameTiming> timing;  // wall clock, one per frame (not deterministic)
  eval::Trajectory trajectory;      // world_from_low, world = the first tracked low frame
  SlamMap map;
  BundleAdjustmentReport global;
  bool global_done = false;
  std::vector<StereoSlam::LoopClosure> loops;
  int count(TrackState s) const;
};

// The options StereoSlam runs with: options.slam with the front end's descriptor norm and the
// pixel gates converted to radians for this rig.
SlamOptions sequence_slam_options(const SequenceSlamOptions& options, const StereoRig& rig,
                                  int norm_type);

// Never throws on a frame's data: an unreadable image or a frame with too few features is a
// skipped frame with its reason. `progress` (optional) is called after each frame.
SequenceSlamResult run_sequence_slam(
    const Sequence& sequence, const StereoRig& rig, const SequenceSlamOptions& options,
    const std::function<void(const FrameLog&, int done, int total)>& progress = nullptr);

// trajectory.tum (TUM, world_from_low), map.ply (landmarks seen at least twice), frames.csv (one
// row per frame: features, matches, inliers, keyframe, BA time, state, message); atomic.
void write_slam_outputs(const std::filesystem::path& dir, const SequenceSlamResult& result);
std::string frames_csv(const SequenceSlamResult& result);
std::string map_ply(const SlamMap& map);

}  // namespace omni3d
