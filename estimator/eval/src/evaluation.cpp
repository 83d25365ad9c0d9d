#include "omni3d/eval/evaluation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "omni3d/io/error.h"

namespace omni3d::eval {
namespace {

std::string time_range(const Trajectory& t) {
  std::ostringstream out;
  out.precision(15);
  out << t.size() << " poses";
  if (!t.empty()) out << " in [" << t.front().t << ", " << t.back().t << "] s";
  return out.str();
}

AssociatedPairs associated(const Trajectory& reference, const Trajectory& estimate, double max_dt) {
  if (!(max_dt >= 0) || !std::isfinite(max_dt)) {
    throw std::invalid_argument("evaluate: the time tolerance must be finite and >= 0");
  }
  AssociatedPairs pairs = associate(estimate, reference, max_dt);
  const int needed = 2;
  if (pairs.size() < needed) {
    std::ostringstream message;
    message << "only " << pairs.size() << " poses of the estimate (" << time_range(estimate)
            << ") have a reference pose (" << time_range(reference) << ") within " << max_dt
            << " s; at least " << needed << " are needed";
    throw EstimationError(message.str());
  }
  return pairs;
}

}  // namespace

Evaluation evaluate(const Trajectory& reference, const Trajectory& estimate,
                    const EvaluationOptions& options) {
  Evaluation e;
  e.pairs = associated(reference, estimate, options.max_time_difference_s);
  e.ape = absolute_trajectory_error(e.pairs, align(e.pairs, options.alignment));
  e.ape_translation = error_statistics(e.ape.errors_m);
  e.ape_rotation = error_statistics(e.ape.rotation_errors_deg);
  AssociatedPairs aligned = e.pairs;
  for (Rigid3d& p : aligned.estimate) p = e.ape.alignment.apply(p);
  e.aligned = aligned.estimate;
  e.distance_m = distances_travelled(e.pairs.reference);
  e.rpe = relative_pose_errors(aligned, options.delta, options.delta_unit);
  if (e.distance_m.back() > 0) e.drift = drift(e.pairs);
  return e;
}

}  // namespace omni3d::eval
