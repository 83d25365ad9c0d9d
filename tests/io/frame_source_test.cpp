// Realtime replay (io/frame_source.h) on a fake clock: the schedule of the sleeps, which frames
// are late, and which a dropping source leaves out. No test here waits on a real clock.
#include "omni3d/io/frame_source.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <limits>
#include <thread>
#include <vector>

#include "sequence_frames.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;

// Time moves only when the pacer sleeps (to the time asked for) or the test says the consumer
// worked for a while. Every sleep is recorded. A signal at `signal_at_ns` sets the stop flag of
// a sleep that reaches that time, which then ends there.
class FakeClock : public Clock {
 public:
  explicit FakeClock(std::int64_t start) : now_(start) {}
  std::int64_t now_ns() override { return now_; }
  bool sleep_until_ns(std::int64_t t_ns, const std::atomic<bool>* stop) override {
    EXPECT_GT(t_ns, now_) << "a sleep into the past";
    sleeps.push_back(t_ns);
    if (signal && t_ns >= signal_at_ns) {
      *signal = true;
      now_ = signal_at_ns;
      EXPECT_EQ(stop, signal) << "the sleep does not watch the stop flag";
      return stop == nullptr;
    }
    now_ = t_ns;
    return true;
  }
  void work(std::int64_t ns) { now_ += ns; }
  std::vector<std::int64_t> sleeps;
  std::atomic<bool>* signal = nullptr;
  std::int64_t signal_at_ns = 0;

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

// Issue 22 item 5: a signal (the stop flag its handler sets) ends a realtime replay while it
// sleeps: the sleep returns at the signal, the frame it waited for is not delivered and the
// source ends, with the frames before it delivered.
TEST(SequenceSource, ASignalDuringASleepEndsTheReplayThere) {
  // Frames 1000 s apart: frame 1 is due 1000 s after frame 0; the signal comes 2 s in.
  const fs::path dir = stereo_sequence("signal", {0, 1000'000 * kMs, 2000'000 * kMs});
  FakeClock clock(kStart);
  std::atomic<bool> stop{false};
  clock.signal = &stop;
  clock.signal_at_ns = kStart + 2000 * kMs;
  SequenceSource source(read_sequence(dir), 0,
                        std::make_unique<RealtimePacer>(clock, LateFrames::kDrop, &stop));
  EXPECT_EQ(consume(source, clock, {10}), (std::vector<int>{0}));
  EXPECT_EQ(clock.now_ns(), kStart + 2000 * kMs) << "the sleep went on after the signal";
  EXPECT_EQ(clock.sleeps, (std::vector<std::int64_t>{kStart + 1000'000 * kMs}));
  EXPECT_TRUE(source.counts().stopped);
  EXPECT_EQ(source.counts().delivered, 1);
  EXPECT_FALSE(source.next()) << "a stopped source stays ended";
  fs::remove_all(dir);
}

TEST(RealtimePacer, AStopFlagSetBeforehandStopsWithoutSleeping) {
  FakeClock clock(kStart);
  std::atomic<bool> stop{true};
  RealtimePacer pacer(clock, LateFrames::kDrop, &stop);
  EXPECT_EQ(pacer.pace(0, 100 * kMs), RealtimePacer::Verdict::kStopped);
  EXPECT_TRUE(clock.sleeps.empty());
}

// Stamps that span most of the int64 range (a hostile data.csv) give a due time at the end of the
// clock's range, not one that wrapped into the past (which would deliver at once).
TEST(RealtimePacer, ADueTimeBeyondTheClocksRangeSaturates) {
  FakeClock clock(kStart);
  RealtimePacer pacer(clock, LateFrames::kDrop);
  const std::int64_t last = std::numeric_limits<std::int64_t>::max() - 5;
  EXPECT_EQ(pacer.pace(0, last), RealtimePacer::Verdict::kOnTime);
  EXPECT_EQ(pacer.pace(last, std::nullopt), RealtimePacer::Verdict::kOnTime);
  EXPECT_EQ(clock.sleeps, (std::vector<std::int64_t>{std::numeric_limits<std::int64_t>::max()}));
}

// The real clock: a sleep of an hour returns when another thread (as a signal handler would)
// sets the stop flag. Without the stop it would outlast ctest's timeout.
TEST(SteadyClock, ASleepReturnsWhenTheStopFlagIsSet) {
  std::atomic<bool> stop{false};
  std::thread signal([&stop] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    stop = true;
  });
  Clock& clock = steady_clock();
  EXPECT_FALSE(clock.sleep_until_ns(clock.now_ns() + 3600'000 * kMs, &stop));
  signal.join();
  EXPECT_TRUE(clock.sleep_until_ns(clock.now_ns() + kMs, nullptr));
}

}  // namespace
}  // namespace omni3d
