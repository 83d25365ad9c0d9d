#pragma once
// Every Ceres solve of omni3d builds its ceres::Solver::Options here, from the few settings that
// differ between the solves (board pose, calibration, stereo refinement, bundle adjustment, pose
// graph, the mirror-fidelity fit). Everything not named keeps Ceres' default: Levenberg-Marquardt
// on a trust region. Logging is always silent.
#include <ceres/solver.h>

namespace omni3d {

struct SolverSettings {
  ceres::LinearSolverType linear_solver = ceres::DENSE_QR;   // Ceres' default depends on its build
  ceres::PreconditionerType preconditioner = ceres::JACOBI;  // used by the iterative solvers
  // The defaults are Ceres' own (tests/costs/solver_options_test.cpp holds them to it).
  int max_iterations = 50;
  double function_tolerance = 1e-6;   // relative change of the cost
  double gradient_tolerance = 1e-10;  // max norm of the projected gradient
  double parameter_tolerance = 1e-8;  // relative step size
  // One thread unless the caller's options say otherwise: Ceres' per-thread sums would make
  // the result depend on the thread count.
  int threads = 1;
};

ceres::Solver::Options solver_options(const SolverSettings& settings);

}  // namespace omni3d
