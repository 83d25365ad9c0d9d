// A rendered sequence folder (io/SEQUENCE.md): cam0/cam1 images and data.csv through the
// SequenceWriter, masks, truth.json, trajectory_truth.tum, odometry.tum, built under a StagingDir
// so that nothing half-written is left behind.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/sequence.h"
#include "omni3d/sim/render.h"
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

class Progress {
 public:
  Progress(bool enabled, int total) : enabled_(enabled && ::isatty(2)), total_(total) {}
  void step(int done, const std::string& what) const {
    if (!enabled_) return;
    std::cerr << "\rrender: " << done << "/" << total_ << " images " << what << "   " << std::flush;
    if (done == total_) std::cerr << "\n";
  }

 private:
  bool enabled_;
  int total_;
};

}  // namespace

SequenceTruth render_sequence(const Scene& scene, const RigSpec& rig,
                              const TrajectorySpec& trajectory, const RenderOptions& options,
                              const fs::path& out_dir) {
  if (std::string reason = options.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("RenderOptions: " + reason);
  }
  const std::vector<TrajectoryFrame> frames = sample_trajectory(trajectory);
  StagingDir staging(out_dir);
  SequenceWriter sequence(staging.path(), rig.sensors.size() > 1);
  const Renderer renderer(scene);
  SequenceTruth truth = sequence_truth_header(scene, rig);
  truth.trajectory = trajectory.name;
  const Progress progress(options.progress, static_cast<int>(frames.size() * rig.sensors.size()));
  int done = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    FrameTruth frame = frame_truth(renderer, scene, rig, frames[i], static_cast<int>(i));
    const std::int64_t t_ns = sequence_time_ns(frames[i].time);
    cv::Mat images[2];
    for (size_t s = 0; s < rig.sensors.size(); ++s) {
      const RigSensor& sensor = rig.sensors[s];
      const Rigid3d world_from_sensor = frames[i].world_from_rig * sensor.rig_from_sensor;
      const RenderedImage image = renderer.render(sensor.spec, world_from_sensor, options);
      const std::uint64_t seed = mix64(options.seed ^ mix64(i * 16 + s + 1));
      frame.sensors[s].image = SequenceWriter::image_name(static_cast<int>(s), t_ns, options.bits);
      images[s] = finish_image(image, options, seed);
      if (options.write_range) {
        write_image(staging.path() / truth_image(s, t_ns, "range"), image.range, ImageBits::kFloat);
        write_image(staging.path() / truth_image(s, t_ns, "points"), image.points,
                    ImageBits::kFloat);
      }
      if (options.write_mask && i == 0) {
        write_image(staging.path() / ("mask_" + sensor.name + ".png"), image.mask, ImageBits::k8);
      }
      progress.step(++done, "(" + sensor.name + ")");
    }
    sequence.add(t_ns, images[0], images[1], options.bits);
    truth.frames.push_back(std::move(frame));
  }
  write_json_atomic(staging.path() / "truth.json", to_json(truth));
  write_file_atomic(staging.path() / "trajectory_truth.tum", tum_text(frames));
  write_file_atomic(staging.path() / "odometry.tum",
                    tum_text(simulate_odometry(frames, trajectory.odometry, mix64(options.seed))));
  staging.commit();
  return truth;
}

}  // namespace omni3d::sim
