#include "omni3d/io/progress.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <utility>

namespace omni3d {
namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string rate_text(double per_second) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(per_second < 10 ? 2 : 1);
  out << per_second << "/s";
  return out.str();
}

}  // namespace

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0 || seconds > 1e9) return "--:--";
  const long long s = std::llround(seconds);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lld:%02lld", s / 60, s % 60);
  }
  return text;
}

std::string progress_text(const std::string& label, std::int64_t done, std::int64_t total,
                          const std::string& unit, double elapsed_s, const std::string& detail) {
  std::ostringstream out;
  out << label << ": " << done;
  if (total > 0) out << "/" << total;
  out << " " << unit;
  const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : NAN;
  out << "  " << (done > 0 && std::isfinite(rate) ? rate_text(rate) : "--/s");
  if (total > 0) {
    const double left = done >= total ? 0.0 : static_cast<double>(total - done) / rate;
    out << "  " << duration_text(done > 0 ? left : NAN) << " left";
  }
  if (!detail.empty()) out << "  " << detail;
  return out.str();
}

ProgressLine::ProgressLine(std::string label, std::int64_t total, std::string unit, bool enabled)
    : ProgressLine(std::move(label), total, std::move(unit),
                   enabled && ::isatty(STDERR_FILENO) ? stderr : nullptr, steady_seconds) {}

ProgressLine::ProgressLine(std::string label, std::int64_t total, std::string unit, std::FILE* out,
                           std::function<double()> clock)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      out_(out),
      notes_(out ? out : stderr),
      clock_(std::move(clock)),
      start_(clock_()) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::draw(bool force) {
  const double now = clock_();
  if (!out_ || finished_ || (!force && now - last_draw_ < 1.0 / kRedrawsPerSecond)) return;
  last_draw_ = now;
  const std::string text = progress_text(label_, done_, total_, unit_, now - start_, detail_);
  // Back to the start of the line, the text, and the rest of the old line erased.
  std::fprintf(out_, "\r%s\033[K", text.c_str());
  std::fflush(out_);
  drawn_ = true;
  drawn_done_ = done_;
}

void ProgressLine::step(const std::string& detail) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  detail_ = detail;
  draw(total_ > 0 && done_ >= total_);
}

void ProgressLine::note(const std::string& text) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_ && !finished_) std::fputs("\r\033[K", out_);
  std::fprintf(notes_, "%s\n", text.c_str());
  std::fflush(notes_);
  if (drawn_ && !finished_) draw(true);
}

void ProgressLine::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!out_ || finished_) return;
  if (done_ > 0 && done_ != drawn_done_) draw(true);  // the last count, unless it is shown
  if (drawn_) std::fputc('\n', out_);
  std::fflush(out_);
  finished_ = true;
}

}  // namespace omni3d
