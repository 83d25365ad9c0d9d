#pragma once
// Where the frames of a stereo sequence come from, for the commands that consume them one by one
// (SLAM): a recorded sequence folder, as fast as possible or at its recorded rate, or a live pair
// of cameras (capture/). The consumer reads next() until it is empty and does not care which.
//
//   SequenceSource source(read_sequence("seq"), /*max_frames=*/0,
//                         std::make_unique<RealtimePacer>(steady_clock(), LateFrames::kDrop));
//   while (std::optional<SourceFrame> f = source.next()) track(f->t_ns, f->low, f->high);
//   source.counts();   // delivered, late, dropped
//
// Pacing (RealtimePacer): the first frame is due when it is asked for (t0 on the clock), frame k
// at t0 + (t_ns_k - t_ns_0). A consumer that asks early sleeps until the frame is due. A frame
// asked for when the next frame is already due has been overtaken, as a live camera's would be:
// it is late, and either delivered all the same (LateFrames::kDeliver) or dropped
// (LateFrames::kDrop, what a live tracker does: it goes on with the newest frame). A stop flag
// (set by a SIGINT / SIGTERM handler) wakes every sleep and ends the source: the frames before it
// are what the consumer gets, as when a live capture is stopped.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "omni3d/io/sequence.h"

namespace omni3d {

// A clock that can be waited on; tests inject a fake one (no timed unit tests).
class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t now_ns() = 0;
  // Sleeps until t_ns; returns false at once when `stop` (may be null) is or becomes true first.
  virtual bool sleep_until_ns(std::int64_t t_ns, const std::atomic<bool>* stop) = 0;
};

// std::chrono::steady_clock; a sleep looks at its stop flag every 10 ms.
Clock& steady_clock();

enum class LateFrames { kDeliver, kDrop };

class RealtimePacer {
 public:
  // `stop` (may be null) outlives the pacer.
  RealtimePacer(Clock& clock, LateFrames late, const std::atomic<bool>* stop = nullptr)
      : clock_(clock), late_(late), stop_(stop) {}

  enum class Verdict { kOnTime, kLate, kDropped, kStopped };
  // The frame stamped t_ns is asked for; next_t_ns is the following frame's stamp (nullopt for
  // the last frame, which is never late). Sleeps until the frame is due when it is early; a
  // dropped frame returns at once. Stamps must increase. kStopped: the stop flag was set before
  // or during the sleep (the frame is not delivered).
  Verdict pace(std::int64_t t_ns, std::optional<std::int64_t> next_t_ns);

  LateFrames late_frames() const { return late_; }

 private:
  std::int64_t due_ns(std::int64_t t_ns) const;

  Clock& clock_;
  LateFrames late_;
  const std::atomic<bool>* stop_;
  bool started_ = false;
  std::int64_t start_ns_ = 0, first_t_ns_ = 0;
};

struct SourceFrame {
  int index = 0;           // the frame's position in its source (dropped frames count)
  std::int64_t t_ns = 0;   // its time stamp (the low image's)
  cv::Mat low, high;       // as read_image returns them; empty when `unreadable` says why
  std::string unreadable;  // why an image could not be read (the frame is delivered all the same)
};

struct SourceCounts {
  int delivered = 0;
  int late = 0;          // frames the consumer was too slow for (delivered or dropped)
  int dropped = 0;       // late frames not delivered (LateFrames::kDrop)
  bool stopped = false;  // a stop flag ended the source before its last frame
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next frame, nullopt at the end of the source.
  virtual std::optional<SourceFrame> next() = 0;
  // How many frames the source holds, 0 when it is not known in advance (a live source).
  virtual int size() const = 0;
  // The folder whose mask_low.png / mask_high.png give the mirror discs; empty when none.
  virtual std::filesystem::path mask_dir() const = 0;
  virtual const SourceCounts& counts() const = 0;
};

// A recorded sequence folder (io/SEQUENCE.md), its first max_frames frames (0: all). Without a
// pacer the frames come as fast as the consumer takes them.
class SequenceSource : public FrameSource {
 public:
  SequenceSource(Sequence sequence, int max_frames = 0,
                 std::unique_ptr<RealtimePacer> pacer = nullptr);
  std::optional<SourceFrame> next() override;
  int size() const override { return total_; }
  std::filesystem::path mask_dir() const override { return sequence_.dir; }
  const SourceCounts& counts() const override { return counts_; }

 private:
  Sequence sequence_;
  int total_ = 0, next_ = 0;
  std::unique_ptr<RealtimePacer> pacer_;
  SourceCounts counts_;
};

}  // namespace omni3d
