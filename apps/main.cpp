// omni3d: the command line. Thin: parses flags and calls the libraries.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"
#include "exit_codes.h"
#include "omni3d/features/stereo_front_end.h"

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
  } catch (...) {
    return omni3d::apps::report_current_error(std::cerr);
  }
  return 0;
}
