#pragma once
// Frames of the two cameras paired by nearest time stamp: a low frame L and a high frame H make a
// pair when each is the other's nearest (H the nearest high frame to L, L the nearest low frame to
// H). Pairs whose skew exceeds max_skew are dropped and counted; frames left without a partner
// are counted as unmatched. Decisions wait for a frame on the far side of each candidate, so a
// pair is final once it comes out; finish() decides the rest at the end of the stream.
//
//   NearestPairer pairer(5'000'000);                  // 5 ms
//   pairer.push(0, low_frame); pairer.push(1, high_frame);
//   while (auto pair = pairer.pop()) write(*pair);
#include <cstdint>
#include <deque>
#include <optional>

#include "omni3d/capture/v4l2_device.h"

namespace omni3d::capture {

struct FramePair {
  Frame low, high;
  std::int64_t skew_ns = 0;  // high.t_ns - low.t_ns
};

struct PairingCounts {
  int pairs = 0;           // pairs that came out
  int dropped_skew = 0;    // mutual nearest, but |skew| > max_skew
  int unmatched_low = 0;   // low frames without a partner
  int unmatched_high = 0;  // high frames without a partner
};

class NearestPairer {
 public:
  explicit NearestPairer(std::int64_t max_skew_ns) : max_skew_ns_(max_skew_ns) {}

  // camera 0 = low, 1 = high; time stamps of one camera must increase.
  void push(int camera, Frame frame);
  // The next decided pair, or nullopt when none is decided yet.
  std::optional<FramePair> pop();
  // The end of the stream: decide what is left (pop() then drains it).
  void finish() { finished_ = true; }

  const PairingCounts& counts() const { return counts_; }

 private:
  std::int64_t max_skew_ns_;
  std::deque<Frame> queue_[2];
  std::optional<std::int64_t> last_t_ns_[2];
  PairingCounts counts_;
  bool finished_ = false;
};

}  // namespace omni3d::capture
