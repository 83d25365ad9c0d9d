#pragma once
// One estimate scored against a reference as evo_ape and evo_rpe score it (what `omni3d eval`
// prints and writes): association by time stamp, alignment, the absolute pose error (APE) and the
// relative pose error (RPE) with their translation and rotation parts and evo's statistics, and
// the drift in % of the distance travelled.
//
//   Evaluation e = evaluate(read_trajectory_file("truth.tum"), read_trajectory_file("est.tum"),
//                           {.alignment = AlignmentKind::kSE3, .delta = 1});
//   e.ape_translation.rmse;   // metres
//   e.rpe.rotation.median;    // degrees
#include <optional>
#include <vector>

#include "omni3d/eval/trajectory_metrics.h"

namespace omni3d::eval {

struct EvaluationOptions {
  AlignmentKind alignment = AlignmentKind::kSE3;
  double max_time_difference_s = 0.01;  // evo's --t_max_diff default
  double delta = 1;                     // RPE: poses this far apart (evo's --delta)
  DeltaUnit delta_unit = DeltaUnit::kFrames;
};

struct Evaluation {
  AssociatedPairs pairs;            // the estimate as given, beside its reference pose
  std::vector<Rigid3d> aligned;     // the estimate after the alignment, per pair
  std::vector<double> distance_m;   // the reference's path length up to each pair
  AbsoluteError ape;                // its alignment, per-pair errors
  ErrorStatistics ape_translation;  // metres
  ErrorStatistics ape_rotation;     // degrees
  RelativePairErrors rpe;           // of the aligned estimate (a Sim3 scale counts)
  std::optional<Drift> drift;       // none when the reference does not move
};

// EstimationError when too few poses associate (the message gives both time ranges) or no pair
// is delta apart; std::invalid_argument for a bad delta or tolerance.
Evaluation evaluate(const Trajectory& reference, const Trajectory& estimate,
                    const EvaluationOptions& options);

}  // namespace omni3d::eval
