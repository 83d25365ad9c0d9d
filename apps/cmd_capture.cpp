// omni3d capture --low DEV --high DEV --out SEQ [--size WxH --fps N --format F --frames N |
//                 --duration S --max-skew MS]: a stereo sequence from two V4L2 cameras.
// omni3d devices [DEV...]: the V4L2 devices with their formats, sizes and frame rates.
#include <csignal>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "omni3d/capture/stereo_capture.h"
#include "omni3d/capture/v4l2_device.h"

namespace omni3d::apps {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void request_stop(int) { g_stop = true; }

// SIGINT and SIGTERM stop the capture after the pair in hand (no SA_RESTART: poll returns).
void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

struct CaptureArgs {
  capture::CaptureOptions options;
  std::string size = "640x480", format = "YUYV", out;
  bool quiet = false;
};

void parse_size(const std::string& text, capture::StreamSettings* stream) {
  char x = 0;
  std::istringstream in(text);
  if (!(in >> stream->width >> x >> stream->height) || x != 'x' || !in.eof() ||
      stream->width <= 0 || stream->height <= 0) {
    throw CLI::ValidationError("--size", "expected WxH, got '" + text + "'");
  }
}

void run_capture(CaptureArgs& args) {
  parse_size(args.size, &args.options.stream);
  try {
    args.options.stream.format = capture::parse_format(args.format);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--format", e.what());
  }
  args.options.progress = !args.quiet;
  install_stop_handlers();
  const capture::CaptureReport r = capture::capture_stereo(args.options, args.out, g_stop);
  std::cout << "captured " << r.written << " pairs into " << args.out << " (stopped by "
            << r.stopped_by << "): skew mean " << r.mean_abs_skew_ms << " ms, max "
            << r.max_abs_skew_ms << " ms; dropped (skew) " << r.pairing.dropped_skew
            << "; frames lost " << r.lost[0] << " + " << r.lost[1] << "; lost to the writer "
            << r.lost_to_writer << "\n";
  if (r.stopped_by.rfind("write failed", 0) == 0) throw std::runtime_error(r.stopped_by);
}

void print_device(const capture::DeviceInfo& info) {
  std::cout << info.path << ": " << info.card << " (" << info.driver << ", " << info.bus << ")"
            << (info.can_capture ? "" : " - not a capture device") << "\n";
  for (const capture::DeviceMode& m : info.modes) {
    std::cout << "  " << m.format << " " << m.width << "x" << m.height;
    if (!m.fps.empty()) std::cout << " @";
    for (double fps : m.fps) std::cout << " " << fps;
    std::cout << (m.fps.empty() ? "\n" : " fps\n");
  }
}

void run_devices(std::vector<std::string> paths) {
  const bool named = !paths.empty();
  if (!named) paths = capture::list_video_nodes();
  if (paths.empty()) std::cout << "no V4L2 devices (/dev/video*)\n";
  std::string failed;
  for (const std::string& path : paths) {
    try {
      print_device(capture::query_device(path));
    } catch (const capture::DeviceError& e) {
      std::cout << e.what() << "\n";
      if (named) failed = e.device();
    }
  }
  if (!failed.empty()) throw capture::DeviceError(failed, "could not be queried");
}

}  // namespace

void add_capture_commands(CLI::App& app) {
  auto args = std::make_shared<CaptureArgs>();
  CLI::App* cmd = app.add_subcommand(
      "capture", "Record a stereo sequence from two V4L2 cameras (io/SEQUENCE.md)");
  cmd->add_option("--low", args->options.low_device, "device of the low sensor (cam0)")->required();
  cmd->add_option("--high", args->options.high_device, "device of the high sensor (cam1)")
      ->required();
  cmd->add_option("--out", args->out, "the sequence folder to create")->required();
  cmd->add_option("--size", args->size, "WxH (default 640x480)");
  cmd->add_option("--fps", args->options.stream.fps, "frames per second (default 30)")
      ->check(CLI::Range(0.1, 1000.0));
  cmd->add_option("--format", args->format, "YUYV | MJPG | GREY (default YUYV)");
  auto* frames = cmd->add_option("--frames", args->options.frames, "stop after N pairs")
                     ->check(CLI::PositiveNumber);
  cmd->add_option("--duration", args->options.duration_s, "stop after S seconds")
      ->check(CLI::PositiveNumber)
      ->excludes(frames);
  cmd->add_option("--max-skew", args->options.max_skew_ms,
                  "drop pairs whose time stamps differ by more, ms (default half a period)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--stall", args->options.stall_ms, "a device silent this long has failed, ms")
      ->check(CLI::Range(10, 600000));
  cmd->add_option("--png-compression", args->options.png_compression, "zlib level 0-9 (default 1)")
      ->check(CLI::Range(0, 9));
  cmd->add_flag("--quiet", args->quiet, "no progress line");
  cmd->callback([args] { run_capture(*args); });

  auto paths = std::make_shared<std::vector<std::string>>();
  CLI::App* devices = app.add_subcommand(
      "devices", "List V4L2 devices (/dev/video*, or those named) with formats, sizes, rates");
  devices->add_option("devices", *paths, "device paths (default: every /dev/video*)");
  devices->callback([paths] { run_devices(*paths); });
}

}  // namespace omni3d::apps
