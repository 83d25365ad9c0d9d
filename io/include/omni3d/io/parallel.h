#pragma once
// Work items on a few threads, with the results and the error of a run on one thread:
//
//   std::vector<Result> results(n);
//   for_each_index_in_parallel(n, threads, [&](size_t i) { results[i] = compute(i); });
//
// Work that stores item i's result at index i, and shares nothing else, therefore gives the same
// results, and the same error, for any thread count.
#include <cstddef>
#include <functional>
#include <future>
#include <optional>

namespace omni3d {

// Runs work(i) for every i in [0, count), each once, on the calling thread and up to
// `threads` - 1 others; items start in index order. Once an item has thrown no further item
// starts, and when the running ones have ended the exception of the lowest index is rethrown:
// every item before it has run, so it is the one that a run on one thread throws. `threads` above
// limits::kMaxThreads is an InputError (--threads); below 1 counts as 1.
void for_each_index_in_parallel(size_t count, int threads, const std::function<void(size_t)>& work);

// A two-stage pipeline: produce() makes item k + 1 on a second thread while consume(item k) runs
// on the calling thread, until produce() gives nullopt. produce() runs once at a time and in
// order, and so does consume(): the results are those of produce() and consume() taken in turn
// on one thread, when consume() shares nothing with produce(). An exception of produce() is
// rethrown where its item would have been consumed; one of consume() propagates once the item
// being produced is done. two_threads = false takes them in turn on the calling thread.
//
//   run_pipelined<Frame>([&] { return source.next(); }, [&](Frame& f) { track(f); });
template <typename Item>
void run_pipelined(const std::function<std::optional<Item>()>& produce,
                   const std::function<void(Item&)>& consume, bool two_threads = true) {
  if (!two_threads) {
    while (std::optional<Item> item = produce()) consume(*item);
    return;
  }
  std::future<std::optional<Item>> next = std::async(std::launch::async, produce);
  for (;;) {
    std::optional<Item> item = next.get();
    if (!item) return;
    next = std::async(std::launch::async, produce);
    consume(*item);
  }
}

}  // namespace omni3d
