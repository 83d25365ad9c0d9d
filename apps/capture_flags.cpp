#include "capture_flags.h"

#include <csignal>
#include <sstream>

#include "flag_checks.h"

namespace omni3d::apps {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void request_stop(int) { g_stop = true; }

void parse_size(const std::string& text, capture::StreamSettings* stream) {
  char x = 0;
  std::istringstream in(text);
  if (!(in >> stream->width >> x >> stream->height) || x != 'x' || !in.eof() ||
      stream->width <= 0 || stream->height <= 0) {
    throw CLI::ValidationError("--size", "expected WxH, got '" + text + "'");
  }
}

}  // namespace

std::atomic<bool>& stop_on_signals() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  return g_stop;
}

void apply_stream_flags(const StreamFlags& flags, capture::CaptureOptions* options) {
  parse_size(flags.size, &options->stream);
  try {
    options->stream.format = capture::parse_format(flags.format);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--format", e.what());
  }
}

std::vector<CLI::Option*> add_stream_flags(CLI::App* cmd, capture::CaptureOptions* options,
                                           StreamFlags* flags, bool stereo) {
  std::vector<CLI::Option*> added;
  added.push_back(cmd->add_option("--size", flags->size, "WxH (default 640x480)"));
  added.push_back(cmd->add_option("--fps", options->stream.fps, "frames per second (default 30)")
                      ->check(FinitePositive & CLI::Range(0.1, 1000.0)));
  added.push_back(cmd->add_option("--format", flags->format, "YUYV | MJPG | GREY (default YUYV)"));
  CLI::Option* frames = cmd->add_option("--frames", options->frames,
                                        stereo ? "stop after N pairs" : "stop after N frames")
                            ->check(FinitePositive);
  added.push_back(frames);
  added.push_back(cmd->add_option("--duration", options->duration_s, "stop after S seconds")
                      ->check(FinitePositive)
                      ->excludes(frames));
  if (stereo) {
    added.push_back(
        cmd->add_option("--max-skew", options->max_skew_ms,
                        "drop pairs whose time stamps differ by more, ms (default half a period)")
            ->check(FiniteNonNegative));
  }
  added.push_back(
      cmd->add_option("--stall", options->stall_ms, "a device silent this long has failed, ms")
          ->check(CLI::Range(10, 600000)));
  added.push_back(cmd->add_option("--png-compression", options->png_compression,
                                  "zlib level 0-9 of a recording (default 1)")
                      ->check(CLI::Range(0, 9)));
  return added;
}

}  // namespace omni3d::apps
