#include "omni3d/capture/pairing.h"

#include <cstdlib>
#include <stdexcept>

namespace omni3d::capture {

namespace {

// Index of the frame of `queue` nearest to t (the earlier one on a tie), or -1 when undecided:
// no frame at or after t yet and the stream goes on.
int nearest(const std::deque<Frame>& queue, std::int64_t t, bool finished) {
  int best = -1;
  for (size_t i = 0; i < queue.size(); ++i) {
    if (best < 0 || std::llabs(queue[i].t_ns - t) < std::llabs(queue[best].t_ns - t)) {
      best = static_cast<int>(i);
    }
    if (queue[i].t_ns >= t) return best;
  }
  return finished ? best : -1;
}

}  // namespace

void NearestPairer::push(int camera, Frame frame) {
  const int c = camera == 0 ? 0 : 1;
  if (last_t_ns_[c] && frame.t_ns <= *last_t_ns_[c]) {
    throw std::invalid_argument("NearestPairer: time stamps of a camera must increase");
  }
  last_t_ns_[c] = frame.t_ns;
  queue_[c].push_back(std::move(frame));
}

std::optional<FramePair> NearestPairer::pop() {
  std::deque<Frame>& low = queue_[0];
  std::deque<Frame>& high = queue_[1];
  while (!low.empty() && !high.empty()) {
    const int h = nearest(high, low.front().t_ns, finished_);
    if (h < 0) return std::nullopt;
    const int l = nearest(low, high[h].t_ns, finished_);
    if (l < 0) return std::nullopt;
    if (l != 0) {  // the high frame is nearer a later low frame: this low frame has no partner
      low.pop_front();
      ++counts_.unmatched_low;
      continue;
    }
    counts_.unmatched_high += h;  // high frames before the partner are nearer no low frame
    FramePair pair{std::move(low.front()), std::move(high[h]), 0};
    pair.skew_ns = pair.high.t_ns - pair.low.t_ns;
    low.pop_front();
    high.erase(high.begin(), high.begin() + h + 1);
    if (std::llabs(pair.skew_ns) > max_skew_ns_) {
      ++counts_.dropped_skew;
      continue;
    }
    ++counts_.pairs;
    return pair;
  }
  if (finished_) {
    counts_.unmatched_low += static_cast<int>(low.size());
    counts_.unmatched_high += static_cast<int>(high.size());
    low.clear();
    high.clear();
  }
  return std::nullopt;
}

}  // namespace omni3d::capture
