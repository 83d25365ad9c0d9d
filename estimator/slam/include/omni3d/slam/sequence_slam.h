#pragma once
// SLAM over a run of stereo frames, as `omni3d slam` and the scenario stages run it: frames taken
// one by one, the front end, StereoSlam, the global BA; the trajectory and the map out as data.
// The frames come from a callback, so this library reads and writes no file: the pipelines layer
// (pipelines/slam.h) gives it a FrameSource's frames (a sequence folder, replayed as fast as
// possible or at its recorded rate, or live cameras) and writes trajectory.tum and map.ply.
//
//   SequenceSlamResult r = run_frames_slam(next_frame, total, masks, rig, SequenceSlamOptions{});
//   if (const std::string why = tracking_failure(r); !why.empty()) ...   // a failed estimation
#include <opencv2/core.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "omni3d/features/features.h"
#include "omni3d/slam/stereo_slam.h"

namespace omni3d {

struct SequenceSlamOptions {
  FeatureOptions features;
  SlamOptions slam;
  bool global_bundle_adjustment = true;
  int max_frames = 0;  // pipelines::run_sequence_slam: the first N frames (0: every frame)
  // The angular gates (stereo eq 16, absolute pose and essential RANSAC) in pixels: converted to
  // radians with the low sensor's 1 / |gamma_u|, so one setting serves every resolution. <= 0
  // keeps slam's radian values.
  double gate_px = 1.5;
  // Frames read and their features computed on other threads while this one is tracked, the
  // features of `prepare_threads` frames at once, each frame's two images one after the other
  // (with one: its two images at once); the same results; frames read up to prepare_threads + 2
  // ahead of the tracker. false: everything in turn on this thread, the two images of a frame
  // too.
  bool pipelined = true;
  int prepare_threads = 2;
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
  // The physical (non-central) models of both sensors (StereoSlam::set_physical): the features
  // lifted through them on the front end's threads; the unified rig then gives the gates' pixel
  // scale, the mirror discs and the features' unified bearings that the lift replaces.
  std::shared_ptr<const PhysicalRig> physical;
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

// One stereo frame as its source gives it: its position in the source (frames the source
// dropped are skipped numbers), its time stamp (the low image's), both images as read_image()
// returns them, or `unreadable` saying why they are not there.
struct SlamFrame {
  int index = 0;
  std::int64_t t_ns = 0;
  cv::Mat low, high;
  std::string unreadable;
};

// The next frame, std::nullopt at the end (called on a second thread with options.pipelined,
// one call at a time).
using NextSlamFrame = std::function<std::optional<SlamFrame>()>;
// The feature masks of the low and high sensors (255 inside the mirror disc; empty: no mask),
// asked once, with the first frame whose images read (empty images with options.no_mirror).
using SlamMasks =
    std::function<std::pair<cv::Mat, cv::Mat>(const cv::Mat& low, const cv::Mat& high)>;

// `progress` (optional) is called after each frame with the frame's position in its source + 1
// and the source's size (0 when unknown: a live source).
using SlamProgress = std::function<void(const FrameLog&, int done, int total)>;

// Never throws on a frame's data: an unreadable image, a frame without its high image or a frame
// with too few features is a skipped frame with its reason. `total`: the frames `next` will give
// (0: unknown), for `progress`.
SequenceSlamResult run_frames_slam(const NextSlamFrame& next, int total, const SlamMasks& masks,
                                   const StereoRig& rig, const SequenceSlamOptions& options,
                                   const SlamProgress& progress = nullptr);

// A run that gave a pose to fewer than this share of the frames it was given has failed.
inline constexpr double kMinTrackedShare = 0.5;
// Why `result` is a failed estimation ("3 poses of 13 frames (10 skipped, 0 lost): fewer than
// half ..."), or "" when at least one pose and kMinTrackedShare of its frames have a pose.
std::string tracking_failure(const SequenceSlamResult& result);

}  // namespace omni3d
