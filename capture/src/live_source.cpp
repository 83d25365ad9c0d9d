#include "omni3d/capture/live_source.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <utility>

namespace omni3d::capture {

// The newest pair that the capture gave and the consumer has not taken yet; a pair that comes
// before the previous one was taken overtakes it.
class LivePairSource::Slot : public PairSink {
 public:
  bool push(FramePair pair) override {
    std::lock_guard<std::mutex> lock(mutex_);
    overtaken_ += newest_.has_value();
    newest_ = std::move(pair);
    newest_index_ = pushed_++;
    ready_.notify_one();
    return true;
  }
  std::string error() const override { return {}; }
  int written() const override { return 0; }

  void end() {
    std::lock_guard<std::mutex> lock(mutex_);
    ended_ = true;
    ready_.notify_one();
  }

  // Waits for a pair or the end; false at the end. `overtaken`: pairs dropped since last time.
  bool take(FramePair* pair, int* index, int* overtaken) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [this] { return newest_.has_value() || ended_; });
    if (!newest_) return false;
    *pair = std::move(*newest_);
    newest_.reset();
    *index = newest_index_;
    *overtaken = std::exchange(overtaken_, 0);
    return true;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::optional<FramePair> newest_;
  int newest_index_ = 0, pushed_ = 0, overtaken_ = 0;
  bool ended_ = false;
};

LivePairSource::LivePairSource(CaptureOptions options, std::filesystem::path record,
                               std::atomic<bool>& stop)
    : slot_(std::make_unique<Slot>()), stop_(stop) {
  options.progress = false;  // the consumer shows its own
  thread_ = std::thread([this, options = std::move(options), record = std::move(record)] {
    try {
      report_ = capture_stereo(options, record, stop_, slot_.get());
    } catch (...) {
      failure_ = std::current_exception();
    }
    slot_->end();  // after report_ and failure_: take() then sees them
  });
}

LivePairSource::~LivePairSource() {
  if (!thread_.joinable()) return;
  stop_ = true;
  thread_.join();
}

std::optional<SourceFrame> LivePairSource::next() {
  FramePair pair;
  int index = 0, overtaken = 0;
  if (!slot_->take(&pair, &index, &overtaken)) {
    if (counts_.delivered == 0 && failure_) std::rethrow_exception(failure_);
    return std::nullopt;
  }
  counts_.late += overtaken;
  counts_.dropped += overtaken;
  ++counts_.delivered;
  SourceFrame frame;
  frame.index = index;
  frame.t_ns = pair.low.t_ns;
  frame.low = std::move(pair.low.image);
  frame.high = std::move(pair.high.image);
  return frame;
}

CaptureReport LivePairSource::finish() {
  if (thread_.joinable()) thread_.join();
  if (failure_) std::rethrow_exception(failure_);
  return report_;
}

std::optional<SourceFrame> LiveCameraSource::next() {
  Frame frame = camera_.next(std::chrono::milliseconds(stall_ms_));
  int index = seen_++;
  while (std::optional<Frame> newer = camera_.try_next()) {
    frame = std::move(*newer);
    index = seen_++;
    ++counts_.late;
    ++counts_.dropped;
  }
  ++counts_.delivered;
  SourceFrame out;
  out.index = index;
  out.t_ns = frame.t_ns;
  out.low = std::move(frame.image);
  return out;
}

}  // namespace omni3d::capture
