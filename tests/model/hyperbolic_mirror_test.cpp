#include "omni3d/model/hyperbolic_mirror.h"

#include <gtest/gtest.h>

#include <random>

namespace omni3d {
namespace {

CatadioptricSensor make_nominal_sensor() {
  HyperbolicMirror mirror{0.0281, 0.0234, 0.03};
  PinholeCamera camera;
  camera.fx = camera.fy = 800.0;
  camera.cx = 511.5;
  camera.cy = 511.5;
  camera.width = camera.height = 1024;
  return CatadioptricSensor(mirror, camera, CatadioptricSensor::nominal_placement(mirror));
}

TEST(HyperbolicMirror, ExactReflectionMatchesUnifiedModelAtSecondFocus) {
  const CatadioptricSensor sensor = make_nominal_sensor();
  const UnifiedCamera<double> unified = sensor.unified_camera();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), elevation(-1.2, 0.3), range(0.5, 20.0);
  int compared = 0;
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double az = angle(rng), el = elevation(rng), r = range(rng);
    // Elevation measured from the horizontal plane of the sensor frame; z points to the camera.
    const Eigen::Vector3d point(r * std::cos(el) * std::cos(az), r * std::cos(el) * std::sin(az),
                                -r * std::sin(el));
    Eigen::Vector2d exact, model;
    if (!sensor.project_exact(point, &exact)) continue;
    ASSERT_TRUE(unified.project(point, &model));
    worst = std::max(worst, (exact - model).norm());
    ++compared;
  }
  EXPECT_GT(compared, 1000);
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace omni3d
