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
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "omni3d/capture/pairing.h"
#include "omni3d/capture/v4l2_device.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/sequence.h"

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

// Where the capture loop's pairs go.
class PairSink {
 public:
  virtual ~PairSink() = default;
  virtual bool push(FramePair pair) = 0;  // false: the pair is lost (counted)
  virtual std::string error() const = 0;  // not empty: writing failed, the capture stops
  virtual int written() const = 0;        // pairs on disk so far
};

// Pairs written into a sequence folder on a thread of their own, so that the capture loop queues
// the drivers' buffers again at once. The sequence is built in a staging folder
// (io/atomic_file.h) that takes the output's name once the first pair is in it: until then the
// previous output (or nothing) stays, and from then on a kill leaves a sequence whose every
// listed pair is complete. The first write error stops the writing and is reported by error().
class PairWriter : public PairSink {
 public:
  PairWriter(const std::filesystem::path& out, int png_compression, int capacity);
  ~PairWriter() override;
  PairWriter(const PairWriter&) = delete;
  PairWriter& operator=(const PairWriter&) = delete;

  bool push(FramePair pair) override;  // false when the queue is full or writing has failed
  void close();                        // writes what is queued, then stops
  std::string error() const override;
  int written() const override { return static_cast<int>(sequence_.size()); }
  // The output folder, once it holds a pair (after close()); empty when nothing was written.
  std::filesystem::path folder() const;

 private:
  void add(const FramePair& pair);
  void run();

  StagingDir staging_;
  SequenceWriter sequence_;
  int capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<FramePair> queue_;
  std::string error_;
  bool closing_ = false, committed_ = false;
  std::thread thread_;
};

// The capture loop on two streaming devices (low, high): pairs into `sink` until `stop`,
// options.frames pairs or options.duration_s; returns why it stopped ("signal", "frames",
// "duration", "write failed: ..."); a DeviceError propagates.
std::string run_capture_loop(const CaptureOptions& options, V4l2Device* const devices[2],
                             PairSink& sink, CaptureReport& report, const std::atomic<bool>& stop);

// `out` empty: nothing is recorded (the pairs go to `tap` only). `tap` (optional) is given every
// pair as it comes, whether or not it is written (live SLAM reads them).
CaptureReport capture_stereo(const CaptureOptions& options, const std::filesystem::path& out,
                             const std::atomic<bool>& stop, PairSink* tap = nullptr);

// capture.json's content (also written by capture_stereo).
nlohmann::json capture_json(const CaptureOptions& options, const CaptureReport& report,
                            const std::vector<const V4l2Device*>& devices);

}  // namespace omni3d::capture
