// UnifiedCamera instantiates with ceres::Jet (for AutoDiffCostFunction in calibration), and
// autodiff derivatives equal the analytic Jacobians.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <random>

#include "omni3d/model/unified_camera.h"

namespace omni3d {
namespace {

TEST(UnifiedCameraJet, AutodiffEqualsAnalyticJacobians) {
  using Camera = UnifiedCamera<double>;
  using Jet = ceres::Jet<double, Camera::N + 3>;  // derivatives w.r.t. params, then the point
  std::mt19937 rng(5);
  auto u = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  int checked = 0;
  for (int c = 0; c < 50; ++c) {
    Camera::VecN p;
    p << u(0.2, 1.2), u(-0.05, 0.05), u(-0.01, 0.01), u(-2e-3, 2e-3), u(-2e-3, 2e-3),
        u(-1e-3, 1e-3), u(-1e-3, 1e-3), u(200, 600), -u(200, 600), u(400, 600), u(400, 600);
    const Camera camera(p);
    const Eigen::Vector3d point(u(-1, 1), u(-1, 1), u(-0.2, 1));
    Eigen::Vector2d px;
    Camera::Mat23 d_point;
    Camera::Mat2N d_params;
    if (!camera.project(point, &px, &d_point, &d_params)) continue;

    UnifiedCamera<Jet>::VecN p_jet;
    for (int i = 0; i < Camera::N; ++i) p_jet[i] = Jet(p[i], i);
    const UnifiedCamera<Jet> camera_jet(p_jet);
    UnifiedCamera<Jet>::Vec3 point_jet;
    for (int i = 0; i < 3; ++i) point_jet[i] = Jet(point[i], Camera::N + i);
    UnifiedCamera<Jet>::Vec2 px_jet;
    ASSERT_TRUE(camera_jet.project(point_jet, &px_jet));
    for (int r = 0; r < 2; ++r) {
      EXPECT_NEAR(px_jet[r].a, px[r], 1e-9);
      for (int k = 0; k < Camera::N; ++k) {
        EXPECT_NEAR(px_jet[r].v[k], d_params(r, k), 1e-9 * (1.0 + std::abs(d_params(r, k))));
      }
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(px_jet[r].v[Camera::N + k], d_point(r, k),
                    1e-9 * (1.0 + std::abs(d_point(r, k))));
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 30);
}

}  // namespace
}  // namespace omni3d
