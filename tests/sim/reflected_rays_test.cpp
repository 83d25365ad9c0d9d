// The renderer's fast per-sample front end against the reference forms it replaces:
// PixelSamples against pixel_sample (the same values), ReflectedRays against
// CatadioptricSensor::pixel_to_reflected_ray (the same rays to rounding) for nominal, displaced,
// tilted and distorted cameras.
#include "omni3d/sim/reflected_rays.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "test_scenes.h"

namespace omni3d::sim {
namespace {

TEST(PixelSamples, SameValuesAsPixelSample) {
  for (const PixelSampling sampling : {PixelSampling::kGrid, PixelSampling::kMultiJittered}) {
    for (const int n : {1, 3, 4, 7}) {
      PixelSamples samples(n, sampling);
      for (const auto& [x, y] : {std::pair{0, 0}, {17, 3}, {511, 1023}, {-2, 40}}) {
        samples.compute(x, y);
        for (int b = 0; b < n; ++b) {
          for (int a = 0; a < n; ++a) {
            const Eigen::Vector2d expected = pixel_sample(x, y, a, b, n, sampling);
            EXPECT_EQ(samples.u(b * n + a), expected.x()) << n << " " << a << " " << b;
            EXPECT_EQ(samples.v(b * n + a), expected.y()) << n << " " << a << " " << b;
          }
        }
      }
    }
  }
}

// A rectangle's samples at once (the renderer's tiles) are pixel_sample's, pixel by pixel; one
// PixelSamples over rectangles of different sizes, as a thread's from tile to tile.
TEST(PixelSamples, RectangleGivesEachPixelsSamples) {
  for (const PixelSampling sampling : {PixelSampling::kGrid, PixelSampling::kMultiJittered}) {
    for (const int n : {1, 2, 4, 7, 9}) {
      PixelSamples tile(n, sampling);
      const int n2 = n * n;
      for (const auto& [x0, y0, x1, y1] :
           {std::array{0, 0, 16, 16}, {-3, 5, 2, 9}, {500, 7, 501, 8}, {1000, 1010, 1024, 1024}}) {
        const int pixels = (x1 - x0) * (y1 - y0);
        std::vector<double> u(static_cast<size_t>(pixels) * n2), v(u.size());
        tile.compute(x0, y0, x1, y1, u.data(), v.data());
        for (int y = y0, p = 0; y < y1; ++y) {
          for (int x = x0; x < x1; ++x, ++p) {
            for (int k = 0; k < n2; ++k) {
              const Eigen::Vector2d expected = pixel_sample(x, y, k % n, k / n, n, sampling);
              ASSERT_EQ(u[p * n2 + k], expected.x()) << n << " " << x << " " << y << " " << k;
              ASSERT_EQ(v[p * n2 + k], expected.y()) << n << " " << x << " " << y << " " << k;
            }
          }
        }
      }
    }
  }
}

// The reference: pixel_to_reflected_ray, the body test and the world transform.
bool reference_ray(const SensorSpec& spec, const Rigid3d& world_from_sensor,
                   const Eigen::Vector2d& pixel, ReflectedRay* out) {
  const CatadioptricSensor sensor = spec.make_sensor();
  const auto hit = sensor.pixel_to_reflected_ray(pixel);
  if (!hit) return false;
  out->to_body = false;
  out->ray.max_distance = 1e30;
  const Eigen::Vector3d c = sensor.camera_centre();
  const double t = (c.z() - hit->point.z()) / hit->reflected.z();
  const Eigen::Vector3d q = hit->point + t * hit->reflected;
  if (spec.camera_body_radius > 0 && t > 0 &&
      std::hypot(q.x() - c.x(), q.y() - c.y()) <= spec.camera_body_radius) {
    out->to_body = true;
    out->ray.max_distance = t;
  }
  out->ray.origin = world_from_sensor * hit->point;
  out->ray.direction = world_from_sensor.rotation * hit->reflected;
  return true;
}

// The small test sensor three ways: nominal, its camera displaced and tilted, and that one with
// a distorted lens (k1 = -0.05 and the given k2).
std::array<SensorSpec, 3> nominal_displaced_distorted(double k2) {
  SensorSpec nominal = testing::small_sensor(128, 0.015);
  SensorSpec displaced = nominal;
  displaced.placement.offset = Eigen::Vector3d(0.002, -0.001, 0.003);
  displaced.placement.tilt = Eigen::Vector3d(0.01, -0.02, 0.03);
  SensorSpec distorted = displaced;
  distorted.camera.k1 = -0.05;
  distorted.camera.k2 = k2;
  return {nominal, displaced, distorted};
}

TEST(ReflectedRays, AgreeWithPixelToReflectedRay) {
  const Rigid3d world_from_sensor(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Vector3d(0.3, -0.2, 1.1));
  for (const SensorSpec& spec : nominal_displaced_distorted(0.01)) {
    const ReflectedRays rays(spec, world_from_sensor);
    int seen = 0, body = 0;
    for (double v = -0.5; v < spec.camera.height; v += 0.73) {
      for (double u = -0.5; u < spec.camera.width; u += 0.61) {
        ReflectedRay fast, reference;
        const bool fast_sees = rays.trace(u, v, &fast);
        const bool reference_sees = reference_ray(spec, world_from_sensor, {u, v}, &reference);
        ASSERT_EQ(fast_sees, reference_sees) << u << " " << v;
        if (!fast_sees) continue;
        ++seen;
        body += fast.to_body;
        EXPECT_LT((fast.ray.origin - reference.ray.origin).norm(), 1e-15);
        EXPECT_LT((fast.ray.direction - reference.ray.direction).norm(), 1e-14);
        EXPECT_EQ(fast.to_body, reference.to_body);
        if (fast.to_body) {
          EXPECT_NEAR(fast.ray.max_distance, reference.ray.max_distance, 1e-14);
        }
      }
    }
    EXPECT_GT(seen, 10000);
    EXPECT_GT(body, 100);
  }
}

// may_see_mirror() is conservative: no point of a rectangle it culls sees the mirror (points on
// a grid over each rectangle, its edges and corners included); it culls the corners of the
// image outside the mirror's disc, and nothing for a distorted lens.
TEST(ReflectedRays, CulledRectanglesSeeNothing) {
  const Rigid3d world_from_sensor(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 1));
  const std::array<SensorSpec, 3> specs = nominal_displaced_distorted(0.0);
  for (const SensorSpec& spec : specs) {
    const ReflectedRays rays(spec, world_from_sensor);
    int culled = 0, total = 0, culled_seeing = 0;
    for (const int size : {4, 8, 16}) {
      for (int y0 = 0; y0 < spec.camera.height; y0 += size) {
        for (int x0 = 0; x0 < spec.camera.width; x0 += size) {
          const double u0 = x0 - 0.5, v0 = y0 - 0.5, u1 = x0 + size - 0.5, v1 = y0 + size - 0.5;
          ++total;
          if (rays.may_see_mirror(u0, v0, u1, v1)) continue;
          ++culled;
          for (double v = v0; v <= v1; v += (v1 - v0) / 32) {
            for (double u = u0; u <= u1; u += (u1 - u0) / 32) {
              ReflectedRay ray;
              culled_seeing += rays.trace(u, v, &ray);
            }
          }
        }
      }
    }
    EXPECT_EQ(culled_seeing, 0);
    if (spec.camera.k1 != 0.0) {
      EXPECT_EQ(culled, 0);
    } else {
      EXPECT_GT(culled, total / 20) << total;
    }
  }
  // Rectangles hugging the mirror's image: culled only when outside it by more than the margin.
  const SensorSpec& nominal = specs[0];
  const ReflectedRays rays(nominal, world_from_sensor);
  int near_culled = 0;
  for (double x0 = 0; x0 < nominal.camera.width; x0 += 0.37) {
    const double y0 = 0.5 * nominal.camera.height;
    if (rays.may_see_mirror(x0, y0, x0 + 0.5, y0 + 0.5)) continue;
    ++near_culled;
    for (double u = x0; u <= x0 + 0.5; u += 0.01) {
      ReflectedRay ray;
      EXPECT_FALSE(rays.trace(u, y0, &ray)) << u;
      EXPECT_FALSE(rays.trace(u, y0 + 0.5, &ray)) << u;
    }
  }
  EXPECT_GT(near_culled, 0);
}

}  // namespace
}  // namespace omni3d::sim
