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
//       sweep:                            # optional: run the stage once per variant
//         key: baseline                   # a params key, dots for nesting (sensor.camera.width)
//         values: [0.05, 0.10, 0.20]      # one variant per value
//         labels: [b5cm, b10cm, b20cm]    # optional ([A-Za-z0-9_-]+; default v1, v2, ...)
//         # or, to vary several keys at once:
//         # variants: [{label: small, set: {mirror.a: 0.02, mirror.b: 0.017}}, ...]
//         # or every combination of factors (each a key + values or a variants list), labelled
//         # a_b_c: product: [{key: baseline, values: [...], labels: [...]}, {variants: [...]}]
//         table: [d1m.optimal_mean_pct]   # metrics shown side by side, a row per variant
//         target: {metric: d5m.optimal_mean_pct, max: 2.0, name: "2 % at 5 m"}   # optional
//   baseline_tolerance: {relative: 0.2}   # optional default of every check's tolerance
//   checks:
//     - metric: fidelity.nominal.max_px   # "<stage name>.<metric key>" (nested keys by dots)
//       max: 1.0e-6                       # and/or min: ...
//       why: "the unified model is exact at F'"
//       tolerance: {relative: 0.1, absolute: 1.0e-9}  # optional: how much worse than the
//                                         # stored baseline it may get (run --baseline DIR)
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

// One run of a swept stage: its params with the variant's keys replaced.
struct SweepVariant {
  std::string label;                                    // output folder <stage>/<label>/
  std::vector<std::pair<std::string, ConfigNode>> set;  // dotted params key -> value
  ConfigNode params;                                    // the stage's params with `set` applied
};

// A design target: the variants whose metric meets it are listed (metrics "meeting_target").
struct SweepTarget {
  std::string name;    // shown in the table; default the metric
  std::string metric;  // a metric key of the stage
  std::optional<double> max, min;
  bool met_by(double value) const { return (!max || value <= *max) && (!min || value >= *min); }
};

struct SweepSpec {
  std::vector<SweepVariant> variants;
  std::vector<std::string> table_metrics;  // metric keys of the stage, a column each
  std::optional<SweepTarget> target;
};

struct StageSpec {
  std::string name;
  std::string type;
  ConfigNode params;  // an empty map when the scenario gives none
  // When set, the stage runs once per variant, with the same seed (common random numbers, so
  // designs compare on the same draws); its metrics are {"variants": {label: metrics}}.
  std::optional<SweepSpec> sweep;
};

// How much worse than its stored baseline a metric may get: max(absolute, relative * |baseline|).
// "Worse" follows the check's threshold: larger for max, smaller for min, either way for both.
struct BaselineTolerance {
  double relative = 0.0;  // a fraction of the baseline's magnitude
  double absolute = 0.0;  // in the metric's unit
  double allowed(double baseline) const;
};

struct CheckSpec {
  std::string metric;  // "<stage name>.<metric key>"
  std::optional<double> max;
  std::optional<double> min;
  std::string why;
  BaselineTolerance tolerance;  // the check's own, else the scenario's baseline_tolerance, else 0
};

struct Scenario {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  std::vector<StageSpec> stages;
  std::vector<CheckSpec> checks;
  std::vector<std::string> overrides;  // the --set assignments applied, recorded in metrics.json
};

Scenario load_scenario(const std::filesystem::path& file);

// `omni3d run --set STAGE.KEY=VALUE`: the params key (dots for nesting) of the stage named STAGE
// reads as VALUE (YAML) in every scenario of the run that has such a stage, in each variant of a
// swept one. InputError when the text is not STAGE.KEY=VALUE, when no scenario has the stage, or
// when its params lack the key (a scenario states every key a run may change).
void apply_param_override(std::vector<Scenario>* scenarios, const std::string& assignment);

// Scenario files named on the command line: a directory stands for every *.yaml in it, sorted by
// name. InputError for a path that does not exist or a directory without scenarios.
std::vector<std::filesystem::path> expand_scenario_paths(const std::vector<std::string>& paths);

}  // namespace omni3d
