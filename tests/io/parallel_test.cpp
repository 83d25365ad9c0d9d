// for_each_index_in_parallel: every item once, results by index, and on failure the error that a
// run on one thread gives (the lowest failing index), even when a later item fails first.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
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

// Item 1 fails only after item 3 has failed (on the other thread): the error is still item 1's.
TEST(ParallelIndex, TheLowestFailingIndexIsRethrownOnTwoThreads) {
  std::atomic<bool> three_failed{false};
  try {
    for_each_index_in_parallel(6, 2, [&](size_t i) {
      if (i == 1) {
        // Bounded, so that a machine that cannot start the second thread does not hang here.
        for (int k = 0; k < 10000 && !three_failed; ++k) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        throw EstimationError("1");
      }
      if (i == 3) {
        three_failed = true;
        throw EstimationError("3");
      }
    });
    FAIL() << "no error";
  } catch (const EstimationError& e) {
    EXPECT_STREQ(e.what(), "1");
  }
  EXPECT_TRUE(three_failed) << "items 1 and 3 ran at once";
}

TEST(ParallelIndex, TooManyThreadsIsBadInput) {
  EXPECT_THROW(for_each_index_in_parallel(1, 1 << 20, [](size_t) {}), InputError);
}

}  // namespace
}  // namespace omni3d
