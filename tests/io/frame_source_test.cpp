// Realtime replay (io/frame_source.h) on a fake clock: the schedule of the sleeps, which frames
// are late, and which a dropping source leaves out. No test here waits on a real clock.
#include "omni3d/io/frame_source.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include "sequence_frames.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;

// Time moves only when the pacer sleeps (to the time asked for) or the test says the consumer
// worked for a while. Every sleep is recorded.
class FakeClock : public Clock {
 public:
  explicit FakeClock(std::int64_t start) : now_(start) {}
  std::int64_t now_ns() override { return now_; }
  void sleep_until_ns(std::int64_t t_ns) override {
    EXPECT_GT(t_ns, now_) << "a sleep into the past";
    sleeps.push_back(t_ns);
    now_ = t_ns;
  }
  void work(std::int64_t ns) { now_ += ns; }
  std::vector<std::int64_t> sleeps;

 private:
  std::int64_t now_;
};

using Verdict = RealtimePacer::Verdict;
constexpr std::int64_t kStart = 1'000'000'000'000;  // the clock's epoch is arbitrary
constexpr std::int64_t kMs = 1'000'000;

TEST(RealtimePacer, AFastConsumerSleepsUntilEachRecordedTime) {
  FakeClock clock(kStart);
  RealtimePacer pacer(clock, LateFrames::kDrop);
  // Recorded at 5 s, 5.1 s, 5.3 s, 5.35 s: due 0, 100, 300, 350 ms after the first request.
  const std::vector<std::int64_t> t = {5000 * kMs, 5100 * kMs, 5300 * kMs, 5350 * kMs};
  for (size_t i = 0; i < t.size(); ++i) {
    const auto next = i + 1 < t.size() ? std::optional(t[i + 1]) : std::nullopt;
    EXPECT_EQ(pacer.pace(t[i], next), Verdict::kOnTime) << i;
    EXPECT_EQ(clock.now_ns(), kStart + (t[i] - t[0])) << "frame " << i << " delivered off time";
    clock.work(10 * kMs);
  }
  // The first frame is due at once; the others each need one sleep to their time.
  EXPECT_EQ(clock.sleeps, (std::vector<std::int64_t>{kStart + 100 * kMs, kStart + 300 * kMs,
                                                     kStart + 350 * kMs}));
}

TEST(RealtimePacer, AFrameOvertakenByTheNextIsLateAndDroppedOrDelivered) {
  for (const LateFrames policy : {LateFrames::kDrop, LateFrames::kDeliver}) {
    FakeClock clock(kStart);
    RealtimePacer pacer(clock, policy);
    const Verdict late = policy == LateFrames::kDrop ? Verdict::kDropped : Verdict::kLate;
    EXPECT_EQ(pacer.pace(0, 100 * kMs), Verdict::kOnTime);
    clock.work(250 * kMs);  // the consumer took 250 ms over frame 0: frame 1 (due 100) is overtaken
    EXPECT_EQ(pacer.pace(100 * kMs, 200 * kMs), late);
    EXPECT_TRUE(clock.sleeps.empty()) << "a late frame never waits";
    // Frame 2 (due 200, frame 3 due 300) is the newest at 250 ms: on time, at once.
    EXPECT_EQ(pacer.pace(200 * kMs, 300 * kMs), Verdict::kOnTime);
    EXPECT_TRUE(clock.sleeps.empty());
    // Frame 3 asked for exactly when due: on time. Frame 4 asked for exactly when frame 5 is
    // due: overtaken.
    clock.work(50 * kMs);
    EXPECT_EQ(pacer.pace(300 * kMs, 350 * kMs), Verdict::kOnTime);
    clock.work(100 * kMs);
    EXPECT_EQ(pacer.pace(350 * kMs, 400 * kMs), late);
    // The last frame is never late, however slow the consumer.
    clock.work(10'000 * kMs);
    EXPECT_EQ(pacer.pace(400 * kMs, std::nullopt), Verdict::kOnTime);
  }
}

fs::path stereo_sequence(const std::string& name, const std::vector<std::int64_t>& times) {
  const fs::path dir = fs::temp_directory_path() /
                       ("omni3d_frame_source_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  SequenceWriter out(dir, true);
  for (size_t i = 0; i < times.size(); ++i) {
    out.add(times[i], test_support::frame_image(static_cast<int>(i), 0),
            test_support::frame_image(static_cast<int>(i), 1));
  }
  return dir;
}

// The consumer takes `work_ms[k]` over the k-th frame it is given; returns the indices delivered.
std::vector<int> consume(SequenceSource& source, FakeClock& clock,
                         const std::vector<std::int64_t>& work_ms) {
  std::vector<int> delivered;
  while (std::optional<SourceFrame> f = source.next()) {
    EXPECT_FALSE(f->low.empty());
    EXPECT_FALSE(f->high.empty());
    EXPECT_TRUE(f->unreadable.empty()) << f->unreadable;
    clock.work(work_ms[delivered.size() % work_ms.size()] * kMs);
    delivered.push_back(f->index);
  }
  return delivered;
}

TEST(SequenceSource, DropsTheFramesASlowConsumerMissesAndCountsThem) {
  // Ten frames 100 ms apart; the consumer takes 30 ms, except 250 ms over frame 2.
  std::vector<std::int64_t> times;
  for (int i = 0; i < 10; ++i) times.push_back(2000 * kMs + i * 100 * kMs);
  const fs::path dir = stereo_sequence("drop", times);
  FakeClock clock(kStart);
  SequenceSource source(read_sequence(dir), 0,
                        std::make_unique<RealtimePacer>(clock, LateFrames::kDrop));
  EXPECT_EQ(source.size(), 10);
  // Frame 2 ends at 450 ms: frames 3 (due 300) is overtaken by 4 (due 400), which is delivered.
  EXPECT_EQ(consume(source, clock, {30, 30, 250, 30, 30, 30, 30, 30, 30}),
            (std::vector<int>{0, 1, 2, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(source.counts().delivered, 9);
  EXPECT_EQ(source.counts().late, 1);
  EXPECT_EQ(source.counts().dropped, 1);
  fs::remove_all(dir);
}

TEST(SequenceSource, WithoutAPacerOrWithTimeToSpareEveryFrameComesInOrder) {
  const fs::path dir = stereo_sequence("all", {10 * kMs, 20 * kMs, 40 * kMs, 80 * kMs});
  FakeClock clock(kStart);
  SequenceSource paced(read_sequence(dir), 0,
                       std::make_unique<RealtimePacer>(clock, LateFrames::kDrop));
  EXPECT_EQ(consume(paced, clock, {5}), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(paced.counts().late, 0);
  EXPECT_EQ(clock.sleeps,
            (std::vector<std::int64_t>{kStart + 10 * kMs, kStart + 30 * kMs, kStart + 70 * kMs}));
  FakeClock untouched(kStart);
  SequenceSource unpaced(read_sequence(dir), 3);  // the first three, as fast as taken
  EXPECT_EQ(consume(unpaced, untouched, {1000}), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(untouched.sleeps.empty());
  EXPECT_EQ(unpaced.mask_dir(), read_sequence(dir).dir);
  fs::remove_all(dir);
}

TEST(SequenceSource, ALateFrameIsDeliveredAndCountedWhenToldTo) {
  const fs::path dir = stereo_sequence("deliver", {kMs, 101 * kMs, 201 * kMs, 301 * kMs});
  FakeClock clock(kStart);
  SequenceSource source(read_sequence(dir), 0,
                        std::make_unique<RealtimePacer>(clock, LateFrames::kDeliver));
  // 250 ms over frame 0: frame 1 is overtaken by frame 2 but still delivered.
  EXPECT_EQ(consume(source, clock, {250, 10, 10, 10}), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(source.counts().late, 1);
  EXPECT_EQ(source.counts().dropped, 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace omni3d
