#include "omni3d/io/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

#include "omni3d/io/limits.h"

namespace omni3d {

void for_each_index_in_parallel(size_t count, int threads,
                                const std::function<void(size_t)>& work) {
  check_limit(threads, limits::kMaxThreads, "", 0, "--threads");  // a flag: no file
  std::vector<std::exception_ptr> errors(count);
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  const auto worker = [&] {
    while (!failed) {
      const size_t i = next++;
      if (i >= count) return;
      try {
        work(i);
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  const size_t pool_size = std::min(static_cast<size_t>(std::max(1, threads)), count);
  for (size_t t = 1; t < pool_size; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // fewer threads than asked for: the same results, later
    }
  }
  worker();
  for (std::thread& thread : pool) thread.join();
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace omni3d
