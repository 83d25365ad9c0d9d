#pragma once
// A progress line for long work (calibrating many images, stereo-calibrate, slam, render): done /
// total, the rate and the time left, rewritten in place on stderr when stderr is a terminal, at
// most kRedrawsPerSecond times a second and always for the last step. Nothing at all when stderr
// is not a terminal or the command's --quiet turned it off, so logs and pipes stay clean.
//
//   ProgressLine progress("render", frames * 2, "images", !quiet);
//   for (...) { ...; progress.step("(low)"); }   // thread-safe: workers may call it
//   progress.note("frame 12 lost: ...");         // a line of its own, above the progress line
//   progress.finish();                           // ends the line (the destructor does too)
//
// total <= 0 is work of unknown length (a live source): done and the rate, no time left.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

namespace omni3d {

// "render: 12/40 images  3.1/s  0:09 left  (low)"; "slam: 12 frames  3.1/s" without a total.
std::string progress_text(const std::string& label, std::int64_t done, std::int64_t total,
                          const std::string& unit, double elapsed_s, const std::string& detail);
// "0:09", "12:05", "1:02:03"; "--:--" for a time that is not known (NaN, negative, infinite).
std::string duration_text(double seconds);

class ProgressLine {
 public:
  static constexpr double kRedrawsPerSecond = 4.0;

  // On stderr when `enabled` and stderr is a terminal.
  ProgressLine(std::string label, std::int64_t total, std::string unit, bool enabled = true);
  // On `out` whatever it is, the time from `clock` (seconds): for tests.
  ProgressLine(std::string label, std::int64_t total, std::string unit, std::FILE* out,
               std::function<double()> clock);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool shown() const { return out_ != nullptr; }
  void step(const std::string& detail = "");  // one more done
  // A message on a line of its own: above the progress line on a terminal, else on stderr (or
  // `out`) as it is.
  void note(const std::string& text);
  void finish();

 private:
  void draw(bool force);

  std::string label_, unit_, detail_;
  std::int64_t total_ = 0, done_ = 0, drawn_done_ = -1;
  std::FILE* out_ = nullptr;  // null: no progress line
  std::FILE* notes_ = stderr;
  std::function<double()> clock_;
  double start_ = 0, last_draw_ = -1e300;
  bool drawn_ = false, finished_ = false;
  std::mutex mutex_;
};

}  // namespace omni3d
