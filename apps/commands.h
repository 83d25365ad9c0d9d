#pragma once
// Each subcommand lives in its own file (cmd_<name>.cpp) and adds itself to the app. Callbacks
// throw omni3d::InputError / EstimationError on failure; main() prints them and exits non-zero.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace omni3d::apps {

void add_run_command(CLI::App& app);                // cmd_run.cpp
void add_render_command(CLI::App& app);             // cmd_render.cpp
void add_epipolar_command(CLI::App& app);           // cmd_epipolar.cpp
void add_export_pov_command(CLI::App& app);         // cmd_export_pov.cpp
void add_compare_renderers_command(CLI::App& app);  // cmd_compare_renderers.cpp
void add_stereo_calibrate_command(CLI::App& app);   // cmd_stereo_calibrate.cpp
void add_calibrate_command(CLI::App& app);          // cmd_calibrate.cpp
void add_slam_command(CLI::App& app);               // cmd_slam.cpp
void add_capture_commands(CLI::App& app);           // cmd_capture.cpp: capture, devices
void add_eval_command(CLI::App& app);               // cmd_eval.cpp

// An InputError naming the first argument when it is neither a flag nor one of app's commands
// (CLI11 itself would say "A subcommand is required").
void check_command_name(CLI::App& app, int argc, char** argv);

// A flag renamed in issue 28 (docs/ARCHITECTURE.md "Names"): `old_name` of `command` still works
// as a deprecated alias of `name`, with one warning line on stderr naming the new spelling.
struct RenamedFlag {
  const char* command;
  const char* old_name;
  const char* name;
};
const std::vector<RenamedFlag>& renamed_flags();
// argv with every old spelling of its command's renamed flags ("--rig F", "--rig=F") replaced by
// the new one (and warned about), for app.parse: help and errors then name the new flag only.
std::vector<std::string> renamed_arguments(int argc, char** argv);

// A thread-count flag of any command: 0 (all cores) to limits::kMaxThreads, refused by the
// parser (before anything is loaded, allocated or staged) beyond that.
CLI::Option* add_threads_option(CLI::App* cmd, const std::string& name, int* threads,
                                const std::string& help);

}  // namespace omni3d::apps
