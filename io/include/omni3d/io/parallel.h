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
#include <system_error>
#include <thread>
#include <vector>

namespace omni3d {

// Runs work(i) for every i in [0, count), each once, on the calling thread and up to
// `threads` - 1 others; items start in index order. Once an item has thrown no further item
// starts, and when the running ones have ended the exception of the lowest index is rethrown:
// every item before it has run, so it is the one that a run on one thread throws. `threads` above
// limits::kMaxThreads is an InputError (--threads); below 1 counts as 1.
void for_each_index_in_parallel(size_t count, int threads, const std::function<void(size_t)>& work);

namespace detail {

// The state of a run_pipelined with threads (below): its workers, the items taken, and those
// prepared (item k at done[k - consumed]) waiting for the consumer.
template <typename Item>
struct PipelineRun {
  struct Prepared {
    bool ready = false;
    std::optional<Item> item;  // nullopt: the end, or `error`
    std::exception_ptr error;
  };
  const std::function<std::optional<Item>()>& take;
  const std::function<void(Item&)>& prepare;
  const std::size_t ahead;
  std::mutex mutex, taking;  // `taking`: one take() at a time
  std::condition_variable changed;
  std::deque<Prepared> done;  // items consumed .. taken - 1
  std::size_t taken = 0, consumed = 0;
  bool last_taken = false, stop = false;
  std::vector<std::thread> threads;

  PipelineRun(const std::function<std::optional<Item>()>& t, const std::function<void(Item&)>& p,
              std::size_t a)
      : take(t), prepare(p), ahead(a) {}

  void start(std::size_t workers) {
    for (std::size_t w = 0; w < workers; ++w) {
      try {
        threads.emplace_back([this] { work(); });
      } catch (const std::system_error&) {
        break;  // fewer workers than asked for: the same results, later
      }
    }
  }
  // A worker: the next item taken (in order) and prepared, until the end, an error or stop.
  void work() {
    for (;;) {
      std::size_t k = 0;
      Prepared p;
      {
        const std::lock_guard<std::mutex> one_take(taking);
        {
          std::unique_lock<std::mutex> lock(mutex);
          changed.wait(lock, [&] { return stop || last_taken || taken - consumed < ahead; });
          if (stop || last_taken) return;
          k = taken++;
          done.emplace_back();
        }
        try {
          p.item = take();
        } catch (...) {
          p.error = std::current_exception();
        }
        if (!p.item) {
          const std::lock_guard<std::mutex> lock(mutex);
          last_taken = true;  // the end or an error: nothing more is taken
        }
      }
      if (p.item) {
        try {
          prepare(*p.item);
        } catch (...) {
          p.error = std::current_exception();
          p.item.reset();
          const std::lock_guard<std::mutex> lock(mutex);
          last_taken = true;
        }
      }
      {
        const std::lock_guard<std::mutex> lock(mutex);
        p.ready = true;
        done[k - consumed] = std::move(p);
      }
      changed.notify_all();
    }
  }
  // The next item in order (nullopt at the end); rethrows the error of take() or prepare().
  std::optional<Item> next() {
    Prepared p;
    {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait(lock, [&] { return !done.empty() && done.front().ready; });
      p = std::move(done.front());
      done.pop_front();
      ++consumed;
    }
    changed.notify_all();
    if (p.error) std::rethrow_exception(p.error);
    return std::move(p.item);
  }
  void finish() {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    changed.notify_all();
    for (std::thread& t : threads) t.join();
  }
};

}  // namespace detail

// A three-stage pipeline: take() gives the items one at a time and in order (a source's reading;
// on one thread at a time), prepare(item) works on up to `workers` of them at once, each on a
// thread of its own (a frame's features), and consume(item) takes them in order on the calling
// thread (tracking), until take() gives nullopt. At most `ahead` items are taken beyond the one
// being consumed. When prepare() and consume() share nothing with each other or with the other
// items' prepare(), the results are those of take(), prepare() and consume() in turn on one
// thread, for any `workers` and `ahead`. An exception of take() or prepare() is rethrown where its
// item would have been consumed (the items before it are consumed first, nothing is taken after
// it); one of consume() propagates once the items being prepared are done. threaded = false, or
// no thread that can be started, takes the three in turn on the calling thread; `workers` and
// `ahead` below 1 count as 1, and `workers` above `ahead` as `ahead`.
//
//   run_pipelined<Frame>([&] { return source.next(); }, [&](Frame& f) { f.features = front(f); },
//                        [&](Frame& f) { track(f); }, /*workers=*/2, /*ahead=*/4);
template <typename Item>
void run_pipelined(const std::function<std::optional<Item>()>& take,
                   const std::function<void(Item&)>& prepare,
                   const std::function<void(Item&)>& consume, int workers, std::size_t ahead,
                   bool threaded = true) {
  detail::PipelineRun<Item> run(take, prepare, std::max<std::size_t>(ahead, 1));
  if (threaded) run.start(std::min<std::size_t>(std::max(workers, 1), run.ahead));
  if (run.threads.empty()) {
    while (std::optional<Item> item = take()) {
      prepare(*item);
      consume(*item);
    }
    return;
  }
  try {
    while (std::optional<Item> item = run.next()) consume(*item);
  } catch (...) {
    run.finish();
    throw;
  }
  run.finish();
}

// A two-stage pipeline: produce() runs on a second thread up to `ahead` items ahead of
// consume(item k) on the calling thread, until produce() gives nullopt (the three-stage pipeline
// above with nothing to prepare and one worker). produce() runs once at a time and in order, and
// so does consume(): the results are those of produce() and consume() taken in turn on one
// thread, when consume() shares nothing with produce(). Producing more than one item ahead keeps
// both threads busy when the two stages' times vary from item to item (a keyframe's bundle
// adjustment), where one ahead leaves the faster stage waiting every item. An exception of
// produce() is rethrown where its item would have been consumed; one of consume() propagates
// once the item being produced is done (nothing more is produced). two_threads = false takes them
// in turn on the calling thread; `ahead` below 1 counts as 1.
//
//   run_pipelined<Frame>([&] { return source.next(); }, [&](Frame& f) { track(f); });
template <typename Item>
void run_pipelined(const std::function<std::optional<Item>()>& produce,
                   const std::function<void(Item&)>& consume, bool two_threads = true,
                   std::size_t ahead = 2) {
  run_pipelined<Item>(
      produce, [](Item&) {}, consume, 1, ahead, two_threads);
}

}  // namespace omni3d
