#include "omni3d/capture/stereo_capture.h"

#include <poll.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/output_path.h"
#include "omni3d/io/sequence.h"

namespace omni3d::capture {

namespace {

using Clock = std::chrono::steady_clock;

double cpu_seconds(int who) {
  rusage usage{};
  ::getrusage(who, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

}  // namespace

PairWriter::PairWriter(const std::filesystem::path& out, int png_compression, int capacity)
    : staging_(out),
      sequence_(staging_.path(), true, png_compression),
      capacity_(capacity),
      thread_([this] { run(); }) {}

PairWriter::~PairWriter() { close(); }

bool PairWriter::push(FramePair pair) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!error_.empty() || static_cast<int>(queue_.size()) >= capacity_) return false;
  queue_.push_back(std::move(pair));
  ready_.notify_one();
  return true;
}

void PairWriter::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    ready_.notify_one();
  }
  if (thread_.joinable()) thread_.join();
}

std::string PairWriter::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

std::filesystem::path PairWriter::folder() const {
  return committed_ ? staging_.final_path() : std::filesystem::path();
}

void PairWriter::add(const FramePair& pair) {
  sequence_.add(pair.low.t_ns, pair.low.image, pair.high.image);
  if (sequence_.size() == 1) {
    staging_.commit();
    committed_ = true;
    sequence_.relocate(staging_.final_path());
  }
}

void PairWriter::run() {
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [this] { return closing_ || !queue_.empty(); });
    if (queue_.empty() || !error_.empty()) return;
    FramePair pair = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    try {
      add(pair);
    } catch (const std::exception& e) {
      lock.lock();
      error_ = e.what();
      queue_.clear();
      return;
    }
  }
}

namespace {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled && ::isatty(2)) {}
  void show(const CaptureReport& r, double elapsed_s, bool last = false) {
    if (!enabled_ || (!last && Clock::now() < next_)) return;
    next_ = Clock::now() + std::chrono::milliseconds(250);
    const double t = std::max(elapsed_s, 1e-3);
    std::fprintf(stderr,
                 "\rcapture: %d pairs  %.1f / %.1f fps  skew mean %.2f max %.2f ms  dropped %d  "
                 "lost %d   ",
                 r.written, r.received[0] / t, r.received[1] / t, r.mean_abs_skew_ms,
                 r.max_abs_skew_ms, r.pairing.dropped_skew,
                 r.lost[0] + r.lost[1] + r.lost_to_writer);
    if (last) std::fputc('\n', stderr);
  }

 private:
  bool enabled_;
  Clock::time_point next_ = Clock::now();
};

// Counts the driver's dropped frames from its sequence numbers.
void count_received(CaptureReport& report, int camera, const Frame& frame,
                    std::optional<std::uint32_t>& last_sequence) {
  ++report.received[camera];
  if (last_sequence && frame.sequence > *last_sequence + 1) {
    report.lost[camera] += static_cast<int>(frame.sequence - *last_sequence - 1);
  }
  last_sequence = frame.sequence;
}

void record_pair(CaptureReport& report, const PairRecord& pair) {
  report.pairs.push_back(pair);
  const double skew_ms = std::abs(static_cast<double>(pair.high_t_ns - pair.t_ns)) * 1e-6;
  const double n = static_cast<double>(report.pairs.size());
  report.mean_abs_skew_ms += (skew_ms - report.mean_abs_skew_ms) / n;
  report.max_abs_skew_ms = std::max(report.max_abs_skew_ms, skew_ms);
}

}  // namespace

std::string run_capture_loop(const CaptureOptions& options, V4l2Device* const devices[2],
                             PairSink& writer, CaptureReport& report,
                             const std::atomic<bool>& stop) {
  const double period_ms = 1000.0 / devices[0]->fps();
  const double max_skew_ms = options.max_skew_ms >= 0 ? options.max_skew_ms : period_ms / 2;
  NearestPairer pairer(std::llround(max_skew_ms * 1e6));
  ProgressLine progress(options.progress);
  std::optional<std::uint32_t> last_sequence[2];
  const Clock::time_point start = Clock::now();
  Clock::time_point last_frame[2] = {start, start};
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  for (;;) {
    if (stop) return "signal";
    if (options.duration_s > 0 && elapsed() >= options.duration_s) return "duration";
    pollfd fds[2] = {{devices[0]->fd(), POLLIN, 0}, {devices[1]->fd(), POLLIN, 0}};
    if (::poll(fds, 2, 100) < 0 && errno != EINTR) {
      throw DeviceError(devices[0]->path(), std::string("poll: ") + std::strerror(errno));
    }
    // One frame per camera a round: a camera whose frames keep coming (a loaded machine) must
    // not starve the other of its buffers.
    for (int c = 0; c < 2; ++c) {
      if (std::optional<Frame> frame = devices[c]->try_next()) {
        count_received(report, c, *frame, last_sequence[c]);
        last_frame[c] = Clock::now();
        pairer.push(c, std::move(*frame));
      }
      if (Clock::now() - last_frame[c] > std::chrono::milliseconds(options.stall_ms)) {
        throw DeviceError(devices[c]->path(),
                          "stalled: no frame for " + std::to_string(options.stall_ms) + " ms");
      }
    }
    while (std::optional<FramePair> pair = pairer.pop()) {
      const PairRecord record{pair->low.t_ns, pair->high.t_ns, pair->low.sequence,
                              pair->high.sequence};
      if (writer.push(std::move(*pair))) {
        record_pair(report, record);
      } else {
        ++report.lost_to_writer;
      }
      if (options.frames > 0 && static_cast<int>(report.pairs.size()) >= options.frames) {
        return "frames";
      }
    }
    if (const std::string error = writer.error(); !error.empty()) return "write failed: " + error;
    report.written = writer.written();
    report.pairing = pairer.counts();
    progress.show(report, elapsed());
  }
}

nlohmann::json capture_json(const CaptureOptions& options, const CaptureReport& report,
                            const std::vector<const V4l2Device*>& devices) {
  nlohmann::json cameras = nlohmann::json::array();
  const char* names[2] = {"cam0", "cam1"};
  for (size_t c = 0; c < devices.size(); ++c) {
    const V4l2Device* d = devices[c];
    cameras.push_back({{"camera", names[c]},
                       {"device", d->path()},
                       {"card", d->card()},
                       {"driver", d->driver()},
                       {"format", format_name(options.stream.format)},
                       {"width", options.stream.width},
                       {"height", options.stream.height},
                       {"fps", d->fps()},
                       {"timestamps", d->monotonic_timestamps() ? "monotonic" : "unknown"},
                       {"frames_received", report.received[c]},
                       {"frames_lost", report.lost[c]}});
  }
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairRecord& p : report.pairs) {
    pairs.push_back({{"t_ns", p.t_ns},
                     {"high_t_ns", p.high_t_ns},
                     {"skew_ns", p.high_t_ns - p.t_ns},
                     {"low_sequence", p.low_sequence},
                     {"high_sequence", p.high_sequence}});
  }
  return {{"format", "omni3d.capture/1"},
          {"cameras", cameras},
          {"pairs_written", report.written},
          {"pairs_dropped_skew", report.pairing.dropped_skew},
          {"pairs_lost_to_writer", report.lost_to_writer},
          {"unmatched_low", report.pairing.unmatched_low},
          {"unmatched_high", report.pairing.unmatched_high},
          {"max_skew_ms", options.max_skew_ms},
          {"skew_ms", {{"mean_abs", report.mean_abs_skew_ms}, {"max_abs", report.max_abs_skew_ms}}},
          {"wall_s", report.wall_s},
          {"cpu_s", report.cpu_s},
          {"capture_thread_cpu_s", report.loop_cpu_s},
          {"stopped_by", report.stopped_by},
          {"pairs", pairs}};
}

namespace {

// The pairs go to the sequence writer (when recording) and to the tap (when there is one).
class TeeSink : public PairSink {
 public:
  TeeSink(PairWriter* writer, PairSink* tap) : writer_(writer), tap_(tap) {}
  bool push(FramePair pair) override {
    if (tap_) tap_->push(pair);  // the images are shared, never written to
    return writer_ ? writer_->push(std::move(pair)) : true;
  }
  std::string error() const override { return writer_ ? writer_->error() : std::string(); }
  int written() const override { return writer_ ? writer_->written() : 0; }

 private:
  PairWriter* writer_;
  PairSink* tap_;
};

// capture.json beside the pairs; after a full disk that stopped the capture, its failure is not
// the error to report (the sequence itself is intact without capture.json).
void write_capture_json(const std::filesystem::path& folder, const CaptureOptions& options,
                        CaptureReport& report, const std::vector<const V4l2Device*>& devices) {
  try {
    write_json_atomic(folder / "capture.json", capture_json(options, report, devices));
  } catch (const InputError&) {
    if (report.stopped_by.rfind("write failed", 0) != 0) throw;
    report.stopped_by += "; capture.json not written either";
  }
}

}  // namespace

CaptureReport capture_stereo(const CaptureOptions& options, const std::filesystem::path& out,
                             const std::atomic<bool>& stop, PairSink* tap) {
  const bool recording = !out.empty();
  if (recording) check_output_folder(out, "--out");  // before any device is opened
  V4l2Device low(options.low_device, options.stream);
  V4l2Device high(options.high_device, options.stream);
  V4l2Device* devices[2] = {&low, &high};
  CaptureReport report;
  std::optional<DeviceError> failure;
  std::filesystem::path folder;  // the sequence, once it holds a pair
  const double cpu0 = cpu_seconds(RUSAGE_SELF), loop_cpu0 = cpu_seconds(RUSAGE_THREAD);
  const Clock::time_point start = Clock::now();
  {
    std::optional<PairWriter> writer;
    if (recording) writer.emplace(out, options.png_compression, options.max_queued_pairs);
    TeeSink sink(writer ? &*writer : nullptr, tap);
    try {
      report.stopped_by = run_capture_loop(options, devices, sink, report, stop);
    } catch (const DeviceError& e) {
      report.stopped_by = e.what();
      failure = e;
    }
    report.loop_cpu_s = cpu_seconds(RUSAGE_THREAD) - loop_cpu0;
    if (writer) {
      writer->close();
      report.written = writer->written();
      folder = writer->folder();
      if (const std::string error = writer->error(); !error.empty()) {
        report.stopped_by = "write failed: " + error;
      }
    }
  }
  report.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  report.cpu_s = cpu_seconds(RUSAGE_SELF) - cpu0;
  if (recording) {
    report.pairs.resize(std::min<size_t>(report.pairs.size(), static_cast<size_t>(report.written)));
  }
  ProgressLine(options.progress).show(report, report.wall_s, true);
  if (recording && folder.empty()) {
    if (failure) throw *failure;
    throw std::runtime_error("no pair was captured (stopped by " + report.stopped_by + "); " +
                             out.string() + " was not written");
  }
  if (recording) write_capture_json(folder, options, report, {&low, &high});
  if (failure) throw *failure;
  return report;
}

}  // namespace omni3d::capture
