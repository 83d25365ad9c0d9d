#pragma once
// What `omni3d eval` writes: its results in the layout of a scenario's metrics.json (one stage,
// "eval"), so that the report writers and the figure plotter of omni3d_reports make report.md,
// report.html and the PNGs as they do for `omni3d run`.
//
//   nlohmann::json doc = eval_document(inputs, evaluation);
//   doc["stages"]["eval"]["figures"] = eval_figures(dir / "eval", truth, evaluation);
//
// The whole command (apps/cmd_eval.cpp parses its flags and checks its output first):
//
//   EvalCommandOptions o;        // the trajectories, their formats, the options, the folder
//   run_eval_command(o, std::cout);
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "omni3d/eval/evaluation.h"

namespace omni3d::pipelines {

inline constexpr const char* kEvalStage = "eval";

// The metrics: poses and their association, the alignment, APE and RPE (translation and rotation,
// each with evo's statistics), the drift (null when the reference does not move).
nlohmann::json eval_metrics(const eval::Evaluation& e, const nlohmann::json& params);
// {"scenario": "eval", "stage_order": ["eval"], "stages": {"eval": {params, metrics, tables}}};
// `params` (the command's inputs and options) are shown as the stage's inputs.
nlohmann::json eval_document(const nlohmann::json& params, const eval::Evaluation& e);
// Writes the plot data into stage_dir (fig_*.json) and returns the figure list: the top view of
// the reference and the aligned estimate with the APE along the distance travelled, and the APE
// and RPE along time (translation and rotation).
nlohmann::json eval_figures(const std::filesystem::path& stage_dir,
                            const eval::Trajectory& reference, const eval::Evaluation& e);
// The lines printed on stdout, as evo prints its statistics.
std::string eval_summary(const eval::Evaluation& e);

// `omni3d eval` after its flags: the output folder was checked (io/output_path.h), and holds
// neither trajectory, before this runs.
struct EvalCommandOptions {
  std::string truth, estimate;                                  // the trajectory files
  std::string truth_format = "auto", estimate_format = "auto";  // trajectory_format_names()
  eval::EvaluationOptions evaluation;
  std::string align = "se3";  // --align as given (the report says it)
  double delta = 1.0;         // ... and --delta, --delta-unit, --max-time-diff
  std::string delta_unit = "frames";
  double max_time_difference_s = 0.01;
  bool plot = false;  // the figures (out/eval/*.png)
  std::string out;    // the folder, written whole (StagingDir) or not at all
};

// Both trajectories read, the estimate scored against the truth (eval::evaluate), out's
// metrics.json, report.md, report.html (and, plot, the figures) written, the statistics on `log`.
void run_eval_command(const EvalCommandOptions& options, std::ostream& log);

}  // namespace omni3d::pipelines
