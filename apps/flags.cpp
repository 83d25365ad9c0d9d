#include <string>

#include "commands.h"
#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/renamed.h"

namespace omni3d::apps {

void check_command_name(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  const std::string name = argv[1];
  std::string names;
  const CLI::App& commands = app;
  for (const CLI::App* command : commands.get_subcommands([](const CLI::App*) { return true; })) {
    if (command->get_name() == name) return;
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  throw FlagError("", "unknown command '" + name + "'; the commands are " + names);
}

const std::vector<RenamedFlag>& renamed_flags() {
  static const std::vector<RenamedFlag> kFlags = {
      {"render", "--rig", "--design"},
      {"export-pov", "--rig", "--design"},
      {"compare-renderers", "--rig", "--design"},
      {"slam", "--rig", "--stereo-calib"},
      {"epipolar", "--rig", "--stereo-calib"},
      {"stereo-calibrate", "--rig-prior", "--stereo-calib-prior"},
  };
  return kFlags;
}

std::vector<std::string> renamed_arguments(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  for (size_t i = 2; i < args.size(); ++i) {
    for (const RenamedFlag& flag : renamed_flags()) {
      const std::string old_name = flag.old_name;
      if (args[1] != flag.command || args[i].rfind(old_name, 0) != 0) continue;
      if (args[i].size() != old_name.size() && args[i][old_name.size()] != '=') continue;
      warn_renamed(args[1] + " " + old_name, flag.name);
      args[i] = flag.name + args[i].substr(old_name.size());
    }
  }
  return args;
}

CLI::Option* add_threads_option(CLI::App* cmd, const std::string& name, int* threads,
                                const std::string& help) {
  // Checked while the command line is parsed (an InputError: exit 2), before the command runs.
  const auto check = [name](const std::string& text) {
    long long value = 0;
    size_t used = 0;
    try {
      value = std::stoll(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size()) {
      throw FlagError(name, "expected a whole number, got '" + text + "'");
    }
    resolved_thread_count(value, name);
  };
  return cmd
      ->add_option(name, *threads, help + " (at most " + std::to_string(limits::kMaxThreads) + ")")
      ->each(check);
}

}  // namespace omni3d::apps
