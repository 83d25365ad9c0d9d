// omni3d: the command line. Thin: parses flags and calls the libraries.
#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "omni3d/capture/v4l2_device.h"
#include "omni3d/features/stereo_front_end.h"
#include "omni3d/io/error.h"
#include "omni3d/runner/run.h"

int main(int argc, char** argv) {
  // Process-wide, so here rather than in a library: SIFT's freed pyramids stay in the heap.
  omni3d::keep_freed_memory_for_reuse();
  CLI::App app{"omni3d: simulation and evaluation of omnidirectional stereo sensors"};
  app.require_subcommand(1);
  omni3d::apps::add_run_command(app);
  omni3d::apps::add_render_command(app);
  omni3d::apps::add_epipolar_command(app);
  omni3d::apps::add_export_pov_command(app);
  omni3d::apps::add_compare_renderers_command(app);
  omni3d::apps::add_calibrate_command(app);
  omni3d::apps::add_stereo_calibrate_command(app);
  omni3d::apps::add_slam_command(app);
  omni3d::apps::add_capture_commands(app);
  omni3d::apps::add_eval_command(app);
  // CLI11's errors as ours: "omni3d: error: command line: <what>", then how to get help.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "omni3d: error: command line: " + std::string(e.what()) +
           "\nRun with --help for more information.\n";
  });
  try {
    omni3d::apps::check_command_name(app, argc, argv);
    std::vector<std::string> args = omni3d::apps::renamed_arguments(argc, argv);
    std::vector<char*> arg_pointers;
    for (std::string& arg : args) arg_pointers.push_back(arg.data());
    app.parse(static_cast<int>(arg_pointers.size()), arg_pointers.data());
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (help to stdout); a bad flag is bad input: exit 2, not CLI11's
    // own codes (104-106 and so on), as the README promises.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const omni3d::InputError& e) {
    std::cerr << "omni3d: error: " << e.what() << "\n";
    return 2;
  } catch (const omni3d::ChecksFailed& e) {
    std::cerr << "omni3d: checks failed: " << e.what() << "\n";
    return 4;
  } catch (const omni3d::capture::DeviceError& e) {
    std::cerr << "omni3d: device error: " << e.what() << "\n";
    return 5;
  } catch (const omni3d::EstimationError& e) {
    std::cerr << "omni3d: estimation failed: " << e.what() << "\n";
    return 3;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that the checks before the work did not foresee.
    std::cerr << "omni3d: error: " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const std::logic_error& e) {
    // A library's contract broken by its caller (io/include/omni3d/io/error.h): user input is
    // checked before it reaches a library, so this is a bug of omni3d, not of the input.
    std::cerr << "omni3d: internal error (a bug of omni3d; please report it with the command): "
              << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "omni3d: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
