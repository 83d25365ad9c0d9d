#pragma once
// Shared by the unified (refine.cpp) and the physical (physical_calibration.cpp) refinements:
// their solver and the covariance of a calibration's free intrinsics with the board poses
// eliminated.
#include <ceres/ceres.h>

#include <Eigen/Core>
#include <vector>

#include "omni3d/calib/calibration.h"
#include "omni3d/costs/solver_options.h"

namespace omni3d {

// Levenberg-Marquardt with the poses eliminated (DENSE_SCHUR), the options' iterations, tolerances
// and threads, silent.
ceres::Solver::Options calibration_solver_options(const CalibrationOptions& options);

// Covariance of the free intrinsics for unit-variance residuals; false when the data do not
// determine them (the normal matrix, scaled to unit diagonal, has a condition number above
// 1e14: Ceres' rank tolerance for its dense covariance). `intrinsics` is one parameter block
// whose tangent has free_intrinsics columns; each pose is [qx qy qz qw tx ty tz] on a manifold
// with a 6-dimensional tangent, and every residual touches the intrinsics and one pose.
bool free_intrinsics_covariance(ceres::Problem* problem, double* intrinsics,
                                std::vector<Eigen::Matrix<double, 7, 1>>& poses,
                                int free_intrinsics, Eigen::MatrixXd* covariance);

}  // namespace omni3d
