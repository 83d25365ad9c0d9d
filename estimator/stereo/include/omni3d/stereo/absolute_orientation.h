#pragma once
// Closed-form relative pose from points known in two frames (paper section 3.3, eqs 8-9): the
// rigid motion b_from_a minimising sum |x_b - (R x_a + t)|^2 (Umeyama / Horn, without scale).
//
//   std::vector<Eigen::Vector3d> in_low = ..., in_high = ...;   // the same corners, two frames
//   AbsoluteOrientation fit = absolute_orientation(in_low, in_high);
//   Rigid3d high_from_low = fit.b_from_a;   // fit.rms_m: residual of eq 9
#include <Eigen/Core>
#include <vector>

#include "omni3d/model/rigid3.h"

namespace omni3d {

struct AbsoluteOrientation {
  Rigid3d b_from_a;
  double rms_m = 0.0;  // sqrt of the mean squared residual of eq 9, metres
};

// Needs >= 3 points not all on a line; throws EstimationError otherwise.
AbsoluteOrientation absolute_orientation(const std::vector<Eigen::Vector3d>& points_in_a,
                                         const std::vector<Eigen::Vector3d>& points_in_b);

}  // namespace omni3d
