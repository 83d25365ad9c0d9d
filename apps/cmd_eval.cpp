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
// This file parses and checks the flags (the output first: io/output_path.h); the command itself
// is pipelines::run_eval_command (pipelines/eval_report.h: the trajectories read and scored, the
// reports written).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "flag_checks.h"
#include "omni3d/io/error.h"
#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/eval_report.h"
#include "omni3d/pipelines/trajectory_files.h"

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

void run(const EvalArgs& args) {
  check_output_folder(args.out, "--out");
  check_input_outside(args.truth, args.out, "reference");
  check_input_outside(args.estimate, args.out, "estimate");
  pipelines::EvalCommandOptions o;
  o.evaluation = options_of(args);
  o.truth = args.truth;
  o.estimate = args.estimate;
  o.truth_format = args.truth_format;
  o.estimate_format = args.est_format;
  o.align = args.align;
  o.delta = args.delta;
  o.delta_unit = args.delta_unit;
  o.max_time_difference_s = args.max_time_diff_s;
  o.plot = args.plot;
  o.out = args.out;
  pipelines::run_eval_command(o, std::cout);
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
