// The renderer against scenes whose images are known analytically, and its determinism.
#include <gtest/gtest.h>

#include <cstring>
#include <iostream>

#include "omni3d/sim/render.h"
#include "test_scenes.h"

namespace omni3d::sim {
namespace {

using testing::small_sensor;

// A uniformly lit horizontal plane (a floor) `depth` metres below the sensor's focus.
Scene floor_scene(double depth, double half_size, double albedo) {
  Scene scene;
  scene.background = 0.0;
  scene.lighting.ambient = 0.6;
  scene.lighting.directional.push_back({Eigen::Vector3d(0, 0, -1), 0.4, true});
  QuadObject floor;
  floor.size_x = floor.size_y = 2.0 * half_size;
  floor.material.texture = ConstantTexture{albedo};
  SceneObject object;
  object.name = "floor";
  object.world_from_object = Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, -depth));
  object.shape = floor;
  scene.objects.push_back(object);
  return scene;
}

// A floor reaching almost to the horizon is seen as a disc of radius gamma / xi (the horizon,
// Zs = 0, maps to |m| = 1 / xi, eq 2) whose pixels have radiance albedo * (ambient + sun).
TEST(Render, FloorToTheHorizonIsTheKnownDisc) {
  const SensorSpec spec = small_sensor(256, 0.0);
  const Scene scene = floor_scene(0.5, 200.0, 0.5);
  const Renderer renderer(scene);
  RenderOptions options;
  options.samples_per_axis = 4;
  const RenderedImage image = renderer.render(spec, stacked_rig_from_sensor(0.0), options);
  const UnifiedCamera<double> unified = spec.make_sensor().unified_camera();
  const double horizon_px = unified.gamma_u() / unified.xi();
  double area = 0.0, worst_inside = 0.0, worst_outside = 0.0;
  for (int y = 0; y < image.radiance.rows; ++y) {
    for (int x = 0; x < image.radiance.cols; ++x) {
      const double value = image.radiance.at<float>(y, x);
      area += value / 0.5;
      const double r = std::hypot(x - unified.u0(), y - unified.v0());
      if (r < horizon_px - 2) worst_inside = std::max(worst_inside, std::abs(value - 0.5));
      if (r > horizon_px + 2) worst_outside = std::max(worst_outside, std::abs(value));
    }
  }
  const double expected_area = M_PI * horizon_px * horizon_px;
  std::cout << "[ figure ] floor disc area " << area << " px^2, analytic " << expected_area
            << " (radius " << horizon_px << " px)\n";
  EXPECT_LT(worst_inside, 1e-6);
  EXPECT_LT(worst_outside, 1e-6);
  // The plane ends 0.14 degrees below the horizon: 0.5 % smaller at most.
  EXPECT_NEAR(area / expected_area, 1.0, 0.005);
}

// A finite floor square: every pixel's value is the fraction of its 4 x 4 samples whose
// unified-model ray (exact at F') hits the square, times the radiance.
TEST(Render, FloorSquareMatchesPerPixelPrediction) {
  const SensorSpec spec = small_sensor(128, 0.0);
  const double depth = 0.3, half = 0.4;
  const Scene scene = floor_scene(depth, half, 0.7);
  const Renderer renderer(scene);
  RenderOptions options;
  options.samples_per_axis = 4;
  const Rigid3d world_from_sensor = stacked_rig_from_sensor(0.0);
  const RenderedImage image = renderer.render(spec, world_from_sensor, options);
  const UnifiedCamera<double> unified = spec.make_sensor().unified_camera();
  int differing = 0;
  double worst = 0.0;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      int inside = 0;
      for (int b = 0; b < 4; ++b) {
        for (int a = 0; a < 4; ++a) {
          Eigen::Vector3d bearing;
          if (!unified.lift(pixel_sample(x, y, a, b, 4, options.sampling), &bearing)) {
            continue;
          }
          const Eigen::Vector3d dir = world_from_sensor.rotation * bearing;
          if (dir.z() >= 0) continue;
          const Eigen::Vector3d hit = dir * (depth / -dir.z());
          inside += std::abs(hit.x()) <= half && std::abs(hit.y()) <= half;
        }
      }
      const double expected = 0.7 * inside / 16.0;
      const double error = std::abs(image.radiance.at<float>(y, x) - expected);
      worst = std::max(worst, error);
      differing += error > 1e-6;
    }
  }
  // A stratum centre within rounding of an edge may fall either way: one sample at most, rarely.
  EXPECT_LE(worst, 0.7 / 16.0 + 1e-6);
  EXPECT_LT(differing, 5);
}

TEST(Render, CameraBodyDarkensTheCentreAndMaskMarksTheDisc) {
  SensorSpec spec = small_sensor(128, 0.015);
  spec.body_radiance = 0.0;
  const Scene scene = floor_scene(0.5, 200.0, 0.5);
  const Renderer renderer(scene);
  RenderOptions options;
  options.samples_per_axis = 2;
  const RenderedImage image = renderer.render(spec, stacked_rig_from_sensor(0.0), options);
  EXPECT_EQ(image.radiance.at<float>(64, 64), 0.0f);  // the body at the centre
  EXPECT_EQ(image.mask.at<unsigned char>(64, 64), 0);
  EXPECT_EQ(image.mask.at<unsigned char>(64, 100), 255);  // the floor, in the disc
  EXPECT_NEAR(image.radiance.at<float>(64, 100), 0.5f, 1e-6);
  EXPECT_EQ(image.mask.at<unsigned char>(2, 2), 0);  // outside the rim
}

TEST(Render, SameBytesOnOneAndTwoThreads) {
  Scene scene = floor_scene(0.4, 3.0, 0.5);
  ValueNoiseTexture noise;
  std::get<QuadObject>(scene.objects[0].shape).material.texture = noise;
  const SensorSpec spec = small_sensor(96);
  const Renderer renderer(scene);
  RenderOptions options;
  options.samples_per_axis = 2;
  options.tile_size = 8;
  options.write_range = true;
  options.threads = 1;
  const RenderedImage one = renderer.render(spec, stacked_rig_from_sensor(0.0), options);
  options.threads = 2;
  const RenderedImage two = renderer.render(spec, stacked_rig_from_sensor(0.0), options);
  for (const auto& [a, b] : {std::pair{one.radiance, two.radiance},
                             {one.range, two.range},
                             {one.points, two.points},
                             {one.mask, two.mask}}) {
    ASSERT_EQ(a.total() * a.elemSize(), b.total() * b.elemSize());
    EXPECT_EQ(std::memcmp(a.data, b.data, a.total() * a.elemSize()), 0);
  }
  EXPECT_GT(cv::countNonZero(one.range), 1000);
}

}  // namespace
}  // namespace omni3d::sim
