// A rendered sequence folder (io/SEQUENCE.md): cam0/cam1 images and data.csv through the
// SequenceWriter, masks, truth.json, trajectory_truth.tum, odometry.tum, built under a StagingDir
// so that nothing half-written is left behind.

#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/progress.h"
#include "omni3d/io/sequence.h"
#include "omni3d/sim/render.h"
#include "omni3d/sim/render_cache.h"
#include "omni3d/sim/texture.h"

namespace omni3d::sim {
namespace fs = std::filesystem;

namespace {

std::string tum_text(const std::vector<TrajectoryFrame>& frames) {
  std::ostringstream out;
  out.precision(9);
  out << std::fixed;
  for (const TrajectoryFrame& f : frames) {
    const Eigen::Quaterniond& q = f.world_from_rig.rotation;
    const Eigen::Vector3d& t = f.world_from_rig.translation;
    out << f.time << ' ' << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y()
        << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  return out.str();
}

// Beside cam<N>/data: cam<N>/range/<t_ns>.exr and cam<N>/points/<t_ns>.exr.
fs::path truth_image(size_t camera, std::int64_t t_ns, const char* kind) {
  return fs::path("cam" + std::to_string(camera)) / kind / (std::to_string(t_ns) + ".exr");
}

// world_from_rig `offset_s` seconds after frame i's time, interpolated toward (or extrapolated
// from) its neighbour on that side: linear in translation, slerp in rotation.
Rigid3d pose_at_offset(const std::vector<TrajectoryFrame>& frames, size_t i, double offset_s) {
  if (frames.size() < 2 || offset_s == 0) return frames[i].world_from_rig;
  const size_t j = (offset_s > 0 && i + 1 < frames.size()) || i == 0 ? i + 1 : i - 1;
  const double dt = frames[j].time - frames[i].time;
  if (dt == 0) return frames[i].world_from_rig;
  const double f = offset_s / dt;
  const Rigid3d& a = frames[i].world_from_rig;
  const Rigid3d& b = frames[j].world_from_rig;
  return Rigid3d(a.rotation.slerp(f, b.rotation),
                 a.translation + f * (b.translation - a.translation));
}

// renderer.render of the sensor at a pose, through the cache when there is one.
RenderedImage render_view(const Renderer& renderer, const DesignSensor& sensor,
                          const Rigid3d& world_from_sensor, const RenderOptions& options,
                          const RenderCacheUse& cache) {
  if (cache.cache == nullptr) return renderer.render(sensor.spec, world_from_sensor, options);
  return cache.cache->render(renderer, cache.inputs, sensor, world_from_sensor, options);
}

// One sensor's image of frame i; with motion blur, the mean radiance of renders spread over the
// exposure (the mask and range are those at the frame's time).
RenderedImage render_frame(const Renderer& renderer, const DesignSensor& sensor,
                           const std::vector<TrajectoryFrame>& frames, size_t i,
                           const RenderOptions& options, const RenderCacheUse& cache) {
  const Rigid3d world_from_sensor = frames[i].world_from_rig * sensor.rig_from_sensor;
  const MotionBlur& motion = options.degradation.motion;
  if (!motion.enabled()) return render_view(renderer, sensor, world_from_sensor, options, cache);
  RenderOptions sub = options;
  sub.write_range = false;
  RenderedImage image;
  cv::Mat sum;
  for (int k = 0; k < motion.samples; ++k) {
    const double offset = motion.exposure_s * ((k + 0.5) / motion.samples - 0.5);
    RenderedImage part = render_view(
        renderer, sensor, pose_at_offset(frames, i, offset) * sensor.rig_from_sensor, sub, cache);
    if (k == 0) {
      image = std::move(part);
      sum = image.radiance.clone();
    } else {
      sum += part.radiance;
    }
  }
  if (options.write_range) image = render_view(renderer, sensor, world_from_sensor, options, cache);
  image.radiance = sum / motion.samples;
  return image;
}

// An upper bound of the bytes a sequence writes: its images uncompressed (PNG is never more than
// about 1% above), plus the truth and trajectory text.
std::uintmax_t sequence_bytes_bound(const SensorDesign& design, size_t frame_count,
                                    const RenderOptions& options) {
  const std::uintmax_t image_bytes = options.bits == ImageBits::k8    ? 1
                                     : options.bits == ImageBits::k16 ? 2
                                                                      : 4;
  const std::uintmax_t per_pixel = image_bytes + (options.write_range ? 4 + 12 : 0);
  std::uintmax_t bytes = 1u << 20;
  for (const DesignSensor& sensor : design.sensors) {
    const std::uintmax_t pixels = static_cast<std::uintmax_t>(sensor.spec.camera.width) *
                                  static_cast<std::uintmax_t>(sensor.spec.camera.height);
    bytes += frame_count * (pixels * per_pixel * 101 / 100 + (16u << 10)) + pixels;
  }
  return bytes;
}

}  // namespace

std::string odometry_header(const OdometryNoise& noise, const Rigid3d& body_from_low) {
  std::ostringstream out;
  out.precision(9);
  const Eigen::Vector3d& t = body_from_low.translation;
  const Eigen::Quaterniond& q = body_from_low.rotation;
  out << "# omni3d odometry: world_from_body of the rig body; its noise per frame-to-frame step\n"
      << "# distance_sigma_per_m: " << noise.distance_sigma_per_m << "\n"
      << "# heading_sigma_per_m: " << noise.heading_sigma_per_m << "\n"
      << "# heading_sigma_per_rad: " << noise.heading_sigma_per_rad << "\n"
      << "# body_from_low: " << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' '
      << q.y() << ' ' << q.z() << ' ' << q.w() << "\n";
  return out.str();
}

SequenceTruth render_sequence(const Scene& scene, const SensorDesign& design,
                              const TrajectorySpec& trajectory, const RenderOptions& options,
                              const fs::path& out_dir, const SequenceExtraFiles& extra,
                              const RenderCacheUse& cache) {
  if (std::string reason = options.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("RenderOptions: " + reason);
  }
  const std::vector<TrajectoryFrame> frames = sample_trajectory(trajectory);
  check_disk_space(out_dir, sequence_bytes_bound(design, frames.size(), options));
  StagingDir staging(out_dir);
  // zlib level 1: on a 1024 x 1024 16-bit render with sensor noise, 90 ms a PNG instead of
  // 150 ms at the default 6, for files 1.5 % (4 % noise-free) larger; the pixels are the same.
  // Each pair's two PNGs are encoded at once (half the time of a render the cache answers).
  SequenceWriter sequence(staging.path(), design.sensors.size() > 1, 1,
                          resolved_thread_count(options.threads, "threads"));
  const Renderer renderer(scene);
  SequenceTruth truth = sequence_truth_header(scene, design);
  truth.trajectory = trajectory.name;
  ProgressLine progress("render", static_cast<std::int64_t>(frames.size() * design.sensors.size()),
                        "images", options.progress);
  for (size_t i = 0; i < frames.size(); ++i) {
    FrameTruth frame = frame_truth(renderer, scene, design, frames[i], static_cast<int>(i));
    const std::int64_t t_ns = sequence_time_ns(frames[i].time);
    cv::Mat images[2];
    sim::RenderOptions frame_options = options;  // the frame's own gain (an exposure change)
    frame_options.degradation.gain = options.degradation.gain_of_frame(i);
    for (size_t s = 0; s < design.sensors.size(); ++s) {
      const DesignSensor& sensor = design.sensors[s];
      const RenderedImage image = render_frame(renderer, sensor, frames, i, options, cache);
      const std::uint64_t seed = mix64(options.seed ^ mix64(i * 16 + s + 1));
      frame.sensors[s].image = SequenceWriter::image_name(static_cast<int>(s), t_ns, options.bits);
      images[s] = finish_image(image, frame_options, seed);
      if (options.write_range) {
        write_image(staging.path() / truth_image(s, t_ns, "range"), image.range, ImageBits::kFloat);
        write_image(staging.path() / truth_image(s, t_ns, "points"), image.points,
                    ImageBits::kFloat);
      }
      if (options.write_mask && i == 0) {
        write_image(staging.path() / ("mask_" + sensor.name + ".png"), image.mask, ImageBits::k8);
      }
      progress.step("(" + sensor.name + ")");
    }
    sequence.add(t_ns, images[0], images[1], options.bits);
    truth.frames.push_back(std::move(frame));
  }
  write_json_atomic(staging.path() / "truth.json", to_json(truth));
  write_file_atomic(staging.path() / "trajectory_truth.tum", tum_text(frames));
  write_file_atomic(
      staging.path() / "odometry.tum",
      odometry_header(trajectory.odometry, design.sensors.front().rig_from_sensor) +
          tum_text(simulate_odometry(frames, trajectory.odometry, mix64(options.seed))));
  if (extra) extra(staging.path(), truth);
  staging.commit();
  return truth;
}

}  // namespace omni3d::sim
