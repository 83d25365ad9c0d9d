// omni3d run SCENARIO.yaml|DIR ... --out DIR [--check [--baseline DIR [--update-baseline]]]
//            [--set STAGE.KEY=VALUE ...] [--print] [--threads N]
//            [--variant-cache DIR [--only-variant K]] [--list-variants]
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "commands.h"
#include "omni3d/io/output_path.h"
#include "omni3d/reports/report.h"
#include "omni3d/runner/run.h"
#include "omni3d/runner/scenario.h"

namespace omni3d::apps {
namespace {

// Every output of a run against what it reads: the scenarios, the files their stages name (in
// every variant), a --baseline compared with; and --out against the cache and baselines written.
void check_run_outputs(const std::vector<Scenario>& scenarios, const std::string& repo,
                       const std::string& out, const std::string& cache,
                       const std::string& baseline, bool update_baseline) {
  FlagPaths inputs = {{"--baseline", update_baseline ? "" : baseline}};
  for (const Scenario& s : scenarios) {
    inputs.emplace_back("SCENARIO", s.file);
    for (const StageSpec& stage : s.stages) {
      add_files_named_in(stage.params, repo, s.file.string(), &inputs);
      if (!stage.sweep) continue;
      for (const SweepVariant& v : stage.sweep->variants) {
        add_files_named_in(v.params, repo, s.file.string(), &inputs);
      }
    }
  }
  const std::string written_baseline = update_baseline ? baseline : "";
  check_outputs_against_inputs(
      {{"--out", out}, {"--variant-cache", cache}, {"--baseline", written_baseline}}, inputs);
  check_outputs_against_inputs({{"--out", out}},
                               {{"--variant-cache", cache}, {"--baseline", written_baseline}});
}

// Where relative paths in scenarios resolve by default: the data folder at OMNI3D_DATA_FROM_BIN
// from the executable's folder (../share/omni3d): in an install its scenarios/, scenes/ and
// designs/; in a build tree a link to the source tree (apps/CMakeLists.txt); the current folder
// when there is none (a copied executable). No path of the build machine is compiled in.
std::string default_data_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return ".";
  const std::filesystem::path data = (exe.parent_path() / OMNI3D_DATA_FROM_BIN).lexically_normal();
  return std::filesystem::is_directory(data, ec) ? data.string() : ".";
}

}  // namespace

void add_run_command(CLI::App& app) {
  struct Flags {
    std::vector<std::string> scenarios;
    std::string out = "out";
    std::string repo = default_data_dir();
    bool check = false;
    bool print = false;
    int threads = 0;
    std::string baseline;
    bool update_baseline = false;
    std::vector<std::string> overrides;
    std::string variant_cache;
    int only_variant = -1;
    bool list_variants = false;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run scenarios: stages, metrics.json, report.md/.html; --check compares thresholds");
  cmd->add_option("scenarios", flags->scenarios,
                  "scenario files, or directories (every *.yaml in them, sorted)")
      ->required();
  cmd->add_option("--out", flags->out, "output folder; each scenario writes OUT/<name>/")
      ->capture_default_str();
  cmd->add_option("--repo", flags->repo,
                  "folder against which relative paths in scenarios resolve (default: the data "
                  "folder of this omni3d, the source tree of its build or its installed copy; "
                  "else the current folder)")
      ->capture_default_str();
  cmd->add_flag("--check", flags->check,
                "evaluate the scenarios' checks, write junit.xml, exit non-zero on any miss");
  cmd->add_option(
      "--baseline", flags->baseline,
      "with --check: also fail a metric that got worse than its baseline in this folder "
      "(DIR/<scenario>.json) by more than the scenario's tolerance");
  cmd->add_flag("--update-baseline", flags->update_baseline,
                "with --check --baseline DIR: rewrite the baselines from this run instead");
  cmd->add_option("--set", flags->overrides,
                  "STAGE.KEY=VALUE: a stage parameter replaced for this run (recorded in "
                  "metrics.json), e.g. calibration.corner_refinement=raw");
  cmd->add_option("--variant-cache", flags->variant_cache,
                  "store every swept variant's result in DIR/<scenario>/<stage>/<label>/ and reuse "
                  "the stored ones (keyed by params and seed): a run after the tasks merges them");
  CLI::Option* only_variant = cmd->add_option(
      "--only-variant", flags->only_variant,
      "with --variant-cache: run only variant K (0-based, --list-variants) into the "
      "cache, write no scenario output (one task of a job array)");
  cmd->add_flag("--list-variants", flags->list_variants,
                "print the swept variants, 'K STAGE/LABEL' a line, and run nothing");
  cmd->add_flag("--print", flags->print, "print the reports' tables to stdout");
  add_threads_option(
      cmd, "--threads", &flags->threads,
      "worker threads (0: all cores): a stage uses them all, a swept stage runs that many "
      "variants at once; the outputs are the same for any count")
      ->capture_default_str();
  cmd->callback([flags, only_variant]() {
    const bool task = only_variant->count() > 0;
    if (task && flags->variant_cache.empty()) {
      throw FlagError("--only-variant", "needs --variant-cache DIR");
    }
    if (!task && !flags->list_variants) check_output_root(flags->out, "--out");
    // Every scenario is loaded (and so validated) before any of them runs.
    std::vector<Scenario> scenarios;
    for (const auto& file : expand_scenario_paths(flags->scenarios)) {
      scenarios.push_back(load_scenario(file));
    }
    for (const std::string& assignment : flags->overrides) {
      apply_param_override(&scenarios, assignment);
    }
    if ((flags->update_baseline || !flags->baseline.empty()) &&
        (!flags->check || flags->baseline.empty())) {
      throw FlagError("--baseline", "--baseline DIR and --update-baseline need --check");
    }
    if (flags->list_variants) {
      for (const Scenario& s : scenarios) {
        int k = 0;
        for (const VariantRef& v : list_variants(s)) {
          std::cout << k++ << " " << v.stage << "/" << v.label << "\n";
        }
      }
      return;
    }
    check_run_outputs(scenarios, flags->repo, task ? "" : flags->out, flags->variant_cache,
                      flags->baseline, flags->update_baseline);
    RunOptions options;
    options.out_dir = flags->out;
    options.repo_dir = flags->repo;
    options.check = flags->check;
    options.threads = flags->threads;
    options.baseline_dir = flags->baseline;
    options.update_baseline = flags->update_baseline;
    options.variant_cache = flags->variant_cache;
    if (task) options.only_variant = flags->only_variant;
    options.progress = ::isatty(STDERR_FILENO) != 0;
    const RunSummary summary = run_scenarios(scenarios, options);
    if (flags->print) {
      for (const ScenarioOutcome& s : summary.scenarios) {
        std::cout << reports::markdown_tables(s.metrics);
      }
    }
    if (options.progress) std::cerr << "omni3d run: " << summary.brief() << "\n";
    if (summary.checks_failed > 0) {
      std::string failed;
      for (const ScenarioOutcome& s : summary.scenarios) {
        if (s.checks_failed == 0) continue;
        failed += (failed.empty() ? "" : ", ") + (s.out_dir / "junit.xml").string();
      }
      throw ChecksFailed(std::to_string(summary.checks_failed) + " of " +
                         std::to_string(summary.checks_run) + " checks failed (see " + failed +
                         ")");
    }
  });
}

}  // namespace omni3d::apps
