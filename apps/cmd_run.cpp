// omni3d run SCENARIO.yaml|DIR ... --out DIR [--check [--baseline DIR [--update-baseline]]]
//            [--set STAGE.KEY=VALUE ...] [--print] [--threads N]
#include <unistd.h>

#include <iostream>

#include "commands.h"
#include "omni3d/io/output_path.h"
#include "omni3d/reports/report.h"
#include "omni3d/runner/run.h"
#include "omni3d/runner/scenario.h"

namespace omni3d::apps {

void add_run_command(CLI::App& app) {
  struct Flags {
    std::vector<std::string> scenarios;
    std::string out = "out";
    std::string repo = OMNI3D_SOURCE_DIR;
    bool check = false;
    bool print = false;
    int threads = 0;
    std::string baseline;
    bool update_baseline = false;
    std::vector<std::string> overrides;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run scenarios: stages, metrics.json, report.md/.html; --check compares thresholds");
  cmd->add_option("scenarios", flags->scenarios,
                  "scenario files, or directories (every *.yaml in them, sorted)")
      ->required();
  cmd->add_option("--out", flags->out, "output folder; each scenario writes OUT/<name>/")
      ->capture_default_str();
  cmd->add_option("--repo", flags->repo, "folder against which relative paths in scenarios resolve")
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
  cmd->add_flag("--print", flags->print, "print the reports' tables to stdout");
  add_threads_option(cmd, "--threads", &flags->threads,
                     "worker threads for the stages (0: all cores)")
      ->capture_default_str();
  cmd->callback([flags]() {
    check_output_folder(flags->out, "--out");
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
      throw InputError("--baseline", 0, "", "--baseline DIR and --update-baseline need --check");
    }
    RunOptions options;
    options.out_dir = flags->out;
    options.repo_dir = flags->repo;
    options.check = flags->check;
    options.threads = flags->threads;
    options.baseline_dir = flags->baseline;
    options.update_baseline = flags->update_baseline;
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
