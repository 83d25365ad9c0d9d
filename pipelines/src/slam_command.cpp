// `omni3d slam` after its flags (pipelines/slam.h): the rig, the odometry and the map read, the
// source opened, the run written.
#include <filesystem>
#include <memory>
#include <utility>

#include "omni3d/camera_files/files.h"
#include "omni3d/io/error.h"
#include "omni3d/pipelines/odometry_file.h"
#include "omni3d/pipelines/slam.h"
#include "omni3d/pipelines/slam_map_file.h"
#include "omni3d/pipelines/stereo_calib_file.h"

namespace omni3d::pipelines {
namespace {

// `stereo_calib`, else the sequence's own stereo_calib.yaml (or rig.yaml, its old name).
std::filesystem::path stereo_calib_file(const SlamCommandOptions& o) {
  if (!o.stereo_calib.empty()) return o.stereo_calib;
  if (!o.source.live) {
    const std::filesystem::path own = read_sequence(o.source.sequence).stereo_calib_file;
    if (!own.empty()) return own;
  }
  throw FlagError("--stereo-calib",
                  o.source.live ? "--live needs --stereo-calib STEREO_CALIB.yaml"
                                : "give --stereo-calib STEREO_CALIB.yaml: " + o.source.sequence +
                                      " has no stereo_calib.yaml (omni3d render writes one)");
}

// A calibration file replacing a sensor's must be of the sequence's images (its first pair).
void check_calibration_sizes(const SlamCommandOptions& o) {
  if (o.source.sequence.empty() || (o.calib_low.empty() && o.calib_high.empty())) return;
  const Sequence sequence = read_sequence(o.source.sequence);
  if (sequence.frames.empty()) return;
  const SequenceFrame& first = sequence.frames.front();
  if (!o.calib_low.empty()) check_calibration_image_size(o.calib_low, first.low);
  if (!o.calib_high.empty() && !first.high.empty()) {
    check_calibration_image_size(o.calib_high, first.high);
  }
}

}  // namespace

StereoRig read_slam_rig(const SlamCommandOptions& options) {
  StereoRig rig = read_stereo_calib(stereo_calib_file(options));
  if (!options.calib_low.empty()) rig.low = read_calibration_file(options.calib_low);
  if (!options.calib_high.empty()) rig.high = read_calibration_file(options.calib_high);
  check_calibration_sizes(options);
  return rig;
}

std::optional<Odometry> read_slam_odometry(const SlamCommandOptions& options) {
  std::filesystem::path file = options.odometry;
  if (file.empty() && !options.source.live) {
    file = read_sequence(options.source.sequence).odometry_file;
  }
  if (options.no_odometry || file.empty()) return std::nullopt;
  Odometry odometry = read_odometry(file);
  const std::pair<double, double*> given[] = {
      {options.distance_sigma_per_m, &odometry.noise.distance_sigma_per_m},
      {options.heading_sigma_per_m, &odometry.noise.heading_sigma_per_m},
      {options.heading_sigma_per_rad, &odometry.noise.heading_sigma_per_rad},
      {options.out_of_plane_sigma_per_m, &odometry.noise.out_of_plane_sigma_per_m}};
  for (const auto& [sigma, value] : given) {
    if (sigma >= 0) *value = sigma;
  }
  return odometry;
}

void run_slam_command(SlamCommandOptions o, std::atomic<bool>& stop, std::ostream& log) {
  const StereoRig rig = read_slam_rig(o);
  o.slam.odometry = read_slam_odometry(o);
  if (!o.map.empty()) {
    o.slam.fixed_map =
        std::make_shared<const FixedSlamMap>(read_slam_map(o.map, rig, o.outputs.features).map);
  }
  const std::unique_ptr<FrameSource> source = open_slam_source(o.source, stop);
  run_slam_to_folder(o.source, *source, rig, o.slam, o.outputs, log);
}

}  // namespace omni3d::pipelines
