#pragma once
// SLAM over a source of frames (io/frame_source.h: a sequence folder, replayed as fast as possible
// or at its recorded rate, or live cameras), as `omni3d slam` and the scenario stages run it:
// frames taken one by one, the front end, StereoSlam, the global BA; then the files.
//
//   SequenceSlamResult r = run_sequence_slam(read_sequence(dir), rig, SequenceSlamOptions{});
//   SequenceSource paced(read_sequence(dir), 0, std::make_unique<RealtimePacer>(...));
//   SequenceSlamResult live = run_source_slam(paced, rig, SequenceSlamOptions{});
//   write_slam_outputs(out_dir, r);   // trajectory.tum, map.ply, frames.csv, timing.json
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "omni3d/features/features.h"
#include "omni3d/io/frame_source.h"
#include "omni3d/io/sequence.h"
#include "omni3d/slam/stereo_slam.h"

namespace omni3d {

struct SequenceSlamOptions {
  FeatureOptions features;
  SlamOptions slam;
  bool global_bundle_adjustment = true;
  int max_frames = 0;  // run_sequence_slam: the first N frames (0: every frame)
  // The angular gates (stereo eq 16, absolute pose and essential RANSAC) in pixels: converted to
  // radians with the low sensor's 1 / |gamma_u|, so one setting serves every resolution. <= 0
  // keeps slam's radian values.
  double gate_px = 1.5;
  // The next frame read and its features computed on a second thread while this one is tracked
  // (the same results; frames read one ahead of the tracker). false: one after the other.
  bool pipelined = true;
  // Wide-angle lenses without a mirror: no mirror border circle is searched for; the features'
  // mask is the sequence's mask files when it has them (a render's: the lens's image circle),
  // else the whole image.
  bool no_mirror = false;
  // The wheel odometry of the sequence's frames (pipelines::read_odometry), StereoSlam's motion
  // prior.
  std::optional<Odometry> odometry;
  // Localisation in this fixed map (StereoSlam's second constructor) instead of mapping; no
  // global BA then.
  std::shared_ptr<const FixedSlamMap> fixed_map;
  bool keep_keyframe_features = false;  // the result's keyframe_features (to save the map)
};

struct FrameTiming {
  double read_s = 0, features_s = 0, track_s = 0;  // pipelined: the first two overlap tracking
};

struct SequenceSlamResult {
  std::vector<FrameLog> frames;
  std::vector<FrameTiming> timing;  // wall clock, one per frame (not deterministic)
  eval::Trajectory trajectory;      // world_from_low, world = the first tracked low frame
  SlamMap map;
  BundleAdjustmentReport global;
  bool global_done = false;
  bool odometry_prior = false;  // options.odometry was given
  std::vector<StereoSlam::LoopClosure> loops;
  std::vector<SlamKeyframeFeatures> keyframe_features;  // options.keep_keyframe_features
  int count(TrackState s) const;
};

// The options StereoSlam runs with: options.slam with the front end's descriptor norm and the
// pixel gates converted to radians for this rig.
SlamOptions sequence_slam_options(const SequenceSlamOptions& options, const StereoRig& rig,
                                  int norm_type);

// `progress` (optional) is called after each frame with the frame's position in its source + 1
// and the source's size (0 when unknown: a live source).
using SlamProgress = std::function<void(const FrameLog&, int done, int total)>;

// Never throws on a frame's data: an unreadable image, a frame without its high image or a frame
// with too few features is a skipped frame with its reason. The frames of the sequence as fast as
// they can be processed.
SequenceSlamResult run_sequence_slam(const Sequence& sequence, const StereoRig& rig,
                                     const SequenceSlamOptions& options,
                                     const SlamProgress& progress = nullptr);

// The same on any source (options.max_frames is the source's business). Frames the source dropped
// are absent from the result (their numbers are skipped); the mirror masks are the source's
// mask_dir() files, else found in the first readable frame.
SequenceSlamResult run_source_slam(FrameSource& source, const StereoRig& rig,
                                   const SequenceSlamOptions& options,
                                   const SlamProgress& progress = nullptr);

// A run that gave a pose to fewer than this share of the frames it was given has failed.
inline constexpr double kMinTrackedShare = 0.5;
// Why `result` is a failed estimation ("3 poses of 13 frames (10 skipped, 0 lost): fewer than
// half ..."), or "" when at least one pose and kMinTrackedShare of its frames have a pose.
std::string tracking_failure(const SequenceSlamResult& result);

// trajectory.tum (TUM, world_from_low), map.ply (landmarks seen at least twice), frames.csv (one
// row per frame: features, matches, inliers, keyframe, state, loop_frame, message), all three the
// same bytes from run to run; and timing.json, the wall-clock times measured (timing_json), which
// are not; atomic.
void write_slam_outputs(const std::filesystem::path& dir, const SequenceSlamResult& result);
// Per frame, the global BA and the local BA of every keyframe in order (flat as the run grows
// when the window bounds it): global_ba_s, features_s_per_frame, track_s_per_frame,
// local_ba_s_per_keyframe.
nlohmann::json timing_json(const SequenceSlamResult& result);
std::string frames_csv(const SequenceSlamResult& result);
std::string map_ply(const SlamMap& map);

}  // namespace omni3d
