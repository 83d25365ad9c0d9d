// Eq 7's corner residual (costs/reprojection_cost.h): the residual is the observed pixel minus the
// projection, and its analytic Jacobians agree with numeric differentiation (ceres::
// GradientChecker, the rotation on its quaternion manifold) for distorted, skewed models.
#include "omni3d/costs/reprojection_cost.h"

#include <gtest/gtest.h>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <memory>

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;

Camera distorted_camera(double xi) {
  Camera camera = Camera::ideal(xi, 347.6, -351.2, 511.5, 508.0);
  camera.params()[Camera::kK1] = -0.08;
  camera.params()[Camera::kK2] = 0.011;
  camera.params()[Camera::kK3] = 0.002;
  camera.params()[Camera::kK4] = -0.0015;
  camera.params()[Camera::kK5] = 0.0007;
  camera.params()[Camera::kAlpha] = 0.003;
  return camera;
}

struct CornerSetup {
  Camera camera;
  Eigen::Quaterniond rotation;
  Eigen::Vector3d translation, point_in_board;
};

class BoardReprojectionCost : public ::testing::TestWithParam<double> {};

CornerSetup corner_setup(double xi) {
  return {distorted_camera(xi),
          Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized())),
          Eigen::Vector3d(0.3, -0.2, 0.35), Eigen::Vector3d(0.12, 0.08, 0.0)};
}

TEST_P(BoardReprojectionCost, ResidualIsObservedMinusProjection) {
  CornerSetup s = corner_setup(GetParam());
  Eigen::Vector2d expected;
  ASSERT_TRUE(s.camera.project(s.rotation * s.point_in_board + s.translation, &expected));
  const Eigen::Vector2d observed = expected + Eigen::Vector2d(0.25, -0.5);
  std::unique_ptr<ceres::CostFunction> cost(
      BoardReprojectionError::Create(observed, s.point_in_board));
  Eigen::Matrix<double, 11, 1> intrinsics = s.camera.params();
  const double* parameters[] = {intrinsics.data(), s.rotation.coeffs().data(),
                                s.translation.data()};
  Eigen::Vector2d residual;
  ASSERT_TRUE(cost->Evaluate(parameters, residual.data(), nullptr));
  EXPECT_NEAR(residual.x(), -0.25, 1e-9);
  EXPECT_NEAR(residual.y(), 0.5, 1e-9);
}

TEST_P(BoardReprojectionCost, JacobiansMatchNumericDifferentiation) {
  CornerSetup s = corner_setup(GetParam());
  std::unique_ptr<ceres::CostFunction> cost(
      BoardReprojectionError::Create(Eigen::Vector2d(400, 300), s.point_in_board));
  ceres::EigenQuaternionManifold quaternion;
  const std::vector<const ceres::Manifold*> manifolds = {nullptr, &quaternion, nullptr};
  ceres::NumericDiffOptions numeric;
  // The checker differentiates by Ridders' method: its first steps must stay inside the model's
  // domain (xi >= 0).
  numeric.ridders_relative_initial_step_size = 1e-4;
  const ceres::GradientChecker checker(cost.get(), &manifolds, numeric);
  Eigen::Matrix<double, 11, 1> intrinsics = s.camera.params();
  double* parameters[] = {intrinsics.data(), s.rotation.coeffs().data(), s.translation.data()};
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(parameters, 1e-6, &results)) << results.error_log;
  // The check can fail: a wrong sign in the quaternion term is far above the tolerance.
  EXPECT_GT(results.jacobians[1].norm(), 1.0);
}

TEST(BoardReprojectionCostDomain, APointOutsideTheModelDoesNotProject) {
  CornerSetup s = corner_setup(0.9);
  std::unique_ptr<ceres::CostFunction> cost(
      BoardReprojectionError::Create(Eigen::Vector2d(400, 300), Eigen::Vector3d::Zero()));
  Eigen::Matrix<double, 11, 1> intrinsics = s.camera.params();
  Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  Eigen::Vector3d behind(0, 0, -1);  // Zs = -1 < -xi: outside the valid domain
  const double* parameters[] = {intrinsics.data(), identity.coeffs().data(), behind.data()};
  Eigen::Vector2d residual;
  EXPECT_FALSE(cost->Evaluate(parameters, residual.data(), nullptr));
}

INSTANTIATE_TEST_SUITE_P(Xi, BoardReprojectionCost, ::testing::Values(0.3, 0.96, 1.3));

}  // namespace
}  // namespace omni3d
