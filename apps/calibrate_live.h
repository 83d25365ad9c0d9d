#pragma once
// omni3d calibrate --live: views of a board from one V4L2 camera, kept when they add coverage of
// the image disc or a new board orientation (ViewCoverage), a calibration every few kept views
// for the progress line (views kept/seen, coverage, the std devs of xi and gamma from the
// calibration's covariance); it stops when both std devs are under their targets, after
// --max-views, --frames or --duration, or on SIGINT/SIGTERM. The kept views are saved as a mono
// sequence folder (io/SEQUENCE.md), from which `calibrate --sequence` makes the calibration: the
// result of the live run is that of the offline rerun by construction.
#include <atomic>
#include <filesystem>
#include <string>

#include "omni3d/calib/board.h"
#include "omni3d/capture/stereo_capture.h"

namespace omni3d::apps {

struct LiveCalibrationOptions {
  capture::CaptureOptions capture;  // low_device: the camera; stream; frames; duration_s
  double target_xi_std = 0, target_gamma_std = 0;  // 0: no target
  int max_views = 0;                               // 0: no limit
  int recalibrate_every = 3;                       // kept views between two calibrations
  bool mirror_reflection = true;
};

// Writes the kept views into `views_out` (a staging folder renamed in when complete); throws
// EstimationError when no view was kept, DeviceError for the camera.
void collect_live_views(const LiveCalibrationOptions& options, const BoardSpec& board,
                        const std::filesystem::path& views_out, const std::atomic<bool>& stop);

}  // namespace omni3d::apps
