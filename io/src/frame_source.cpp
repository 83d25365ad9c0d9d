#include "omni3d/io/frame_source.h"

#include <algorithm>
#include <chrono>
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
  void sleep_until_ns(std::int64_t t_ns) override {
    std::this_thread::sleep_until(
        std::chrono::steady_clock::time_point(std::chrono::nanoseconds(t_ns)));
  }
};

}  // namespace

Clock& steady_clock() {
  static SteadyClock clock;
  return clock;
}

RealtimePacer::Verdict RealtimePacer::pace(std::int64_t t_ns,
                                           std::optional<std::int64_t> next_t_ns) {
  const std::int64_t now = clock_.now_ns();
  if (!started_) {
    started_ = true;
    start_ns_ = now;
    first_t_ns_ = t_ns;
  }
  if (next_t_ns && now >= due_ns(*next_t_ns)) {
    return late_ == LateFrames::kDrop ? Verdict::kDropped : Verdict::kLate;
  }
  if (now < due_ns(t_ns)) clock_.sleep_until_ns(due_ns(t_ns));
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
