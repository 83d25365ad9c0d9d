#pragma once
// What `omni3d eval` writes (cmd_eval.cpp): its results in the layout of a scenario's
// metrics.json (one stage, "eval"), so that the report writers and the figure plotter of
// omni3d_reports make report.md, report.html and the PNGs as they do for `omni3d run`.
//
//   nlohmann::json doc = eval_document(inputs, evaluation);
//   doc["stages"]["eval"]["figures"] = eval_figures(dir / "eval", truth, evaluation);
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "omni3d/eval/evaluation.h"

namespace omni3d::apps {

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

}  // namespace omni3d::apps
