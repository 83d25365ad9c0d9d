#pragma once
// A scenario is a list of stages; each stage is a function registered by name. A stage reads its
// own parameters (and must leave no key unread: the runner calls check_all_used() on them), does
// its work under ctx.out_dir, and returns its results as JSON:
//
//   {
//     "metrics": {"mean_px": 0.031, "std_px": 0.012, ...},          // numbers, nested objects ok
//     "tables": [{"title": "Table 1 ...", "columns": ["", "paper", "omni3d"],
//                 "rows": [["Mean error (px)", 0.24, 0.031], ...], "note": "..."}],
//     "files": ["calib.yaml", ...]                                   // relative to ctx.out_dir
//   }
//
// The report is written from this JSON alone; thresholds in the scenario name metrics as
// "<stage name>.<metric key>" (nested keys joined by dots).
//
// A stage calls ctx.params_read() once it has read and checked every parameter, before any work
// and before it reads earlier stages' outputs: the runner first runs every stage of every scenario
// up to that call (check_only), so that a typo or a bad value in the last stage is an error before
// the first stage runs.
//
// Stages that score against truth are the only code that reads truth files; the estimator
// functions they call take images or observations only.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "omni3d/io/config.h"

namespace omni3d {
namespace sim {
class RenderCache;
}

struct StageContext {
  std::string scenario_name;
  std::filesystem::path scenario_file;     // the YAML that defined this stage
  std::filesystem::path repo_dir;          // relative paths in scenarios are resolved against this
  std::filesystem::path out_dir;           // this stage's own output folder (exists, empty)
  std::filesystem::path scenario_out_dir;  // the scenario's output folder (earlier stages' outputs)
  std::uint64_t seed = 0;                  // the scenario's seed, mixed with the stage index
  int threads = 0;                         // 0: all cores
  const nlohmann::json* earlier_stages = nullptr;  // {"<stage name>": <stage result>, ...}
  bool check_only = false;  // the check pass: params_read() ends the stage there
  // The renders shared by the scenarios of one run (sim/render_cache.h); null: none.
  sim::RenderCache* render_cache = nullptr;

  // Thrown by params_read() in the check pass (caught by the runner, never an error).
  struct ParamsChecked {};
  void params_read() const {
    if (check_only) throw ParamsChecked{};
  }

  std::filesystem::path resolve(const std::string& relative) const {
    std::filesystem::path p(relative);
    return p.is_absolute() ? p : repo_dir / p;
  }
};

using StageFunction = std::function<nlohmann::json(const ConfigNode& params, StageContext& ctx)>;

// Name -> stage: the table of runner/src/stages/registry.cpp, built on first use.
const std::map<std::string, StageFunction>& stage_registry();

}  // namespace omni3d
