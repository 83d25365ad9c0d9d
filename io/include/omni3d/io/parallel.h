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

namespace omni3d {

// Runs work(i) for every i in [0, count), each once, on the calling thread and up to
// `threads` - 1 others; items start in index order. Once an item has thrown no further item
// starts, and when the running ones have ended the exception of the lowest index is rethrown:
// every item before it has run, so it is the one that a run on one thread throws. `threads` above
// limits::kMaxThreads is an InputError (--threads); below 1 counts as 1.
void for_each_index_in_parallel(size_t count, int threads, const std::function<void(size_t)>& work);

}  // namespace omni3d
