// The model's hot paths: unified project (with and without Jacobians), lift (with the iterative
// undistortion), and the exact reflection map of the real mirror.
//   ./build/tests/bench/model_bench
#include <benchmark/benchmark.h>

#include <random>

#include "omni3d/model/hyperbolic_mirror.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;

Camera distorted_camera() {
  Camera::VecN p;
  p << 0.96, -0.02, 0.004, 3e-4, -2e-4, 1e-4, 0.0, 270.0, -270.0, 511.5, 511.5;
  return Camera(p);
}

std::vector<Eigen::Vector3d> points(int count) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> az(-M_PI, M_PI), el(-1.0, 0.3), range(0.5, 10.0);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < count; ++i) {
    const double a = az(rng), e = el(rng), r = range(rng);
    out.emplace_back(r * std::cos(e) * std::cos(a), r * std::cos(e) * std::sin(a),
                     -r * std::sin(e));
  }
  return out;
}

void BM_UnifiedProject(benchmark::State& state) {
  const Camera camera = distorted_camera();
  const auto pts = points(1024);
  size_t i = 0;
  Eigen::Vector2d px;
  for (auto _ : state) {
    benchmark::DoNotOptimize(camera.project(pts[i++ & 1023], &px));
    benchmark::DoNotOptimize(px);
  }
}
BENCHMARK(BM_UnifiedProject);

void BM_UnifiedProjectWithJacobians(benchmark::State& state) {
  const Camera camera = distorted_camera();
  const auto pts = points(1024);
  size_t i = 0;
  Eigen::Vector2d px;
  Camera::Mat23 d_point;
  Camera::Mat2N d_params;
  for (auto _ : state) {
    benchmark::DoNotOptimize(camera.project(pts[i++ & 1023], &px, &d_point, &d_params));
    benchmark::DoNotOptimize(d_params);
  }
}
BENCHMARK(BM_UnifiedProjectWithJacobians);

void BM_UnifiedLift(benchmark::State& state) {
  const Camera camera = distorted_camera();
  std::vector<Eigen::Vector2d> pixels;
  for (const auto& p : points(1024)) {
    Eigen::Vector2d px;
    if (camera.project(p, &px)) pixels.push_back(px);
  }
  size_t i = 0;
  Eigen::Vector3d bearing;
  for (auto _ : state) {
    benchmark::DoNotOptimize(camera.lift(pixels[i++ % pixels.size()], &bearing));
    benchmark::DoNotOptimize(bearing);
  }
}
BENCHMARK(BM_UnifiedLift);

void BM_ProjectExactDisplaced(benchmark::State& state) {
  const HyperbolicMirror mirror{0.0281, 0.0234, 0.03};
  PinholeCamera pinhole;
  pinhole.fx = pinhole.fy = 1333.6;
  pinhole.cx = pinhole.cy = 511.5;
  pinhole.width = pinhole.height = 1024;
  Rigid3d placement = CatadioptricSensor::nominal_placement(mirror);
  placement.translation.x() += 1e-3;  // off F': no closed form
  const CatadioptricSensor sensor(mirror, pinhole, placement);
  const auto pts = points(1024);
  size_t i = 0;
  Eigen::Vector2d px;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sensor.project_exact(pts[i++ & 1023], &px));
    benchmark::DoNotOptimize(px);
  }
}
BENCHMARK(BM_ProjectExactDisplaced);

}  // namespace
}  // namespace omni3d
