#pragma once
// Trajectory error metrics, after evo (evo/core/metrics.py) and rpg_trajectory_evaluation:
// the maths only; tables, plots and files are written elsewhere from these results.
//
//   AssociatedPairs pairs = associate(estimate, truth);
//   Alignment a = align(pairs, AlignmentKind::kSE3);          // Umeyama, records its kind
//   AbsoluteError ate = absolute_trajectory_error(pairs, a);  // ate.rmse_m
//   RelativeError rpe = relative_pose_error(pairs, {5, 10, 20});   // KITTI: % and deg/m per length
//   Drift d = drift(pairs);                                    // the paper's % of distance
//   travelled
//
// Every metric reads poses as world_from_body; the reference is the truth (or any trajectory the
// estimate is scored against). Throws EstimationError when there are too few pairs.
#include <string>
#include <vector>

#include "omni3d/eval/trajectory.h"
#include "omni3d/io/enum_names.h"

namespace omni3d::eval {

enum class AlignmentKind {
  kNone,       // the estimate as it is
  kFirstPose,  // the first estimated pose put on the first reference pose (odometry's view)
  kSE3,        // Umeyama rotation and translation, least squares over every position
  kSim3,       // Umeyama with scale (for monocular estimates)
};
const EnumNames<AlignmentKind>& alignment_kind_names();  // "none", "first_pose", "se3", "sim3"
std::string to_string(AlignmentKind kind);
// Throws std::invalid_argument for a name not in the table.
AlignmentKind alignment_kind_from_string(const std::string& name);

// reference_from_estimate: x_ref = scale * R x_est + t.
struct Alignment {
  AlignmentKind kind = AlignmentKind::kNone;
  Rigid3d reference_from_estimate;
  double scale = 1.0;

  Rigid3d apply(const Rigid3d& world_from_body) const;  // the aligned pose (scale on position)
};

// Umeyama's closed form (Eigen::umeyama) on the positions, or the first-pose / identity forms.
// Needs >= 3 pairs for SE3 and Sim3.
Alignment align(const AssociatedPairs& pairs, AlignmentKind kind);

// The statistics evo prints for a list of errors (evo/core/metrics.py get_all_statistics): std is
// the population's (numpy's default: evo's "std"), sse the sum of squares; all 0 for an empty list.
struct ErrorStatistics {
  int count = 0;
  double rmse = 0, mean = 0, median = 0, std_dev = 0, min = 0, max = 0, sse = 0;
};
ErrorStatistics error_statistics(const std::vector<double>& values);

struct AbsoluteError {
  Alignment alignment;
  int pairs = 0;
  double rmse_m = 0, mean_m = 0, median_m = 0, max_m = 0;  // position error after alignment
  double rotation_rmse_deg = 0;                            // angle of R_ref^T R_aligned
  std::vector<double> errors_m;                            // one per pair
  std::vector<double> rotation_errors_deg;                 // one per pair
};
AbsoluteError absolute_trajectory_error(const AssociatedPairs& pairs, const Alignment& alignment);

// Relative pose error over sub-trajectories of a given path length (KITTI devkit, evo's
// `--delta ... --delta_unit m`): for every start pose i, the first j whose reference path length
// from i reaches `length`; error E = (ref_i^-1 ref_j)^-1 (est_i^-1 est_j); translation |t_E| and
// rotation angle(R_E) divided by that length. No alignment is needed (relative motions).
struct RelativeErrorAtLength {
  double length_m = 0;
  int segments = 0;               // start poses with a long enough continuation
  double translation_pct = 0;     // mean of |t_E| / length * 100
  double rotation_deg_per_m = 0;  // mean of angle(R_E) / length, degrees per metre
  double translation_rmse_m = 0;  // RMS of |t_E|
};
struct RelativeError {
  std::vector<RelativeErrorAtLength> lengths;  // only the lengths with at least one segment
  double translation_pct = 0;  // mean over segments of every length (KITTI's figure)
  double rotation_deg_per_m = 0;
};
RelativeError relative_pose_error(const AssociatedPairs& pairs,
                                  const std::vector<double>& lengths_m);

// Relative pose error per pair of poses `delta` apart (evo_rpe's --delta D --delta_unit m|f with
// --all_pairs): for every start pose i, j = i + delta (frames) or the first j whose reference path
// length from i reaches delta metres (the segments of relative_pose_error); the same error E as
// above, |t_E| in metres and angle(R_E) in degrees, not divided by the length.
enum class DeltaUnit { kFrames, kMetres };
const EnumNames<DeltaUnit>& delta_unit_names();  // "frames", "m"
std::string to_string(DeltaUnit unit);
struct RelativePairErrors {
  double delta = 1;
  DeltaUnit unit = DeltaUnit::kFrames;
  std::vector<int> first, second;  // pose indices of each pair
  std::vector<double> translation_m, rotation_deg;
  ErrorStatistics translation, rotation;
};
// Throws std::invalid_argument for delta <= 0 (or not whole in frames), EstimationError when no
// pair is delta apart.
RelativePairErrors relative_pose_errors(const AssociatedPairs& pairs, double delta, DeltaUnit unit);

// Drift in % of the distance travelled (the paper's "mean error" of section 5.4): with the first
// estimated pose put on the first reference pose, final_pct = |p_est(end) - p_ref(end)| / path *
// 100 and mean_pct = mean over the poses k with d_k >= 10 % of the path of |p_est(k) - p_ref(k)| /
// d_k
// * 100 (the first metres, where any error is a large share of a short distance, left out).
struct Drift {
  double path_length_m = 0;
  double final_error_m = 0;
  double final_pct = 0;
  double mean_pct = 0;
  double max_error_m = 0;
};
Drift drift(const AssociatedPairs& pairs);

}  // namespace omni3d::eval
