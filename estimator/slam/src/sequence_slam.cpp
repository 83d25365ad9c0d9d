#include "omni3d/slam/sequence_slam.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "omni3d/eval/tum.h"
#include "omni3d/features/stereo_front_end.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/parallel.h"
#include "omni3d/io/stopwatch.h"

namespace omni3d {
namespace {

// A frame of the source with its features (none when its images are unreadable).
struct PreparedFrame {
  SourceFrame frame;
  FrameFeatures features;
  FrameTiming timing;
};

std::string csv_field(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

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

SequenceSlamResult run_sequence_slam(const Sequence& sequence, const StereoRig& rig,
                                     const SequenceSlamOptions& options,
                                     const SlamProgress& progress) {
  SequenceSource source(sequence, options.max_frames);
  return run_source_slam(source, rig, options, progress);
}

SequenceSlamResult run_source_slam(FrameSource& source, const StereoRig& rig,
                                   const SequenceSlamOptions& options,
                                   const SlamProgress& progress) {
  // The front end needs the mirror discs: it is made on the first frame whose images read.
  std::optional<StereoFrontEnd> front;
  const std::filesystem::path masks = source.mask_dir();
  const int total = source.size();
  const SlamOptions slam_options =
      sequence_slam_options(options, rig, FeatureDetector(options.features).norm_type());
  StereoSlam slam = options.fixed_map ? StereoSlam(rig, slam_options, *options.fixed_map)
                                      : StereoSlam(rig, slam_options);
  if (options.odometry) slam.set_odometry(*options.odometry);
  SequenceSlamResult result;
  // The first stage (on its own thread): the next frame read and its features.
  const auto prepare = [&]() -> std::optional<PreparedFrame> {
    Stopwatch watch;
    std::optional<SourceFrame> frame = source.next();
    if (!frame) return std::nullopt;
    PreparedFrame p{std::move(*frame), {}, {}};
    p.timing.read_s = watch.lap();  // with a paced or live source, the wait too
    if (p.frame.unreadable.empty() && p.frame.high.empty()) {
      p.frame.low = cv::Mat();
      p.frame.unreadable = "no high image (SLAM needs a stereo pair)";
    }
    if (!p.frame.unreadable.empty()) return p;
    if (!front) {
      // No image to search for a mirror circle in: the mask files, else the whole image.
      const cv::Mat none;
      const cv::Mat& low = options.no_mirror ? none : p.frame.low;
      const cv::Mat& high = options.no_mirror ? none : p.frame.high;
      front.emplace(rig.low, rig.high, options.features,
                    mirror_mask(masks.empty() ? masks : masks / "mask_low.png", low),
                    mirror_mask(masks.empty() ? masks : masks / "mask_high.png", high));
    }
    p.features = front->features(p.frame.low, p.frame.high);
    p.timing.features_s = watch.lap();
    return p;
  };
  // The second (on this thread, frame after frame): tracking.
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
  run_pipelined<PreparedFrame>(prepare, track, options.pipelined);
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

std::string frames_csv(const SequenceSlamResult& result) {
  std::ostringstream out;
  out << "frame,t,features_low,features_high,stereo_matches,temporal_matches,inliers,keyframe,"
         "state,loop_frame,message\n";
  for (const FrameLog& f : result.frames) {
    out << f.frame << ',' << f.t << ',' << f.features_low << ',' << f.features_high << ','
        << f.stereo_matches << ',' << f.temporal_matches << ',' << f.inliers << ','
        << (f.keyframe ? 1 : 0) << ',' << to_string(f.state) << ','
        << (f.loop_frame >= 0 ? std::to_string(f.loop_frame) : "") << ',' << csv_field(f.message)
        << '\n';
  }
  return out.str();
}

std::string map_ply(const SlamMap& map) {
  std::ostringstream points;
  points.precision(6);
  points << std::fixed;
  int n = 0;
  for (const Landmark& l : map.landmarks) {
    if (l.observations.size() < 2) continue;
    points << l.point_in_world.x() << ' ' << l.point_in_world.y() << ' ' << l.point_in_world.z()
           << '\n';
    ++n;
  }
  return "ply\nformat ascii 1.0\ncomment omni3d slam map, world = first low sensor frame\n"
         "element vertex " +
         std::to_string(n) +
         "\nproperty float x\nproperty float y\nproperty float z\nend_header\n" + points.str();
}

nlohmann::json timing_json(const SequenceSlamResult& result) {
  nlohmann::json timing = {{"global_ba_s", result.global_done ? result.global.seconds : 0.0}};
  double features = 0, track = 0;
  for (const FrameTiming& t : result.timing) {
    features += t.features_s;
    track += t.track_s;
  }
  const double frames = static_cast<double>(std::max<std::size_t>(1, result.timing.size()));
  timing["features_s_per_frame"] = features / frames;
  timing["track_s_per_frame"] = track / frames;
  nlohmann::json local = nlohmann::json::array();
  for (const FrameLog& f : result.frames) {
    if (f.keyframe && f.ba_seconds > 0) local.push_back(f.ba_seconds);
  }
  timing["local_ba_s_per_keyframe"] = local;
  return timing;
}

void write_slam_outputs(const std::filesystem::path& dir, const SequenceSlamResult& result) {
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "trajectory.tum", eval::tum_text(result.trajectory));
  write_file_atomic(dir / "map.ply", map_ply(result.map));
  write_file_atomic(dir / "frames.csv", frames_csv(result));
  write_json_atomic(dir / "timing.json", timing_json(result));
}

}  // namespace omni3d
