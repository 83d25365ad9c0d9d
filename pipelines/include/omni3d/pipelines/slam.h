#pragma once
// SLAM on a source of frames (io/frame_source.h: a sequence folder, replayed as fast as possible
// or at its recorded rate, or live cameras), as `omni3d slam` and the scenario's slam stage run it:
// the estimator's run_frames_slam (slam/sequence_slam.h) on the source's frames and mask files;
// then the files.
//
//   SequenceSlamResult r = run_sequence_slam(read_sequence(dir), rig, SequenceSlamOptions{});
//   SequenceSource paced(read_sequence(dir), 0, std::make_unique<RealtimePacer>(...));
//   SequenceSlamResult live = run_source_slam(paced, rig, SequenceSlamOptions{});
//   write_slam_outputs(out_dir, r);   // trajectory.tum, map.ply, frames.csv, timing.json
//
// The whole command (apps/cmd_slam.cpp parses its flags and checks its outputs first):
//
//   SlamCommandOptions o;          // source, rig and odometry files, map, options, outputs
//   run_slam_command(o, stop, std::cout);
#include <opencv2/core.hpp>

#include <atomic>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "omni3d/capture/stereo_capture.h"
#include "omni3d/io/frame_source.h"
#include "omni3d/io/sequence.h"
#include "omni3d/slam/sequence_slam.h"

namespace omni3d::pipelines {

// The mask of a sensor: `mask_file` (255 inside the disc) when it exists, else the mirror's
// border circle found in `image` (mirror_circle_mask, features/stereo_front_end.h) shrunk by
// `margin_px`, else no mask.
cv::Mat mirror_mask(const std::filesystem::path& mask_file, const cv::Mat& image,
                    double margin_px = 4.0);

// The frames of the sequence as fast as they can be processed (options.max_frames: the first N).
SequenceSlamResult run_sequence_slam(const Sequence& sequence, const StereoRig& rig,
                                     const SequenceSlamOptions& options,
                                     const SlamProgress& progress = nullptr);

// The same on any source (options.max_frames is the source's business). Frames the source dropped
// are absent from the result (their numbers are skipped); the mirror masks are the source's
// mask_dir() files, else found in the first readable frame.
SequenceSlamResult run_source_slam(FrameSource& source, const StereoRig& rig,
                                   const SequenceSlamOptions& options,
                                   const SlamProgress& progress = nullptr);

// Where the frames of `omni3d slam` come from: a stereo sequence folder (the first max_frames;
// realtime: paced at its recorded times, the frames the tracker is too slow for dropped), or, live,
// two V4L2 cameras (capture: devices, stream, limits; record: every pair also written into this
// sequence folder). `stop` (a signal's flag) ends a paced or live source.
struct SlamSource {
  std::string sequence;
  int max_frames = 0;
  bool realtime = false, live = false;
  capture::CaptureOptions capture;
  std::string record;
};
std::unique_ptr<FrameSource> open_slam_source(const SlamSource& source, std::atomic<bool>& stop);

// What `omni3d slam` writes: `out` (trajectory.tum, map.ply, frames.csv, timing.json and
// summary.json, through a staging folder), and the map folder `save_map` when not empty
// (slam_map_file.h; `features`: the detector's name). `localised`: the run tracked in a --map.
struct SlamOutputs {
  std::string out, save_map, features;
  bool localised = false;
  bool quiet = false;  // no progress line
};

// `omni3d slam` from the opened source on: the SLAM with its progress line on stderr, the
// outputs, the summary line on `log`. A live source's device failure is rethrown once the outputs
// are written; then a run that tracked too few frames (tracking_failure) is an EstimationError.
void run_slam_to_folder(const SlamSource& from, FrameSource& source, const StereoRig& rig,
                        const SequenceSlamOptions& options, const SlamOutputs& outputs,
                        std::ostream& log);

// `omni3d slam` after its flags: every output was checked (io/output_path.h) before this runs.
struct SlamCommandOptions {
  SlamSource source;
  std::string stereo_calib;           // STEREO_CALIB.yaml; empty: the sequence's own
  std::string calib_low, calib_high;  // a sensor's CALIB.yaml replacing the rig's; empty: none
  std::string odometry;               // the motion prior; empty: the sequence's odometry.tum
  bool no_odometry = false;           // vision alone
  // The odometry noise given on the command line, each replacing the file's; < 0: not given.
  double distance_sigma_per_m = -1, heading_sigma_per_m = -1, heading_sigma_per_rad = -1,
         out_of_plane_sigma_per_m = -1;
  std::string map;           // a --save-map folder to localise in; empty: mapping
  SequenceSlamOptions slam;  // its odometry and fixed_map are read here
  SlamOutputs outputs;
};

// The rig: the stereo calibration file (`stereo_calib`, else the sequence's stereo_calib.yaml;
// FlagError naming --stereo-calib when there is none), each sensor replaced by its calibration
// file when given, which must be of the sequence's first pair's size (InputError naming it).
StereoRig read_slam_rig(const SlamCommandOptions& options);

// The motion prior: `odometry`, else the sequence's odometry.tum (none live, nor with
// no_odometry), its noise overridden by the sigmas given.
std::optional<Odometry> read_slam_odometry(const SlamCommandOptions& options);

// The rig, the odometry and the map read (in that order), the source opened (a live capture
// starts there; `stop`: a signal's flag), then run_slam_to_folder.
void run_slam_command(SlamCommandOptions options, std::atomic<bool>& stop, std::ostream& log);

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

}  // namespace omni3d::pipelines
