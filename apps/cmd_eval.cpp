// omni3d eval: an estimated trajectory scored against a reference, as evo_ape and evo_rpe score it.
//
//   omni3d eval TRUTH EST --out DIR [--align se3|sim3|origin|none] [--delta D --delta-unit
//       m|frames] [--max-time-diff S] [--truth-format F] [--est-format F] [--plot]
//
// TRUTH and EST are TUM, EuRoC CSV or KITTI pose files (estimator/eval trajectory_files.h; the
// format from the file unless given). Poses are associated by time stamp (the nearest within
// --max-time-diff, 0.01 s as evo); the estimate is aligned (Umeyama SE3 by default; origin: the
// first pose on the first reference pose); APE and RPE are computed with their translation and
// rotation parts and evo's statistics, and the drift in % of the distance travelled. Writes
// DIR/metrics.json (the results, in a scenario's layout: stages.eval.metrics), DIR/report.md,
// DIR/report.html and with --plot the figures DIR/eval/*.png; prints the statistics.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "eval_report.h"
#include "flag_checks.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/trajectory_files.h"
#include "omni3d/reports/figures.h"
#include "omni3d/reports/report.h"

namespace omni3d::apps {
namespace {

namespace fs = std::filesystem;

struct EvalArgs {
  std::string truth, estimate, out;
  std::string align = "se3", delta_unit = "frames", truth_format = "auto", est_format = "auto";
  double delta = 1.0, max_time_diff_s = 0.01;
  bool plot = false;
};

// An input inside the output folder would go when the folder is replaced.
void check_input_outside(const fs::path& input, const fs::path& out, const std::string& what) {
  const fs::path in = fs::weakly_canonical(fs::absolute(input));
  const fs::path folder = fs::weakly_canonical(fs::absolute(output_folder_path(out)));
  const auto [f, i] = std::mismatch(folder.begin(), folder.end(), in.begin(), in.end());
  if (f == folder.end()) {
    throw FlagError("--out", "'" + out.string() + "' holds the " + what + " '" + input.string() +
                                 "', which replacing the folder would remove; give another --out");
  }
}

eval::EvaluationOptions options_of(const EvalArgs& args) {
  eval::EvaluationOptions o;
  o.alignment = args.align == "origin" ? eval::AlignmentKind::kFirstPose
                                       : eval::alignment_kind_from_string(args.align);
  o.max_time_difference_s = args.max_time_diff_s;
  o.delta = args.delta;
  o.delta_unit = eval::delta_unit_names().parse(args.delta_unit, "delta unit");
  if (o.delta_unit == eval::DeltaUnit::kFrames &&
      (args.delta != std::floor(args.delta) || args.delta > 1e9)) {
    throw FlagError("--delta", "must be a whole number of frames with --delta-unit frames, got " +
                                   std::to_string(args.delta));
  }
  return o;
}

nlohmann::json params_of(const EvalArgs& args, const eval::Trajectory& truth,
                         const eval::Trajectory& estimate) {
  return {{"reference", args.truth},
          {"estimate", args.estimate},
          {"reference_format", args.truth_format},
          {"estimate_format", args.est_format},
          {"reference_poses", truth.size()},
          {"estimate_poses", estimate.size()},
          {"align", args.align},
          {"delta", args.delta},
          {"delta_unit", args.delta_unit},
          {"max_time_difference_s", args.max_time_diff_s}};
}

void run(const EvalArgs& args) {
  check_output_folder(args.out, "--out");
  check_input_outside(args.truth, args.out, "reference");
  check_input_outside(args.estimate, args.out, "estimate");
  const eval::EvaluationOptions options = options_of(args);
  const eval::Trajectory truth = pipelines::read_trajectory_file(
      args.truth, pipelines::trajectory_format_from_string(args.truth_format));
  const eval::Trajectory estimate = pipelines::read_trajectory_file(
      args.estimate, pipelines::trajectory_format_from_string(args.est_format));
  const eval::Evaluation e = eval::evaluate(truth, estimate, options);

  StagingDir out(args.out);  // the folder appears, or is replaced, only when complete
  nlohmann::json doc = eval_document(params_of(args, truth, estimate), e);
  if (args.plot) {
    const fs::path stage_dir = out.path() / kEvalStage;
    fs::create_directories(stage_dir);
    doc["stages"][kEvalStage]["figures"] = eval_figures(stage_dir, truth, e);
  }
  write_json_atomic(out.path() / "metrics.json", doc);
  reports::draw_figures(out.path(), doc);
  write_file_atomic(out.path() / "report.md", reports::markdown_report(doc));
  write_file_atomic(out.path() / "report.html", reports::html_report(doc));
  out.commit();
  std::cout << eval_summary(e);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "score an estimated trajectory against a reference (APE, RPE, drift; as evo)");
  cmd->add_option("truth", args->truth, "reference trajectory (TUM, EuRoC CSV or KITTI poses)")
      ->required();
  cmd->add_option("estimate", args->estimate, "estimated trajectory (the same formats)")
      ->required();
  cmd->add_option("--out", args->out, "output folder (replaced as a whole)")->required();
  cmd->add_option("--align", args->align,
                  "se3 (default: Umeyama), sim3 (with scale), origin (first pose), none")
      ->check(CLI::IsMember({"se3", "sim3", "origin", "none"}));
  cmd->add_option("--delta", args->delta, "RPE: poses this far apart (default 1)")
      ->check(FinitePositive);
  cmd->add_option("--delta-unit", args->delta_unit, "frames (default) or m (reference path)")
      ->check(CLI::IsMember(eval::delta_unit_names().names()));
  cmd->add_option("--max-time-diff", args->max_time_diff_s,
                  "association: largest time difference of two poses, seconds (default 0.01)")
      ->check(FiniteNonNegative);
  for (auto [flag, value] : {std::pair{"--truth-format", &args->truth_format},
                             std::pair{"--est-format", &args->est_format}}) {
    cmd->add_option(flag, *value, "auto (default: from the file), tum, euroc or kitti")
        ->check(CLI::IsMember(pipelines::trajectory_format_names().names()));
  }
  cmd->add_flag("--plot", args->plot, "draw the figures (DIR/eval/*.png, in report.html)");
  cmd->callback([args] { run(*args); });
}

}  // namespace omni3d::apps
