#pragma once
// A scenario file: what to run and what its metrics must meet.
//
//   name: mirror_fidelity                 # [A-Za-z0-9_-]+, the output folder's name
//   description: "What breaking the single viewpoint costs"
//   seed: 1                               # every RNG of every stage derives from it
//   stages:
//     - name: fidelity                    # [A-Za-z0-9_-]+, unique; output in <out>/<name>/
//       type: mirror_fidelity             # a stage of stage_registry()
//       params: {...}                     # read by the stage; unread keys are errors
//   checks:
//     - metric: fidelity.nominal.max_px   # "<stage name>.<metric key>" (nested keys by dots)
//       max: 1.0e-6                       # and/or min: ...
//       why: "the unified model is exact at F'"
//
// load_scenario() checks everything it can before anything runs: unknown or missing keys, stage
// types, duplicate names, thresholds. Errors are InputErrors naming file, line and key.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "omni3d/io/config.h"

namespace omni3d {

struct StageSpec {
  std::string name;
  std::string type;
  ConfigNode params;  // an empty map when the scenario gives none
};

struct CheckSpec {
  std::string metric;  // "<stage name>.<metric key>"
  std::optional<double> max;
  std::optional<double> min;
  std::string why;
};

struct Scenario {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  std::vector<StageSpec> stages;
  std::vector<CheckSpec> checks;
};

Scenario load_scenario(const std::filesystem::path& file);

// Scenario files named on the command line: a directory stands for every *.yaml in it, sorted by
// name. InputError for a path that does not exist or a directory without scenarios.
std::vector<std::filesystem::path> expand_scenario_paths(const std::vector<std::string>& paths);

}  // namespace omni3d
