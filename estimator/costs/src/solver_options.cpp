#include "omni3d/costs/solver_options.h"

namespace omni3d {

ceres::Solver::Options solver_options(const SolverSettings& settings) {
  ceres::Solver::Options options;
  options.linear_solver_type = settings.linear_solver;
  options.preconditioner_type = settings.preconditioner;
  options.max_num_iterations = settings.max_iterations;
  options.function_tolerance = settings.function_tolerance;
  options.gradient_tolerance = settings.gradient_tolerance;
  options.parameter_tolerance = settings.parameter_tolerance;
  options.num_threads = settings.threads;
  options.logging_type = ceres::SILENT;
  return options;
}

}  // namespace omni3d
