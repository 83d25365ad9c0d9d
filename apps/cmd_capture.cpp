// omni3d capture --low DEV --high DEV --out SEQ [--size WxH --fps N --format F --frames N |
//                 --duration S --max-skew MS]: a stereo sequence from two V4L2 cameras.
// omni3d devices [DEV...]: the V4L2 devices with their formats, sizes and frame rates.
// The capture itself is the pipelines layer's (pipelines/capture.h).
#include <iostream>
#include <memory>

#include "capture_flags.h"
#include "commands.h"
#include "omni3d/capture/stereo_capture.h"
#include "omni3d/capture/v4l2_device.h"
#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/capture.h"

namespace omni3d::apps {
namespace {

struct CaptureArgs {
  capture::CaptureOptions options;
  StreamFlags stream;
  std::string out;
  bool quiet = false;
};

void run_capture(CaptureArgs& args) {
  check_outputs_against_inputs({{"--out", args.out}}, {{"--low", args.options.low_device},
                                                       {"--high", args.options.high_device}});
  apply_stream_flags(args.stream, &args.options);
  args.options.progress = !args.quiet;
  pipelines::capture_sequence(args.options, args.out, stop_on_signals(), std::cout);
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
  add_stream_flags(cmd, &args->options, &args->stream);
  cmd->add_flag("--quiet", args->quiet, "no progress line");
  cmd->callback([args] { run_capture(*args); });

  auto paths = std::make_shared<std::vector<std::string>>();
  CLI::App* devices = app.add_subcommand(
      "devices", "List V4L2 devices (/dev/video*, or those named) with formats, sizes, rates");
  devices->add_option("devices", *paths, "device paths (default: every /dev/video*)");
  devices->callback([paths] { run_devices(*paths); });
}

}  // namespace omni3d::apps
