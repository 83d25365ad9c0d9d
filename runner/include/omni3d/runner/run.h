#pragma once
// Runs scenarios: each stage in order, each into its own folder, then metrics.json, the report
// (from metrics.json alone) and, with checks, junit.xml. The scenario's folder is built under a
// staging name and appears only when everything was written (nothing partial on failure).
//
//   RunOptions options;  options.out_dir = "out";  options.check = true;
//   RunSummary summary = run_scenarios({load_scenario("scenarios/model/mirror_fidelity.yaml")},
//                                      options);
//   if (summary.checks_failed > 0) ...   // out/mirror_fidelity/junit.xml says which
//
// Output of one scenario, out_dir/<scenario name>/:
//   <stage name>/...   what each stage wrote
//   metrics.json       {"scenario", "description", "file", "seed", "stage_order",
//                       "stages": {name: stage result}, "checks" (with --check)}; same bytes for
//                       the same scenario and seed
//   report.md, report.html, junit.xml (with --check)
// With several scenarios also out_dir/report.md, report.html (and junit.xml with --check), and
// out_dir/index.html, the front page: every table and check, linking each scenario's report.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "omni3d/runner/scenario.h"

namespace omni3d {

struct RunOptions {
  std::filesystem::path out_dir = "out";  // each scenario writes out_dir/<scenario name>/
  std::filesystem::path repo_dir = ".";   // relative paths in scenarios resolve against this
  bool check = false;                     // evaluate the checks, write junit.xml
  // 0: all cores. A stage runs with them all; a swept stage runs its variants on this many
  // workers at once (each variant's stage with its share), and writes the same bytes as on 1.
  int threads = 0;
  bool progress = false;  // progress lines on stderr
  // With check: compare each check with the stored baseline in this folder (baseline.h) too.
  std::filesystem::path baseline_dir;
  bool update_baseline = false;  // with check: rewrite the baselines in baseline_dir instead
  // When set, every swept variant goes through this cache (variant_cache.h): a stored one is
  // reused (its result and folder), a missing one runs and is stored, one stored for other params
  // or another seed is an InputError. The outputs are the same bytes as without a cache.
  std::filesystem::path variant_cache;
  // With variant_cache and one scenario: run only this variant (an index of list_variants(), e.g.
  // $SLURM_ARRAY_TASK_ID) into the cache, and write no scenario output. The stages before its
  // stage run first (into a folder that is then removed), except the other swept ones.
  std::optional<int> only_variant;
  // The scenarios of one run_scenarios() share their renders (sim/render_cache.h: views traced
  // once, every output the same bytes): at most this many bytes of images kept; 0: no sharing.
  std::size_t render_cache_bytes = std::size_t{1} << 30;
};

struct ScenarioOutcome {
  std::string name;
  std::filesystem::path out_dir;
  nlohmann::json metrics;  // the content of metrics.json
  int checks_run = 0;
  int checks_failed = 0;
};

struct RunSummary {
  std::vector<ScenarioOutcome> scenarios;
  int checks_run = 0;
  int checks_failed = 0;
  std::string brief() const;  // "3 scenarios, 12 checks, 1 failed"
};

// Thrown by the command line when checks failed (the outputs are complete and committed).
class ChecksFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

ScenarioOutcome run_scenario(const Scenario& scenario, const RunOptions& options);
// Every scenario in order; names must be unique. Writes the combined report when several.
RunSummary run_scenarios(const std::vector<Scenario>& scenarios, const RunOptions& options);

// The checks evaluated against a metrics JSON: one entry per check, {"metric", "max"/"min",
// "value" (absent when missing), "passed", "why", "message"}. A missing or non-numeric metric
// fails. With a baseline (load_baseline()), also "baseline" and "tolerance" (the allowed
// worsening), and a check whose value got worse than that fails, as does one without a baseline.
nlohmann::json evaluate_checks(const std::vector<CheckSpec>& checks, const nlohmann::json& metrics,
                               const nlohmann::json* baseline = nullptr);
// JUnit XML: one <testsuite> per scenario, one <testcase> per check, whose properties are the
// value, the threshold and (when compared) the baseline and tolerance.
std::string junit_xml(const std::vector<nlohmann::json>& metrics);

// A stored stage result (a variant cache's result.json, whose "files" are in `stage_dir`): an
// InputError naming the file, and the line or key, when it is not JSON or not a stage's result.
nlohmann::json load_stage_result(const std::filesystem::path& file,
                                 const std::filesystem::path& stage_dir);

// Every variant of every swept stage, in run order: what --only-variant K indexes.
struct VariantRef {
  size_t stage_index = 0;
  size_t variant_index = 0;
  std::string stage, label;
};
std::vector<VariantRef> list_variants(const Scenario& scenario);

// A stage's seed: the scenario seed mixed with the stage's index (splitmix64).
std::uint64_t stage_seed(std::uint64_t scenario_seed, size_t stage_index);

}  // namespace omni3d
