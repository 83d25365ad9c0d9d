// Nearest-time-stamp pairing of the two cameras' frames, on synthetic time stamps.
#include "omni3d/capture/pairing.h"

#include <gtest/gtest.h>

#include <vector>

namespace omni3d::capture {
namespace {

constexpr std::int64_t kMs = 1'000'000;

Frame at(std::int64_t t_ns) {
  Frame f;
  f.t_ns = t_ns;
  return f;
}

// Pushes both streams in time order (as the capture loop does) and collects the pairs.
std::vector<FramePair> pair_all(NearestPairer& pairer, const std::vector<std::int64_t>& low,
                                const std::vector<std::int64_t>& high) {
  std::vector<FramePair> pairs;
  size_t i = 0, j = 0;
  auto drain = [&] {
    while (auto p = pairer.pop()) pairs.push_back(*p);
  };
  while (i < low.size() || j < high.size()) {
    if (j >= high.size() || (i < low.size() && low[i] <= high[j])) {
      pairer.push(0, at(low[i++]));
    } else {
      pairer.push(1, at(high[j++]));
    }
    drain();
  }
  pairer.finish();
  drain();
  return pairs;
}

TEST(NearestPairer, EqualRatesWithAnOffsetPairEveryFrameWithItsSkew) {
  std::vector<std::int64_t> low, high;
  for (int k = 0; k < 10; ++k) {
    low.push_back(1000 * kMs + k * 33 * kMs);
    high.push_back(1000 * kMs + k * 33 * kMs + 4 * kMs);
  }
  NearestPairer pairer(10 * kMs);
  const std::vector<FramePair> pairs = pair_all(pairer, low, high);
  ASSERT_EQ(pairs.size(), 10u);
  for (size_t k = 0; k < pairs.size(); ++k) {
    EXPECT_EQ(pairs[k].low.t_ns, low[k]);
    EXPECT_EQ(pairs[k].high.t_ns, high[k]);
    EXPECT_EQ(pairs[k].skew_ns, 4 * kMs);
  }
  EXPECT_EQ(pairer.counts().pairs, 10);
  EXPECT_EQ(pairer.counts().unmatched_low + pairer.counts().unmatched_high, 0);
}

TEST(NearestPairer, AMissingHighFrameLeavesItsLowFrameUnmatched) {
  const std::vector<std::int64_t> low = {0, 33 * kMs, 66 * kMs, 100 * kMs};
  const std::vector<std::int64_t> high = {5 * kMs, 38 * kMs, 105 * kMs};  // 71 ms lost
  NearestPairer pairer(10 * kMs);
  const std::vector<FramePair> pairs = pair_all(pairer, low, high);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[2].low.t_ns, 100 * kMs);
  EXPECT_EQ(pairs[2].high.t_ns, 105 * kMs);
  EXPECT_EQ(pairer.counts().unmatched_low, 1);
  EXPECT_EQ(pairer.counts().unmatched_high, 0);
}

TEST(NearestPairer, PairsBeyondTheMaximumSkewAreDroppedAndCounted) {
  const std::vector<std::int64_t> low = {0, 33 * kMs, 66 * kMs};
  const std::vector<std::int64_t> high = {2 * kMs, 45 * kMs, 68 * kMs};  // the second: 12 ms
  NearestPairer pairer(10 * kMs);
  const std::vector<FramePair> pairs = pair_all(pairer, low, high);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[1].low.t_ns, 66 * kMs);
  EXPECT_EQ(pairer.counts().dropped_skew, 1);
}

TEST(NearestPairer, AFasterCameraLeavesItsExtraFramesUnmatched) {
  std::vector<std::int64_t> low, high;
  for (int k = 0; k < 6; ++k) low.push_back(k * 40 * kMs);
  for (int k = 0; k < 12; ++k) high.push_back(k * 20 * kMs + kMs);
  NearestPairer pairer(5 * kMs);
  const std::vector<FramePair> pairs = pair_all(pairer, low, high);
  ASSERT_EQ(pairs.size(), 6u);
  for (const FramePair& p : pairs) EXPECT_EQ(p.skew_ns, kMs);
  EXPECT_EQ(pairer.counts().unmatched_high, 6);
}

TEST(NearestPairer, WaitsUntilAPairIsDecided) {
  NearestPairer pairer(10 * kMs);
  pairer.push(0, at(100 * kMs));
  pairer.push(1, at(90 * kMs));
  EXPECT_FALSE(pairer.pop());  // a high frame nearer 100 ms may still come
  pairer.push(1, at(99 * kMs));
  EXPECT_FALSE(pairer.pop());
  pairer.push(1, at(130 * kMs));
  const auto pair = pairer.pop();
  ASSERT_TRUE(pair);
  EXPECT_EQ(pair->high.t_ns, 99 * kMs);
  EXPECT_EQ(pairer.counts().unmatched_high, 1);
  EXPECT_THROW(pairer.push(0, at(50 * kMs)), std::invalid_argument);
}

}  // namespace
}  // namespace omni3d::capture
