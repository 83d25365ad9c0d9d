#pragma once
// A bundle adjustment cost with analytic Jacobians against its automatically differentiated
// reference (blocks: rotation 4, translation 3, point 3; residuals 2), at one point.
#include <gtest/gtest.h>

#include <ceres/cost_function.h>

#include <cmath>

namespace omni3d::testing {

// Whether the reference evaluated (the tested cost must agree on that); when it did, the
// residuals to 1e-9 and every Jacobian entry to 1e-7 relative.
inline bool expect_same_cost(const ceres::CostFunction& reference,
                             const ceres::CostFunction& tested, const double* const* params,
                             int trial) {
  double r_ref[2], r_tested[2], j_ref[3][12], j_tested[3][12];
  double* jac_ref[3] = {j_ref[0], j_ref[1], j_ref[2]};
  double* jac_tested[3] = {j_tested[0], j_tested[1], j_tested[2]};
  const bool ok = reference.Evaluate(params, r_ref, jac_ref);
  EXPECT_EQ(tested.Evaluate(params, r_tested, jac_tested), ok) << trial;
  if (!ok) return false;
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(r_tested[i], r_ref[i], 1e-9) << trial;
  const int sizes[3] = {8, 6, 6};
  for (int b = 0; b < 3; ++b) {
    for (int i = 0; i < sizes[b]; ++i) {
      EXPECT_NEAR(j_tested[b][i], j_ref[b][i], 1e-7 * (1.0 + std::abs(j_ref[b][i])))
          << "trial " << trial << " block " << b << " entry " << i;
    }
  }
  return true;
}

}  // namespace omni3d::testing
