#pragma once
// The flags of a stereo capture, shared by `omni3d capture` and `omni3d slam --live`:
//
//   capture::CaptureOptions options;  StreamFlags stream;
//   add_stream_flags(cmd, &options, &stream);          // --size --fps --format --frames ...
//   apply_stream_flags(stream, &options);               // in the callback: --size, --format parsed
//   const capture::CaptureReport r = capture::capture_stereo(options, out, stop_on_signals());
#include <CLI/CLI.hpp>
#include <atomic>
#include <string>
#include <vector>

#include "omni3d/capture/stereo_capture.h"

namespace omni3d::apps {

struct StreamFlags {
  std::string size = "640x480", format = "YUYV";
};

// --size --fps --format --frames --duration --max-skew --stall --png-compression.
// Returns the options added (a command where they need another flag says so on each). Not
// `stereo`: without --max-skew.
std::vector<CLI::Option*> add_stream_flags(CLI::App* cmd, capture::CaptureOptions* options,
                                           StreamFlags* flags, bool stereo = true);

// --size WxH and --format parsed into options; CLI::ValidationError naming the flag.
void apply_stream_flags(const StreamFlags& flags, capture::CaptureOptions* options);

// Installs SIGINT and SIGTERM handlers (no SA_RESTART: poll returns) that set the flag returned.
std::atomic<bool>& stop_on_signals();

}  // namespace omni3d::apps
