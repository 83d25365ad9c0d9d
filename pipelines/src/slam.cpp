#include "omni3d/pipelines/slam.h"

#include <algorithm>
#include <sstream>
#include <utility>

#include "omni3d/features/stereo_front_end.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/image_io.h"
#include "omni3d/pipelines/tum.h"

namespace omni3d::pipelines {

cv::Mat mirror_mask(const std::filesystem::path& mask_file, const cv::Mat& image,
                    double margin_px) {
  if (!mask_file.empty() && std::filesystem::exists(mask_file)) {
    cv::Mat mask = read_image(mask_file);
    if (mask.depth() != CV_8U)
      mask.convertTo(mask, CV_8U, mask.depth() == CV_16U ? 1.0 / 257 : 255);
    return mask;
  }
  return mirror_circle_mask(image, margin_px);
}

namespace {

std::string csv_field(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The source's mask files (mask_low.png, mask_high.png) when it has a mask folder, else the
// mirror circles found in the first frame's images (mirror_mask).
SlamMasks source_masks(const std::filesystem::path& masks) {
  return [masks](const cv::Mat& low, const cv::Mat& high) {
    return std::pair(mirror_mask(masks.empty() ? masks : masks / "mask_low.png", low),
                     mirror_mask(masks.empty() ? masks : masks / "mask_high.png", high));
  };
}

}  // namespace

SequenceSlamResult run_sequence_slam(const Sequence& sequence, const StereoRig& rig,
                                     const SequenceSlamOptions& options,
                                     const SlamProgress& progress) {
  SequenceSource source(sequence, options.max_frames);
  return run_source_slam(source, rig, options, progress);
}

SequenceSlamResult run_source_slam(FrameSource& source, const StereoRig& rig,
                                   const SequenceSlamOptions& options,
                                   const SlamProgress& progress) {
  const NextSlamFrame next = [&source]() -> std::optional<SlamFrame> {
    std::optional<SourceFrame> f = source.next();
    if (!f) return std::nullopt;
    return SlamFrame{f->index, f->t_ns, std::move(f->low), std::move(f->high),
                     std::move(f->unreadable)};
  };
  return run_frames_slam(next, source.size(), source_masks(source.mask_dir()), rig, options,
                         progress);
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
  write_file_atomic(dir / "trajectory.tum", tum_text(result.trajectory));
  write_file_atomic(dir / "map.ply", map_ply(result.map));
  write_file_atomic(dir / "frames.csv", frames_csv(result));
  write_json_atomic(dir / "timing.json", timing_json(result));
}

}  // namespace omni3d::pipelines
