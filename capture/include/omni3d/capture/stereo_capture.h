#pragma once
// Stereo capture into a sequence folder (io/SEQUENCE.md): two V4l2Devices streaming, frames
// paired by nearest time stamp (NearestPairer), each pair written atomically by a SequenceWriter
// on a writer thread, capture.json (devices, per-pair skew, drops, losses) written at the end,
// also when a device fails mid-stream (then the DeviceError is rethrown after it).
//
//   CaptureOptions options;
//   options.low_device = "/dev/video0"; options.high_device = "/dev/video2"; options.frames = 300;
//   std::atomic<bool> stop{false};                       // set by SIGINT / SIGTERM
//   const CaptureReport report = capture_stereo(options, "seq", stop);
#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "omni3d/capture/pairing.h"
#include "omni3d/capture/v4l2_device.h"

namespace omni3d::capture {

struct CaptureOptions {
  std::string low_device, high_device;  // cam0, cam1
  StreamSettings stream;
  int frames = 0;              // stop after this many pairs (0: no limit)
  double duration_s = 0;       // stop after this long (0: no limit)
  double max_skew_ms = -1;     // pairs beyond it are dropped; < 0: half a frame period
  int stall_ms = 2000;         // a device with no frame for this long has stalled
  int png_compression = 1;     // zlib level of the images (1 keeps up with two 1280x1024 streams)
  int max_queued_pairs = 120;  // pairs waiting for the writer; beyond, pairs are lost (counted)
  bool progress = true;        // a progress line on stderr when it is a terminal
};

struct PairRecord {
  std::int64_t t_ns = 0, high_t_ns = 0;
  std::uint32_t low_sequence = 0, high_sequence = 0;
};

struct CaptureReport {
  PairingCounts pairing;
  int received[2] = {0, 0};  // frames dequeued per camera
  int lost[2] = {0, 0};      // frames the driver dropped (gaps in its sequence numbers)
  int lost_to_writer = 0;    // pairs not written because the writer's queue was full
  int written = 0;           // pairs listed in the sequence
  double mean_abs_skew_ms = 0, max_abs_skew_ms = 0;
  double wall_s = 0;
  double cpu_s = 0;        // the whole process (capture loop, decoding, PNG writing)
  double loop_cpu_s = 0;   // the capture thread alone (poll, ioctls, decoding, pairing)
  std::string stopped_by;  // "frames", "duration", "signal", or the error
  std::vector<PairRecord> pairs;
};

CaptureReport capture_stereo(const CaptureOptions& options, const std::filesystem::path& out,
                             const std::atomic<bool>& stop);

// capture.json's content (also written by capture_stereo).
nlohmann::json capture_json(const CaptureOptions& options, const CaptureReport& report,
                            const std::vector<const V4l2Device*>& devices);

}  // namespace omni3d::capture
