#include "omni3d/slam/sequence_slam.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "omni3d/eval/tum.h"
#include "omni3d/features/stereo_front_end.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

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
  StereoSlam slam(
      rig, sequence_slam_options(options, rig, FeatureDetector(options.features).norm_type()));
  SequenceSlamResult result;
  for (;;) {
    FrameTiming timing;
    auto start = std::chrono::steady_clock::now();
    const std::optional<SourceFrame> frame = source.next();
    if (!frame) break;
    timing.read_s = seconds_since(start);  // with a paced or live source, the wait too
    const double t = static_cast<double>(frame->t_ns) * 1e-9;
    if (!frame->unreadable.empty()) {
      result.frames.push_back(slam.skip(frame->index, t, frame->unreadable));
    } else {
      if (!front) {
        front.emplace(rig.low, rig.high, options.features,
                      mirror_mask(masks.empty() ? masks : masks / "mask_low.png", frame->low),
                      mirror_mask(masks.empty() ? masks : masks / "mask_high.png", frame->high));
      }
      start = std::chrono::steady_clock::now();
      const FrameFeatures features = front->features(frame->low, frame->high);
      timing.features_s = seconds_since(start);
      start = std::chrono::steady_clock::now();
      result.frames.push_back(slam.track(frame->index, t, features));
      timing.track_s = seconds_since(start);
    }
    result.timing.push_back(timing);
    if (progress) progress(result.frames.back(), frame->index + 1, source.size());
  }
  if (options.global_bundle_adjustment && slam.map().keyframes.size() > 1) {
    result.global = slam.finish();
    result.global_done = true;
  }
  result.trajectory = slam.trajectory();
  result.map = slam.map();
  result.loops = slam.loops();
  return result;
}

std::string frames_csv(const SequenceSlamResult& result) {
  std::ostringstream out;
  out << "frame,t,features_low,features_high,stereo_matches,temporal_matches,inliers,keyframe,"
         "ba_ms,state,message\n";
  for (const FrameLog& f : result.frames) {
    out << f.frame << ',' << f.t << ',' << f.features_low << ',' << f.features_high << ','
        << f.stereo_matches << ',' << f.temporal_matches << ',' << f.inliers << ','
        << (f.keyframe ? 1 : 0) << ',' << f.ba_seconds * 1e3 << ',' << to_string(f.state) << ','
        << csv_field(f.message) << '\n';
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

void write_slam_outputs(const std::filesystem::path& dir, const SequenceSlamResult& result) {
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "trajectory.tum", eval::tum_text(result.trajectory));
  write_file_atomic(dir / "map.ply", map_ply(result.map));
  write_file_atomic(dir / "frames.csv", frames_csv(result));
}

}  // namespace omni3d
