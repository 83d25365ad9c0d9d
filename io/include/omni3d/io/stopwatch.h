#pragma once
// Time of a stage, for timings that are reported and never change a result: wall clock, or the
// CPU time of the calling thread (which a loaded machine does not inflate; for work that stays on
// that thread).
//
//   Stopwatch watch;                               // or Stopwatch(Stopwatch::kThreadCpu)
//   match(...);
//   const double match_s = watch.lap();  // seconds since the start, and restarts
#include <chrono>
#include <ctime>

namespace omni3d {

class Stopwatch {
 public:
  enum Clock { kWall, kThreadCpu };
  explicit Stopwatch(Clock clock = kWall) : clock_(clock), start_(now()) {}

  // Seconds since construction or the last lap(); restarts.
  double lap() {
    const double t = now();
    const double seconds = t - start_;
    start_ = t;
    return seconds;
  }

 private:
  double now() const {
    if (clock_ == kThreadCpu) {
      timespec ts{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
      return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }

  Clock clock_;
  double start_;
};

}  // namespace omni3d
