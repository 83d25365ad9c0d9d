#include "omni3d/io/frame_source.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <thread>

#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {

class SteadyClock : public Clock {
 public:
  std::int64_t now_ns() override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  // In steps of at most 10 ms, the stop flag read between them: a signal handler can only set a
  // flag, and std::this_thread::sleep_until resumes its sleep after the handler has run.
  bool sleep_until_ns(std::int64_t t_ns, const std::atomic<bool>* stop) override {
    constexpr std::int64_t kStepNs = 10'000'000;
    for (std::int64_t now = now_ns(); now < t_ns; now = now_ns()) {
      if (stop != nullptr && *stop) return false;
      std::this_thread::sleep_for(std::chrono::nanoseconds(std::min(t_ns - now, kStepNs)));
    }
    return stop == nullptr || !*stop;
  }
};

}  // namespace

Clock& steady_clock() {
  static SteadyClock clock;
  return clock;
}

// start + (t - first), saturated: the stamps of a data.csv may span most of the int64 range.
std::int64_t RealtimePacer::due_ns(std::int64_t t_ns) const {
  const std::int64_t after = t_ns - first_t_ns_;  // >= 0: stamps increase
  return after > std::numeric_limits<std::int64_t>::max() - start_ns_
             ? std::numeric_limits<std::int64_t>::max()
             : start_ns_ + after;
}

RealtimePacer::Verdict RealtimePacer::pace(std::int64_t t_ns,
                                           std::optional<std::int64_t> next_t_ns) {
  if (stop_ != nullptr && *stop_) return Verdict::kStopped;
  const std::int64_t now = clock_.now_ns();
  if (!started_) {
    started_ = true;
    start_ns_ = now;
    first_t_ns_ = t_ns;
  }
  if (next_t_ns && now >= due_ns(*next_t_ns)) {
    return late_ == LateFrames::kDrop ? Verdict::kDropped : Verdict::kLate;
  }
  if (now < due_ns(t_ns) && !clock_.sleep_until_ns(due_ns(t_ns), stop_)) return Verdict::kStopped;
  return Verdict::kOnTime;
}

SequenceSource::SequenceSource(Sequence sequence, int max_frames,
                               std::unique_ptr<RealtimePacer> pacer)
    : sequence_(std::move(sequence)), pacer_(std::move(pacer)) {
  const int all = static_cast<int>(sequence_.frames.size());
  total_ = max_frames > 0 ? std::min(max_frames, all) : all;
}

std::optional<SourceFrame> SequenceSource::next() {
  for (; next_ < total_; ++next_) {
    const SequenceFrame& frame = sequence_.frames[next_];
    if (!pacer_) break;
    const std::optional<std::int64_t> next_t =
        next_ + 1 < total_ ? std::optional(sequence_.frames[next_ + 1].t_ns) : std::nullopt;
    const RealtimePacer::Verdict verdict = pacer_->pace(frame.t_ns, next_t);
    if (verdict == RealtimePacer::Verdict::kStopped) {
      counts_.stopped = true;
      total_ = next_;  // the source ends here
      return std::nullopt;
    }
    counts_.late += verdict != RealtimePacer::Verdict::kOnTime;
    if (verdict != RealtimePacer::Verdict::kDropped) break;
    ++counts_.dropped;
  }
  if (next_ >= total_) return std::nullopt;
  const SequenceFrame& frame = sequence_.frames[next_];
  SourceFrame out;
  out.index = next_++;
  out.t_ns = frame.t_ns;
  try {
    out.low = read_image(frame.low);
    if (!frame.high.empty()) out.high = read_image(frame.high);
  } catch (const InputError& e) {
    out.low = out.high = cv::Mat();
    out.unreadable = std::string("unreadable image: ") + e.what();
  }
  ++counts_.delivered;
  return out;
}

}  // namespace omni3d
