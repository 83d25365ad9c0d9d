// for_each_index_in_parallel: every item once, results by index, and on failure the error that a
// run on one thread gives (the lowest failing index), even when a later item fails first.
// run_pipelined: see its tests below (two stages, then three).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "omni3d/io/error.h"
#include "omni3d/io/parallel.h"

namespace omni3d {
namespace {

TEST(ParallelIndex, EveryItemRunsOnceOnAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<int> runs(50, 0);
    for_each_index_in_parallel(runs.size(), threads, [&](size_t i) { runs[i] += 1; });
    EXPECT_EQ(runs, std::vector<int>(50, 1)) << threads;
  }
  for_each_index_in_parallel(0, 2, [](size_t) { FAIL() << "no items, no call"; });
}

TEST(ParallelIndex, OnOneThreadNothingStartsAfterAFailure) {
  std::vector<int> runs(6, 0);
  EXPECT_THROW(for_each_index_in_parallel(runs.size(), 1,
                                          [&](size_t i) {
                                            runs[i] = 1;
                                            if (i == 2) throw EstimationError("2");
                                          }),
               EstimationError);
  EXPECT_EQ(runs, (std::vector<int>{1, 1, 1, 0, 0, 0}));
}

// The work of the "lowest failing item" tests: item 1 fails only once item 3 has failed (waiting at
// most 10 s, so that a machine that cannot start a second thread does not hang), item 3 at once.
void fail_one_after_three(std::size_t item, std::atomic<bool>& three_failed) {
  if (item == 1) {
    for (int k = 0; k < 10000 && !three_failed; ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    throw EstimationError("1");
  }
  if (item == 3) {
    three_failed = true;
    throw EstimationError("3");
  }
}

// Item 1 fails only after item 3 has failed (on the other thread): the error is still item 1's.
TEST(ParallelIndex, TheLowestFailingIndexIsRethrownOnTwoThreads) {
  std::atomic<bool> three_failed{false};
  try {
    for_each_index_in_parallel(6, 2, [&](size_t i) { fail_one_after_three(i, three_failed); });
    FAIL() << "no error";
  } catch (const EstimationError& e) {
    EXPECT_STREQ(e.what(), "1");
  }
  EXPECT_TRUE(three_failed) << "items 1 and 3 ran at once";
}

TEST(ParallelIndex, TooManyThreadsIsBadInput) {
  EXPECT_THROW(for_each_index_in_parallel(1, 1 << 20, [](size_t) {}), InputError);
}

// run_pipelined: the items of a run on one thread, in order, with the producer up to `ahead` items
// ahead of the consumer, and each stage's error where a run on one thread meets it.
std::vector<int> pipelined_run(int count, bool two_threads, std::size_t ahead) {
  std::vector<int> consumed;
  int next = 0;
  run_pipelined<int>(
      [&]() -> std::optional<int> {
        if (next == count) return std::nullopt;
        return next++ * 10;
      },
      [&](int& item) { consumed.push_back(item); }, two_threads, ahead);
  return consumed;
}

TEST(Pipelined, GivesTheItemsOfARunOnOneThreadInOrder) {
  const std::vector<int> one_thread = pipelined_run(40, false, 1);
  ASSERT_EQ(one_thread.size(), 40u);
  for (std::size_t ahead : {0u, 1u, 2u, 5u}) {
    EXPECT_EQ(pipelined_run(40, true, ahead), one_thread) << ahead;
  }
  EXPECT_TRUE(pipelined_run(0, true, 2).empty());
}

TEST(Pipelined, ProducesUpToAheadItemsWhileOneIsConsumed) {
  for (std::size_t ahead : {1u, 3u}) {
    std::atomic<int> produced{0}, consumed{0};
    std::atomic<bool> too_far{false};
    bool went_ahead = true;
    run_pipelined<int>(
        [&]() -> std::optional<int> {
          const int k = produced.load();
          if (k == 12) return std::nullopt;
          // Item k starts only once item k - ahead has been taken, so every item before it is done.
          if (consumed.load() < k - static_cast<int>(ahead)) too_far = true;
          return produced++;
        },
        [&](int& item) {
          struct Done {
            std::atomic<int>& count;
            ~Done() { ++count; }
          } done{consumed};
          if (item != 0) return;
          // The first item is held until the producer has made `ahead` more (or 10 s pass).
          const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
          while (produced.load() < 1 + static_cast<int>(ahead) &&
                 std::chrono::steady_clock::now() < give_up) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          }
          went_ahead = produced.load() == 1 + static_cast<int>(ahead);
        },
        true, ahead);
    EXPECT_TRUE(went_ahead) << ahead;
    EXPECT_FALSE(too_far) << ahead;
    EXPECT_EQ(consumed.load(), 12);
  }
}

TEST(Pipelined, AProducerErrorIsRethrownWhereItsItemWouldBeConsumed) {
  std::vector<int> consumed;
  int next = 0;
  const auto produce = [&]() -> std::optional<int> {
    if (next == 3) throw EstimationError("item 3");
    return next++;
  };
  EXPECT_THROW(run_pipelined<int>(
                   produce, [&](int& i) { consumed.push_back(i); }, true, 2),
               EstimationError);
  EXPECT_EQ(consumed, (std::vector<int>{0, 1, 2}));
}

TEST(Pipelined, AConsumerErrorStopsTheProducer) {
  std::atomic<int> produced{0};
  const auto produce = [&]() -> std::optional<int> { return produced++; };  // endless
  EXPECT_THROW(run_pipelined<int>(
                   produce,
                   [](int& i) {
                     if (i == 4) throw EstimationError("item 4");
                   },
                   true, 2),
               EstimationError);
  // Items 5 and 6 at most were made ahead of item 4 (and one more may have been under way).
  EXPECT_LE(produced.load(), 8);
}

// The three-stage run_pipelined: take() in order and one at a time, prepare() of up to `workers`
// items at once, consume() in order; the items and the errors of a run on one thread.
std::vector<int> three_stage_run(int count, int workers, std::size_t ahead, bool threaded) {
  std::vector<int> consumed;
  int next = 0;
  run_pipelined<int>(
      [&]() -> std::optional<int> {
        if (next == count) return std::nullopt;
        return next++;
      },
      [](int& item) {
        // Items finish out of order: the even ones wait a little.
        if (item % 2 == 0) std::this_thread::sleep_for(std::chrono::microseconds(100));
        item = item * 10 + 1;
      },
      [&](int& item) { consumed.push_back(item); }, workers, ahead, threaded);
  return consumed;
}

TEST(Pipelined, ThreeStagesGiveTheItemsOfARunOnOneThreadInOrder) {
  const std::vector<int> one_thread = three_stage_run(30, 1, 1, false);
  ASSERT_EQ(one_thread.size(), 30u);
  EXPECT_EQ(one_thread.front(), 1);
  EXPECT_EQ(one_thread.back(), 291);
  for (int workers : {0, 1, 2, 3}) {
    for (std::size_t ahead : {1u, 2u, 4u}) {
      EXPECT_EQ(three_stage_run(30, workers, ahead, true), one_thread) << workers << " " << ahead;
    }
  }
  EXPECT_TRUE(three_stage_run(0, 2, 4, true).empty());
}

// The most calls under way at once of a stage, and whether take() ran out of order.
struct StageCounts {
  std::atomic<int> taking{0}, most_taking{0}, preparing{0}, most_preparing{0};
  std::atomic<int> taken{0}, consumed{0};
  std::atomic<bool> too_far{false};
  static void enter(std::atomic<int>& now, std::atomic<int>& most) {
    const int n = ++now;
    for (int m = most.load(); n > m && !most.compare_exchange_weak(m, n);) {
    }
  }
};

TEST(Pipelined, TakesOneAtATimeAndPreparesUpToWorkersAtOnce) {
  for (int workers : {1, 2, 3}) {
    StageCounts c;
    const std::size_t ahead = 4;
    run_pipelined<int>(
        [&]() -> std::optional<int> {
          StageCounts::enter(c.taking, c.most_taking);
          const int k = c.taken.load();
          if (c.consumed.load() < k - static_cast<int>(ahead)) c.too_far = true;
          std::this_thread::sleep_for(std::chrono::microseconds(200));
          --c.taking;
          if (k == 24) return std::nullopt;
          return c.taken++;
        },
        [&](int&) {
          StageCounts::enter(c.preparing, c.most_preparing);
          // Held until `workers` items are being prepared at once (or 10 s pass).
          const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
          while (c.most_preparing.load() < workers && std::chrono::steady_clock::now() < give_up) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          }
          --c.preparing;
        },
        [&](int& item) {
          EXPECT_EQ(item, c.consumed.load());
          ++c.consumed;
        },
        workers, ahead);
    EXPECT_EQ(c.consumed.load(), 24) << workers;
    EXPECT_EQ(c.most_taking.load(), 1) << workers;
    EXPECT_EQ(c.most_preparing.load(), workers);
    EXPECT_FALSE(c.too_far) << workers;
  }
}

// Item 1's prepare() fails only after item 3's has failed (on another worker): the items before 1
// are consumed, and the error is item 1's, as on one thread.
TEST(Pipelined, ThePrepareErrorOfTheFirstFailingItemIsRethrownWhereItWouldBeConsumed) {
  std::atomic<bool> three_failed{false};
  std::vector<int> consumed;
  int next = 0;
  try {
    run_pipelined<int>([&]() -> std::optional<int> { return next++; },  // endless
                       [&](int& item) { fail_one_after_three(item, three_failed); },
                       [&](int& item) { consumed.push_back(item); }, 4, 4);
    FAIL() << "no error";
  } catch (const EstimationError& e) {
    EXPECT_STREQ(e.what(), "1");
  }
  EXPECT_EQ(consumed, std::vector<int>{0});
  EXPECT_LE(next, 6);  // nothing taken beyond `ahead` items past the one being consumed
}

TEST(Pipelined, ATakeErrorEndsTheItemsWhereItsItemWouldBeConsumed) {
  for (int workers : {1, 2}) {
    std::vector<int> consumed;
    int next = 0;
    EXPECT_THROW(run_pipelined<int>(
                     [&]() -> std::optional<int> {
                       if (next == 5) throw EstimationError("item 5");
                       return next++;
                     },
                     [](int&) {}, [&](int& i) { consumed.push_back(i); }, workers, 3),
                 EstimationError);
    EXPECT_EQ(consumed, (std::vector<int>{0, 1, 2, 3, 4})) << workers;
  }
}

TEST(Pipelined, AConsumerErrorStopsTakingWithThreeStages) {
  std::atomic<int> taken{0};
  EXPECT_THROW(run_pipelined<int>([&]() -> std::optional<int> { return taken++; },  // endless
                                  [](int&) {},
                                  [](int& i) {
                                    if (i == 4) throw EstimationError("item 4");
                                  },
                                  2, 3),
               EstimationError);
  // Items 5, 6 and 7 at most were taken while item 4 was consumed.
  EXPECT_LE(taken.load(), 8);
}

}  // namespace
}  // namespace omni3d
