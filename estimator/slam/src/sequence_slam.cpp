#include "omni3d/slam/sequence_slam.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "omni3d/features/stereo_front_end.h"
#include "omni3d/io/parallel.h"
#include "omni3d/io/stopwatch.h"

namespace omni3d {
namespace {

// A frame with its features (none when its images are unreadable).
struct PreparedFrame {
  SlamFrame frame;
  FrameFeatures features;
  FrameTiming timing;
};

}  // namespace

SlamOptions sequence_slam_options(const SequenceSlamOptions& options, const StereoRig& rig,
                                  int norm_type) {
  SlamOptions slam = options.slam;
  slam.norm_type = norm_type;
  if (options.gate_px > 0) {
    const double rad = options.gate_px / std::abs(rig.low.gamma_u());
    slam.stereo.max_epipolar_angle_rad = rad;
    slam.absolute.max_error_rad = rad;
    slam.essential.relative.max_error_rad = rad;
  }
  return slam;
}

int SequenceSlamResult::count(TrackState s) const {
  int n = 0;
  for (const FrameLog& f : frames) n += f.state == s;
  return n;
}

SequenceSlamResult run_frames_slam(const NextSlamFrame& next, int total, const SlamMasks& masks,
                                   const StereoRig& rig, const SequenceSlamOptions& options,
                                   const SlamProgress& progress) {
  // The front end needs the mirror discs: it is made on the first frame whose images read.
  std::optional<StereoFrontEnd> front;
  const SlamOptions slam_options =
      sequence_slam_options(options, rig, FeatureDetector(options.features).norm_type());
  StereoSlam slam = options.fixed_map ? StereoSlam(rig, slam_options, *options.fixed_map)
                                      : StereoSlam(rig, slam_options);
  if (options.odometry) slam.set_odometry(*options.odometry);
  if (options.physical) slam.set_physical(*options.physical);
  SequenceSlamResult result;
  // The first stage (one frame at a time, in order): the next frame read, and the front end made
  // on the first frame that has images.
  const auto take = [&]() -> std::optional<PreparedFrame> {
    Stopwatch watch;
    std::optional<SlamFrame> frame = next();
    if (!frame) return std::nullopt;
    PreparedFrame p{std::move(*frame), {}, {}};
    p.timing.read_s = watch.lap();  // with a paced or live source, the wait too
    if (p.frame.unreadable.empty() && p.frame.high.empty()) {
      p.frame.low = cv::Mat();
      p.frame.unreadable = "no high image (SLAM needs a stereo pair)";
    }
    if (!p.frame.unreadable.empty() || front) return p;
    // No image to search for a mirror circle in: the mask files, else the whole image.
    const cv::Mat none;
    const cv::Mat& low = options.no_mirror ? none : p.frame.low;
    const cv::Mat& high = options.no_mirror ? none : p.frame.high;
    const auto [mask_low, mask_high] = masks(low, high);
    front.emplace(rig.low, rig.high, options.features, mask_low, mask_high);
    return p;
  };
  // The second (several frames at once): the frame's features. Its two images one after the
  // other when frames are prepared at once: 0.3 s less wall clock and CPU for the façade's 61
  // frames on two cores than with a thread per image too (fewer threads competing for the
  // caches, fewer pages faulted in).
  const bool two_images_at_once = options.pipelined && options.prepare_threads < 2;
  const auto prepare = [&](PreparedFrame& p) {
    if (!p.frame.unreadable.empty()) return;
    Stopwatch watch;
    p.features = front->features(p.frame.low, p.frame.high, nullptr, two_images_at_once);
    if (options.physical) p.features = lift_physical(*options.physical, p.features);
    p.timing.features_s = watch.lap();
  };
  // The third (on this thread, frame after frame): tracking.
  const auto track = [&](PreparedFrame& p) {
    const double t = static_cast<double>(p.frame.t_ns) * 1e-9;
    if (!p.frame.unreadable.empty()) {
      result.frames.push_back(slam.skip(p.frame.index, t, p.frame.unreadable));
    } else {
      Stopwatch watch;
      result.frames.push_back(slam.track(p.frame.index, t, p.features));
      p.timing.track_s = watch.lap();
    }
    result.timing.push_back(p.timing);
    if (progress) progress(result.frames.back(), p.frame.index + 1, total);
  };
  run_pipelined<PreparedFrame>(take, prepare, track, options.prepare_threads,
                               options.prepare_threads + 2, options.pipelined);
  if (options.global_bundle_adjustment && !slam.localising() && slam.map().keyframes.size() > 1) {
    result.global = slam.finish();
    result.global_done = true;
  }
  result.trajectory = slam.trajectory();
  result.map = slam.map();
  result.loops = slam.loops();
  result.odometry_prior = options.odometry.has_value();
  if (options.keep_keyframe_features) result.keyframe_features = slam.keyframe_features();
  return result;
}

std::string tracking_failure(const SequenceSlamResult& result) {
  const std::size_t frames = result.frames.size(), poses = result.trajectory.size();
  if (poses > 0 && static_cast<double>(poses) >= kMinTrackedShare * static_cast<double>(frames)) {
    return "";
  }
  std::ostringstream why;
  why << poses << " poses of " << frames << " frames (" << result.count(TrackState::kSkipped)
      << " skipped, " << result.count(TrackState::kLost) << " lost): "
      << (poses == 0 ? "no frame was tracked"
                     : "fewer than " + std::to_string(std::lround(100 * kMinTrackedShare)) +
                           " % of the frames were tracked");
  for (const FrameLog& f : result.frames) {  // the first reason given
    if ((f.state == TrackState::kSkipped || f.state == TrackState::kLost) && !f.message.empty()) {
      why << "; frame " << f.frame << ": " << f.message;
      break;
    }
  }
  return why.str();
}

}  // namespace omni3d
