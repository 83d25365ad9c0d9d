#pragma once
// Work items on a few threads, with the results and the error of a run on one thread:
//
//   std::vector<Result> results(n);
//   for_each_index_in_parallel(n, threads, [&](size_t i) { results[i] = compute(i); });
//
// Work that stores item i's result at index i, and shares nothing else, therefore gives the same
// results, and the same error, for any thread count.
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace omni3d {

// Runs work(i) for every i in [0, count), each once, on the calling thread and up to
// `threads` - 1 others; items start in index order. Once an item has thrown no further item
// starts, and when the running ones have ended the exception of the lowest index is rethrown:
// every item before it has run, so it is the one that a run on one thread throws. `threads` above
// limits::kMaxThreads is an InputError (--threads); below 1 counts as 1.
void for_each_index_in_parallel(size_t count, int threads, const std::function<void(size_t)>& work);

// A two-stage pipeline: produce() runs on a second thread up to `ahead` items ahead of
// consume(item k) on the calling thread, until produce() gives nullopt. produce() runs once at a
// time and in order, and so does consume(): the results are those of produce() and consume()
// taken in turn on one thread, when consume() shares nothing with produce(). Producing more than
// one item ahead keeps both threads busy when the two stages' times vary from item to item (a
// keyframe's bundle adjustment), where one ahead leaves the faster stage waiting every item.
// An exception of produce() is rethrown where its item would have been consumed; one of
// consume() propagates once the item being produced is done (nothing more is produced).
// two_threads = false takes them in turn on the calling thread; `ahead` below 1 counts as 1.
//
//   run_pipelined<Frame>([&] { return source.next(); }, [&](Frame& f) { track(f); });
template <typename Item>
void run_pipelined(const std::function<std::optional<Item>()>& produce,
                   const std::function<void(Item&)>& consume, bool two_threads = true,
                   std::size_t ahead = 2) {
  if (!two_threads) {
    while (std::optional<Item> item = produce()) consume(*item);
    return;
  }
  ahead = std::max<std::size_t>(ahead, 1);
  struct Produced {
    std::optional<Item> item;  // nullopt: the end, or `error`
    std::exception_ptr error;
  };
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Produced> ready;
  bool stop = false;
  std::thread producer([&] {
    for (bool last = false; !last;) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return stop || ready.size() < ahead; });
        if (stop) return;
      }
      Produced p;
      try {
        p.item = produce();
      } catch (...) {
        p.error = std::current_exception();
      }
      last = !p.item;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        ready.push_back(std::move(p));
      }
      changed.notify_all();
    }
  });
  const auto finish = [&] {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    changed.notify_all();
    producer.join();
  };
  try {
    for (;;) {
      Produced p;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return !ready.empty(); });
        p = std::move(ready.front());
        ready.pop_front();
      }
      changed.notify_all();
      if (p.error) std::rethrow_exception(p.error);
      if (!p.item) break;
      consume(*p.item);
    }
  } catch (...) {
    finish();
    throw;
  }
  finish();
}

}  // namespace omni3d
