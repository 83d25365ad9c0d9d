#include "omni3d/geometry/epipolar_curve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "omni3d/geometry/essential.h"
#include "omni3d/geometry/ray_triangulation.h"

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

namespace omni3d {
namespace {

// Two sensors whose cameras are off F' (2 mm across and 1 mm along, tilted 0.5 degree; 1 mm the
// other way), the high one 10 cm above, both frames z down.
struct NonCentralPair {
  PhysicalCamera<double> low, high;
  UnifiedCamera<double> unified;  // of the same mirror and camera at F'
  Rigid3d high_from_low{Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 0.1)};

  NonCentralPair() {
    const HyperbolicMirror mirror{0.0281, 0.0234, 0.03};
    PinholeCamera camera;
    camera.width = camera.height = 1024;
    camera.fx = camera.fy = 1350;
    camera.cx = camera.cy = 511.5;
    const Rigid3d nominal = CatadioptricSensor::nominal_placement(mirror);
    const auto placed = [&](const Eigen::Vector3d& offset, double tilt_rad) {
      return PhysicalCamera<double>::from_sensor(CatadioptricSensor(
          mirror, camera,
          Rigid3d(nominal.rotation *
                      Eigen::Quaterniond(Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX())),
                  nominal.translation + offset)));
    };
    low = placed(Eigen::Vector3d(2e-3, 0, 1e-3), 0.5 * M_PI / 180);
    high = placed(Eigen::Vector3d(-1e-3, 0, 0), 0.0);
    unified = CatadioptricSensor(mirror, camera, nominal).unified_camera();
  }
};

// Every sample of the curve is a pixel whose ray meets the given one (the generalised epipolar
// constraint), the true matches of points on the ray lie on it, and the unified model's curve of
// the same pixel misses them.
TEST(EpipolarCurveNonCentral, PixelsWhoseRaysMeetTheRayAndTheTrueMatchesOnIt) {
  const NonCentralPair pair;
  double unified_miss = 0.0;
  for (int a = 0; a < 8; ++a) {
    const double az = 2 * M_PI * a / 8;
    const Eigen::Vector3d point(1.5 * std::cos(az), 1.5 * std::sin(az), 0.3);
    Eigen::Vector2d px_low, px_high;
    ASSERT_TRUE(pair.low.project(point, &px_low));
    ASSERT_TRUE(pair.high.project(pair.high_from_low * point, &px_high));
    EpipolarCurveOptions options;
    options.samples = 4000;
    const auto curves =
        epipolar_curve_noncentral(pair.low, pair.high, pair.high_from_low, px_low, options);
    ASSERT_FALSE(curves.empty());
    const std::optional<MirrorHit> ray_low = pair.low.lift(px_low);
    ASSERT_TRUE(ray_low);
    const Rigid3d low_from_high = pair.high_from_low.inverse();
    int checked = 0;
    for (const Polyline& line : curves) {
      for (size_t i = 0; i < line.size(); i += 97) {
        const std::optional<MirrorHit> ray_high = pair.high.lift(line[i]);
        if (!ray_high) continue;  // beyond the rim
        const RayTriangulation t = triangulate_rays_midpoint(
            {ray_low->point, ray_low->reflected},
            transformed(low_from_high, {ray_high->point, ray_high->reflected}));
        EXPECT_LT(t.gap_m, 1e-9 * std::max(1.0, std::abs(t.depth_a)));
        ++checked;
      }
    }
    EXPECT_GT(checked, 10);
    EXPECT_LT(distance_to_polylines(curves, px_high), 0.01);
    unified_miss = std::max(
        unified_miss, distance_to_polylines(epipolar_curve(pair.unified, pair.unified,
                                                           pair.high_from_low, px_low, options),
                                            px_high));
  }
  EXPECT_GT(unified_miss, 0.5);
}

}  // namespace
}  // namespace omni3d
