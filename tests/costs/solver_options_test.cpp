// costs/solver_options.h: the settings' defaults are Ceres' own, so a solve that names only what
// differs is the solve it was before the options were built in one place; every setting reaches
// the options, and logging is silent.
#include "omni3d/costs/solver_options.h"

#include <gtest/gtest.h>

namespace omni3d {
namespace {

TEST(SolverOptions, DefaultsAreCeresDefaults) {
  const ceres::Solver::Options ceres_default;
  const ceres::Solver::Options built = solver_options({});
  EXPECT_EQ(built.minimizer_type, ceres_default.minimizer_type);
  EXPECT_EQ(built.trust_region_strategy_type, ceres_default.trust_region_strategy_type);
  EXPECT_EQ(built.trust_region_strategy_type, ceres::LEVENBERG_MARQUARDT);
  EXPECT_EQ(built.linear_solver_type, ceres::DENSE_QR);  // Ceres' own depends on its build
  EXPECT_EQ(built.preconditioner_type, ceres_default.preconditioner_type);
  EXPECT_EQ(built.max_num_iterations, ceres_default.max_num_iterations);
  EXPECT_EQ(built.function_tolerance, ceres_default.function_tolerance);
  EXPECT_EQ(built.gradient_tolerance, ceres_default.gradient_tolerance);
  EXPECT_EQ(built.parameter_tolerance, ceres_default.parameter_tolerance);
  EXPECT_EQ(built.num_threads, ceres_default.num_threads);
  EXPECT_EQ(built.logging_type, ceres::SILENT);
  std::string why;
  EXPECT_TRUE(built.IsValid(&why)) << why;
}

TEST(SolverOptions, EverySettingReachesTheOptions) {
  const ceres::Solver::Options built = solver_options({.linear_solver = ceres::ITERATIVE_SCHUR,
                                                       .preconditioner = ceres::SCHUR_JACOBI,
                                                       .max_iterations = 17,
                                                       .function_tolerance = 1e-11,
                                                       .gradient_tolerance = 1e-13,
                                                       .parameter_tolerance = 1e-12,
                                                       .threads = 2});
  EXPECT_EQ(built.linear_solver_type, ceres::ITERATIVE_SCHUR);
  EXPECT_EQ(built.preconditioner_type, ceres::SCHUR_JACOBI);
  EXPECT_EQ(built.max_num_iterations, 17);
  EXPECT_EQ(built.function_tolerance, 1e-11);
  EXPECT_EQ(built.gradient_tolerance, 1e-13);
  EXPECT_EQ(built.parameter_tolerance, 1e-12);
  EXPECT_EQ(built.num_threads, 2);
  EXPECT_EQ(built.logging_type, ceres::SILENT);
}

}  // namespace
}  // namespace omni3d
