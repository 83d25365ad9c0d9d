#pragma once
// omni3d calibrate --live: views of a board from one V4L2 camera (or, with --sequence SEQ
// --realtime, from a sequence replayed at its recorded rate), kept when they add coverage of
// the image disc or a new board orientation (ViewCoverage), a calibration every few kept views
// for the progress line (views kept/seen, coverage, the std devs of xi and gamma from the
// calibration's covariance); it stops when both std devs are under their targets, after
// --max-views, --frames or --duration, or on SIGINT/SIGTERM. The kept views are saved as a mono
// sequence folder (io/SEQUENCE.md), from which `calibrate --sequence` makes the calibration: the
// result of the live run is that of the offline rerun by construction.
//
//   LiveViews views(views_out);   // --views-out, else a temporary folder
//   views.collect(*open_live_calibration_source("", options.capture, stop), 0, options, board,
//                 stop);
//   ... calibrate views.path() as `calibrate --sequence` would ...
//   views.remove();               // the temporary folder (also removed if the calibration throws)
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>

#include "omni3d/board/board.h"
#include "omni3d/capture/stereo_capture.h"
#include "omni3d/io/frame_source.h"

namespace omni3d::pipelines {

struct LiveCalibrationOptions {
  capture::CaptureOptions capture;  // low_device: the camera; stream; frames; duration_s
  double target_xi_std = 0, target_gamma_std = 0;  // 0: no target
  int max_views = 0;                               // 0: no limit
  int recalibrate_every = 3;                       // kept views between two calibrations
  bool mirror_reflection = true;
};

// The frames `calibrate --live` keeps views from: `realtime_sequence`, when not empty, replayed at
// its recorded rate (--sequence --realtime: frames that come while the detector is busy are
// dropped; `stop` ends the replay), else the camera `capture.low_device` with its stream settings.
std::unique_ptr<FrameSource> open_live_calibration_source(const std::string& realtime_sequence,
                                                          const capture::CaptureOptions& capture,
                                                          const std::atomic<bool>& stop);

// The frames of `camera` (0: the source's low images, 1: its high ones) until a stop; writes the
// kept views into `views_out` (a staging folder renamed in when complete). Throws
// EstimationError when no view was kept; a source's DeviceError propagates.
void collect_live_views(FrameSource& source, int camera, const LiveCalibrationOptions& options,
                        const BoardSpec& board, const std::filesystem::path& views_out,
                        const std::atomic<bool>& stop);

// The folder `calibrate --live` saves its views in: `views_out` when given (checked first as an
// output folder, io/output_path.h), else a temporary folder named by the process, removed by
// remove() or, once views were saved in it, when this goes out of scope (a failed calibration
// of them leaves nothing behind).
class LiveViews {
 public:
  explicit LiveViews(const std::string& views_out);
  ~LiveViews();
  LiveViews(const LiveViews&) = delete;
  LiveViews& operator=(const LiveViews&) = delete;

  // collect_live_views of `camera` (0 low, 1 high) from `source` (open_live_calibration_source)
  // into path().
  void collect(FrameSource& source, int camera, const LiveCalibrationOptions& options,
               const BoardSpec& board, const std::atomic<bool>& stop);
  const std::filesystem::path& path() const { return path_; }
  // The temporary folder, now (its errors thrown); nothing for a --views-out folder.
  void remove();

 private:
  std::filesystem::path path_;
  bool temporary_ = false;
  bool saved_ = false;
};

}  // namespace omni3d::pipelines
