#include "omni3d/geometry/epipolar_curve.h"

#include <gtest/gtest.h>

#include "omni3d/geometry/essential.h"

namespace omni3d {
namespace {

TEST(EpipolarCurve, PassesThroughTheMatchAndSatisfiesEquation11) {
  const UnifiedCamera<double> low = UnifiedCamera<double>::ideal(0.95, 300.0, -300.0, 512, 512);
  const UnifiedCamera<double> high = UnifiedCamera<double>::ideal(0.9, 310.0, -310.0, 510, 515);
  const Rigid3d high_from_low(Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX())),
                              Eigen::Vector3d(0.002, -0.001, 0.1));
  const Eigen::Matrix3d e = essential_from_pose(high_from_low);
  const Eigen::Vector3d point(1.5, -0.7, -0.4);
  Eigen::Vector2d px_low = Eigen::Vector2d::Zero(), px_high = Eigen::Vector2d::Zero();
  ASSERT_TRUE(low.project(point, &px_low));
  ASSERT_TRUE(high.project(high_from_low * point, &px_high));
  EpipolarCurveOptions options;
  options.samples = 20000;
  const auto curves = epipolar_curve(low, high, high_from_low, px_low, options);
  ASSERT_FALSE(curves.empty());
  Eigen::Vector3d bearing_low;
  ASSERT_TRUE(low.lift(px_low, &bearing_low));
  double closest = 1e9;
  for (const Polyline& curve : curves) {
    for (const Eigen::Vector2d& px : curve) {
      closest = std::min(closest, (px - px_high).norm());
      Eigen::Vector3d bearing_high;
      ASSERT_TRUE(high.lift(px, &bearing_high));
      EXPECT_LT(epipolar_angular_error(e, bearing_low, bearing_high), 1e-9);
    }
  }
  EXPECT_LT(closest, 0.1);  // the match lies on the curve (to the sampling step)
}

}  // namespace
}  // namespace omni3d
