// The physical (non-central) model from synthetic truth: it agrees with the renderer's reflection
// code (CatadioptricSensor::pixel_to_reflected_ray) to 1e-9 px for a displaced and tilted camera
// with lens distortion, lift inverts project, it is the unified model at F', and its Jet
// derivatives equal numeric ones.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <random>

#include "omni3d/model/physical_camera.h"

namespace omni3d {
namespace {

using Model = PhysicalCamera<double>;
using namespace physical;

HyperbolicMirror test_mirror() { return HyperbolicMirror{0.0281, 0.0234, 0.03}; }

// mirror_fidelity's camera: 1024 x 1024, the rim's image 95 % of the half-size.
PinholeCamera test_camera(const HyperbolicMirror& mirror, double k1, double k2) {
  PinholeCamera camera;
  camera.width = camera.height = 1024;
  camera.fx = 0.95 * 512.0 * (mirror.d() - mirror.surface_z(mirror.rim_radius)) / mirror.rim_radius;
  camera.fy = 1.002 * camera.fx;
  camera.cx = 511.5 + 3.2;
  camera.cy = 511.5 - 1.7;
  camera.k1 = k1;
  camera.k2 = k2;
  return camera;
}

// 2 mm across, 1 mm along the axis, tilted 0.5 degree about x (and a little about y and z).
CatadioptricSensor displaced_sensor() {
  const HyperbolicMirror mirror = test_mirror();
  const Rigid3d nominal = CatadioptricSensor::nominal_placement(mirror);
  const Eigen::Vector3d tilt = M_PI / 180.0 * Eigen::Vector3d(0.5, -0.3, 0.2);
  const Rigid3d placement(
      nominal.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized())),
      nominal.translation + Eigen::Vector3d(2e-3, -0.7e-3, 1e-3));
  return CatadioptricSensor(mirror, test_camera(mirror, -0.02, 0.004), placement);
}

TEST(PhysicalCamera, FromSensorKeepsThePlacement) {
  const CatadioptricSensor sensor = displaced_sensor();
  const Model model = Model::from_sensor(sensor);
  EXPECT_EQ(model.invalid_reason(), "");
  EXPECT_NEAR(model.params()[kOffsetX], 2e-3, 1e-15);
  EXPECT_NEAR(model.params()[kTiltX], 0.5 * M_PI / 180.0, 1e-12);
  const Rigid3d back = model.sensor_from_camera();
  EXPECT_LT((back.translation - sensor.camera_centre()).norm(), 1e-15);
  EXPECT_LT(back.rotation.angularDistance(sensor.sensor_from_camera().rotation), 1e-12);
}

// Pixels over the whole mirror disc: their reflected rays by the renderer's code, points along
// them at 0.3-10 m, projected back by the model.
TEST(PhysicalCamera, AgreesWithTheRenderersReflection) {
  const CatadioptricSensor sensor = displaced_sensor();
  const Model model = Model::from_sensor(sensor);
  const double rim_px = sensor.rim_image_radius_px();
  ASSERT_GT(rim_px, 400.0);
  int checked = 0;
  double worst = 0.0;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 36; ++j) {
      const double radius = rim_px * (0.08 + 0.9 * i / 40.0), phi = 2.0 * M_PI * j / 36.0;
      const Eigen::Vector2d px(514.7 + radius * std::cos(phi), 509.8 + radius * std::sin(phi));
      const std::optional<MirrorHit> hit = sensor.pixel_to_reflected_ray(px);
      if (!hit) continue;
      for (double distance : {0.3, 1.0, 10.0}) {
        Eigen::Vector2d projected;
        ASSERT_TRUE(model.project(hit->point + distance * hit->reflected, &projected))
            << px.transpose() << " at " << distance << " m";
        worst = std::max(worst, (projected - px).norm());
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 3 * 1200);
  EXPECT_LT(worst, 1e-9);
}

TEST(PhysicalCamera, LiftInvertsProject) {
  const Model model = Model::from_sensor(displaced_sensor());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), range(1.0, 10.0);
  int checked = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d point = range(rng) * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    Eigen::Vector2d px;
    if (!model.project(point, &px)) continue;
    const std::optional<MirrorHit> ray = model.lift(px);
    ASSERT_TRUE(ray.has_value());
    const Eigen::Vector3d to_point = point - ray->point;
    EXPECT_GT(to_point.dot(ray->reflected), 0.0);
    EXPECT_LT((to_point - to_point.dot(ray->reflected) * ray->reflected).norm(), 1e-10);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(PhysicalCamera, IsTheUnifiedModelAtTheSecondFocus) {
  const HyperbolicMirror mirror = test_mirror();
  const CatadioptricSensor sensor(mirror, test_camera(mirror, 0.0, 0.0),
                                  CatadioptricSensor::nominal_placement(mirror));
  const Model model = Model::from_sensor(sensor);
  const UnifiedCamera<double> unified = sensor.unified_camera();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), range(0.2, 10.0);
  int checked = 0;
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d point = range(rng) * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    Eigen::Vector2d px_model, px_unified;
    if (!model.project(point, &px_model)) continue;
    ASSERT_TRUE(unified.project(point, &px_unified));
    worst = std::max(worst, (px_model - px_unified).norm());
    ++checked;
  }
  EXPECT_GT(checked, 100);
  EXPECT_LT(worst, 1e-9);
}

// Why the corners cannot give the mirror's a and b (scenarios/model/physical_calibration.yaml,
// stage mirror_free): the whole sensor scaled by 5 % about F (a, b and the camera's offset from
// F') sees a point X where the original sees X / 1.05. At F' the sensor is central, so every
// point at 0.15-10 m keeps its pixel to 1e-9 px, and only the rim's image (the rim, of fixed
// radius 0.03 m, seen directly) moves, by 15 px. 2 mm across the axis the pixels move by the
// caustic's parallax, the only other information on the scale: 0.08 px at 0.15 m, 0.014 px at
// 1 m, 0.0015 px at 10 m for the 5 % (0.002 px at 0.15 m for 0.1 %, a tenth of the corners'
// noise, and partly taken up by the board's pose).
TEST(PhysicalCamera, AtTheSecondFocusTheMirrorsScaleMovesOnlyTheRimsImage) {
  const HyperbolicMirror mirror = test_mirror();
  const CatadioptricSensor sensor(mirror, test_camera(mirror, -0.02, 0.004),
                                  CatadioptricSensor::nominal_placement(mirror));
  const auto largest_move = [](const Model& model, double distance) {
    Model scaled = model;
    for (int i : {kA, kB, kOffsetX, kOffsetY, kOffsetZ}) scaled.params()[i] *= 1.05;
    const Model unbounded(model.params(), 10.0), scaled_unbounded(scaled.params(), 10.0);
    double worst = 0.0;
    for (int i = 1; i <= 9; ++i) {
      for (int j = 0; j < 12; ++j) {
        const double radius = 45.0 * i, phi = 2.0 * M_PI * j / 12.0;
        const Eigen::Vector2d px(514.7 + radius * std::cos(phi), 509.8 + radius * std::sin(phi));
        const std::optional<MirrorHit> hit = model.lift(px);
        EXPECT_TRUE(hit) << px.transpose();
        if (!hit) continue;
        Eigen::Vector2d before, after;
        const Eigen::Vector3d point = hit->point + distance * hit->reflected;
        EXPECT_TRUE(unbounded.project(point, &before) && scaled_unbounded.project(point, &after));
        worst = std::max(worst, (after - before).norm());
      }
    }
    return worst;
  };
  const Model central = Model::from_sensor(sensor);
  for (double distance : {0.15, 1.0, 10.0}) EXPECT_LT(largest_move(central, distance), 1e-9);
  Model scaled = central;
  scaled.params()[kA] *= 1.05;
  scaled.params()[kB] *= 1.05;
  Eigen::Vector2d centre, scaled_centre;
  double radius = 0.0, scaled_radius = 0.0;
  ASSERT_TRUE(central.rim_image(&centre, &radius) &&
              scaled.rim_image(&scaled_centre, &scaled_radius));
  EXPECT_GT(std::abs(scaled_radius - radius), 10.0);
  Model across = central;
  across.params()[kOffsetX] = 2e-3;
  EXPECT_GT(largest_move(across, 0.15), 0.05);
  EXPECT_LT(largest_move(across, 10.0), 0.01);
}

TEST(PhysicalCamera, RimImageIsTheSensorsBorderCircle) {
  const CatadioptricSensor sensor = displaced_sensor();
  const Model model = Model::from_sensor(sensor);
  Eigen::Vector2d centre;
  double radius = 0.0;
  ASSERT_TRUE(model.rim_image(&centre, &radius));
  EXPECT_NEAR(radius, sensor.rim_image_radius_px(), 1e-9);
  // The rim's image is centred near the image of the axis: cx + fx * offset / depth and the tilt.
  EXPECT_LT((centre - Eigen::Vector2d(514.7, 509.8)).norm(), 60.0);
}

TEST(PhysicalCamera, PointsBeyondTheRimAreNotSeen) {
  const Model model = Model::from_sensor(displaced_sensor());
  Eigen::Vector2d px;
  // The rim is seen from F 17 degrees below the plane z = 0: bearings further down miss it.
  EXPECT_FALSE(model.project(Eigen::Vector3d(1.0, 0.0, -1.0), &px));
  EXPECT_FALSE(model.project(Eigen::Vector3d(0.0, 0.0, -5.0), &px));
  EXPECT_FALSE(model.project(Eigen::Vector3d::Zero(), &px));
  EXPECT_TRUE(model.project(Eigen::Vector3d(2.0, 1.0, -0.5), &px));
}

TEST(PhysicalCamera, JetDerivativesEqualNumericOnes) {
  using Jet = ceres::Jet<double, kParams + 3>;
  const Model model = Model::from_sensor(displaced_sensor());
  const Eigen::Vector3d point(1.5, -0.8, -0.4);
  PhysicalCamera<Jet>::VecN params;
  for (int i = 0; i < kParams; ++i) params[i] = Jet(model.params()[i], i);
  PhysicalCamera<Jet>::Vec3 point_jet;
  for (int i = 0; i < 3; ++i) point_jet[i] = Jet(point[i], kParams + i);
  PhysicalCamera<Jet>::Vec2 px_jet;
  ASSERT_TRUE(PhysicalCamera<Jet>(params, model.rim_radius()).project(point_jet, &px_jet));
  Eigen::Vector2d px;
  ASSERT_TRUE(model.project(point, &px));
  EXPECT_LT(std::abs(px_jet[0].a - px[0]) + std::abs(px_jet[1].a - px[1]), 1e-10);
  for (int i = 0; i < kParams + 3; ++i) {
    const double step = i < kParams ? 1e-6 * std::max(1e-2, std::abs(model.params()[i])) : 1e-6;
    Model plus = model, minus = model;
    Eigen::Vector3d point_plus = point, point_minus = point;
    if (i < kParams) {
      plus.params()[i] += step;
      minus.params()[i] -= step;
    } else {
      point_plus[i - kParams] += step;
      point_minus[i - kParams] -= step;
    }
    Eigen::Vector2d px_plus, px_minus;
    ASSERT_TRUE(plus.project(point_plus, &px_plus) && minus.project(point_minus, &px_minus));
    const Eigen::Vector2d numeric = (px_plus - px_minus) / (2.0 * step);
    for (int r = 0; r < 2; ++r) {
      EXPECT_NEAR(px_jet[r].v[i], numeric[r], 1e-5 * (1.0 + std::abs(numeric[r])))
          << names()[i < kParams ? i : 0] << " (" << i << ") row " << r;
    }
  }
}

}  // namespace
}  // namespace omni3d
