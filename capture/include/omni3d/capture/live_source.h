#pragma once
// A live stereo pair of V4L2 cameras as a FrameSource (io/frame_source.h): the capture of
// capture_stereo (pairing by nearest time stamp, --max-skew, recording into a sequence folder
// when asked) runs on a thread of its own, and next() gives the newest pair that came since the
// last call. Pairs that came meanwhile are overtaken: late and dropped, as at a live tracker (they
// are recorded all the same). The source ends on `stop` (a signal), options.frames pairs or
// options.duration_s, or a device's failure.
//
//   LivePairSource live(options, "rec", stop);   // "" records nothing
//   SequenceSlamResult r = pipelines::run_source_slam(live, rig, {});  // pipelines/slam.h
//   const CaptureReport report = live.finish();  // rethrows a DeviceError, after r is safe
#include <atomic>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include "omni3d/capture/stereo_capture.h"
#include "omni3d/io/frame_source.h"

namespace omni3d::capture {

class LivePairSource : public FrameSource {
 public:
  // `record` empty: nothing is written. The devices are opened on the capture thread: a device
  // that cannot be opened is thrown by the first next(). `stop` ends the capture (the destructor
  // sets it when the capture is still running).
  LivePairSource(CaptureOptions options, std::filesystem::path record, std::atomic<bool>& stop);
  ~LivePairSource() override;
  LivePairSource(const LivePairSource&) = delete;
  LivePairSource& operator=(const LivePairSource&) = delete;

  // Waits for a pair newer than the last one given; nullopt when the capture has ended. The
  // capture's DeviceError is thrown here when no pair was given before it, else by finish().
  std::optional<SourceFrame> next() override;
  int size() const override { return 0; }
  std::filesystem::path mask_dir() const override { return {}; }
  const SourceCounts& counts() const override { return counts_; }

  // Waits for the capture to end (it ends by itself on its limits, else stop it first), then
  // rethrows its failure if it failed; returns its report.
  CaptureReport finish();

 private:
  class Slot;  // the newest pair, shared with the capture thread
  std::unique_ptr<Slot> slot_;
  std::atomic<bool>& stop_;
  CaptureReport report_;
  std::exception_ptr failure_;
  SourceCounts counts_;
  std::thread thread_;
};

// One live V4L2 camera as a mono FrameSource (the frames in `low`): next() waits for a frame and
// gives the newest one ready; the older ones queued behind it are dropped and counted. A stall
// (no frame for stall_ms) or another device failure is thrown as a DeviceError.
class LiveCameraSource : public FrameSource {
 public:
  LiveCameraSource(const std::string& device, const StreamSettings& settings, int stall_ms)
      : camera_(device, settings), stall_ms_(stall_ms) {}
  std::optional<SourceFrame> next() override;
  int size() const override { return 0; }
  std::filesystem::path mask_dir() const override { return {}; }
  const SourceCounts& counts() const override { return counts_; }

 private:
  V4l2Device camera_;
  int stall_ms_;
  int seen_ = 0;
  SourceCounts counts_;
};

}  // namespace omni3d::capture
