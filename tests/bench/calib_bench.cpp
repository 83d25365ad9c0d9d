// cv::omnidir::calibrate against omni3d's calibrate() on the same synthetic corners (exact
// projections of a known unified camera, 0.1 px Gaussian noise), for 10, 20, 50 and 100 views,
// side by side in one run. Counters per run:
//   views_used     views kept by the calibrator
//   rms_px         the calibrator's own rms
//   xi_err, gamma_rel_err (gamma_u), u0_err, v0_err   against the truth
//   ray_px         mean pixel distance, true rays (sensor frame) through the estimated model vs
//                  the true model (includes the frame tilt that u0, v0 and the tangential terms
//                  trade with the poses)
//   iterations, solve_ms   of the Ceres solves (omni3d; summed over the radial models compared)
//   radial_terms           how many of k1, k2 the information criterion kept (-1: not compared)
//   board_px       mean distance of the board corners through the estimated model and poses vs
//                  their exact, noise-free projections (gauge-free)
// OpenCV's model has gamma_v > 0 only: it is given the same data with the board mirrored
// (y -> -y), which is the same sensor seen with gamma_v -> -gamma_v, k3 -> -k3 (see below).
//
//   ./build/tests/bench/calib_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <opencv2/ccalib/omnidir.hpp>
#include <random>

#include "omni3d/calib/calibration.h"
#include "omni3d/camera_files/conversions.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;
const BoardSpec kBoard{9, 6, 0.04};

// The paper-like sensor (xi 0.96, gamma 348 px, 1024 x 1024) with small lens distortion.
Camera truth_camera() {
  Camera camera = Camera::ideal(0.9612, 347.6, -347.6, 511.5, 511.5);
  camera.params()[Camera::kK1] = -0.02;
  camera.params()[Camera::kK2] = 0.004;
  return camera;
}

struct Data {
  std::vector<CalibrationView> views;
  std::vector<Rigid3d> poses;
  std::vector<std::vector<Eigen::Vector2d>> exact;
};

Rigid3d random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> azimuth(-M_PI, M_PI), zs(-0.2, 0.5), range(0.45, 0.9),
      tilt(-0.6, 0.6), roll(-M_PI, M_PI);
  const double az = azimuth(rng), z = zs(rng), r = std::sqrt(1 - z * z);
  const Eigen::Vector3d centre =
      range(rng) * Eigen::Vector3d(r * std::cos(az), r * std::sin(az), z);
  const Eigen::Quaterniond face =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), centre.normalized());
  const Eigen::Quaterniond q = Eigen::AngleAxisd(tilt(rng), face * Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(tilt(rng), face * Eigen::Vector3d::UnitY()) *
                               face * Eigen::AngleAxisd(roll(rng), Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d middle(0.16, 0.1, 0);
  return Rigid3d(q, centre - q * middle);
}

const Data& data(int views) {
  static std::map<int, Data> cache;
  if (cache.count(views)) return cache[views];
  Data& d = cache[views];
  const Camera camera = truth_camera();
  std::mt19937 rng(1000 + views);
  std::normal_distribution<double> noise(0.0, 0.1);
  while (static_cast<int>(d.views.size()) < views) {
    const Rigid3d pose = random_pose(rng);
    std::vector<Eigen::Vector2d> exact, noisy;
    bool ok = true;
    for (const Eigen::Vector3d& p : kBoard.points()) {
      Eigen::Vector2d px;
      ok = ok && camera.project(pose * p, &px);
      exact.push_back(px);
      noisy.push_back(px + Eigen::Vector2d(noise(rng), noise(rng)));
    }
    if (!ok) continue;
    d.views.push_back({"view" + std::to_string(d.views.size()), noisy});
    d.poses.push_back(pose);
    d.exact.push_back(exact);
  }
  return d;
}

// Mean pixel distance of true rays over the boards' directions through `project` vs the truth.
template <typename Project>
double ray_error(const Data& d, Project project) {
  const Camera truth = truth_camera();
  double sum = 0;
  int count = 0;
  for (const Rigid3d& pose : d.poses) {
    for (const Eigen::Vector3d& p : kBoard.points()) {
      Eigen::Vector2d expected, estimated;
      if (!truth.project(pose * p, &expected) || !project(pose * p, &estimated)) continue;
      sum += (expected - estimated).norm();
      ++count;
    }
  }
  return sum / std::max(1, count);
}

void set_parameter_counters(benchmark::State& state, const Camera& estimate) {
  const Camera truth = truth_camera();
  state.counters["xi_err"] = estimate.xi() - truth.xi();
  state.counters["gamma_rel_err"] = (estimate.gamma_u() - truth.gamma_u()) / truth.gamma_u();
  state.counters["u0_err"] = estimate.u0() - truth.u0();
  state.counters["v0_err"] = estimate.v0() - truth.v0();
}

void run_omni3d(benchmark::State& state, CalibrationOptions options) {
  const Data& d = data(static_cast<int>(state.range(0)));
  options.init.principal_point = Eigen::Vector2d(511.5, 511.5);  // the image centre
  CalibrationReport report;
  for (auto _ : state) {
    report = calibrate(d.views, kBoard, options);
    benchmark::ClobberMemory();  // (DoNotOptimize on a double lvalue garbles it with this GCC)
  }
  state.counters["views_used"] = static_cast<double>(report.views.size());
  state.counters["rms_px"] = report.rms_px;
  state.counters["iterations"] = report.iterations;
  state.counters["radial_terms"] =  // how many of k1, k2 the criterion kept (-1: no comparison)
      static_cast<double>(report.radial_choice);
  state.counters["solve_ms"] = 1e3 * report.solve_seconds;
  set_parameter_counters(state, report.camera);
  state.counters["ray_px"] = ray_error(d, [&](const Eigen::Vector3d& p, Eigen::Vector2d* px) {
    return report.camera.project(p, px);
  });
  double board = 0;
  int count = 0;
  for (size_t v = 0; v < report.views.size(); ++v) {
    for (size_t k = 0; k < d.exact[v].size(); ++k) {
      Eigen::Vector2d px;
      if (!report.camera.project(report.views[v].sensor_from_board * kBoard.points()[k], &px))
        continue;
      board += (px - d.exact[v][k]).norm();
      ++count;
    }
  }
  state.counters["board_px"] = board / std::max(1, count);
}

// The default: k5 held at 0 (calibration.h, default_fixed_intrinsics), the radial terms k1, k2
// chosen by the information criterion (none, k1, k1 + k2 compared).
void BM_Omni3dCalibrate(benchmark::State& state) { run_omni3d(state, {}); }

// k1 and k2 estimated without the comparison (k5 held).
void BM_Omni3dCalibrateAllRadial(benchmark::State& state) {
  CalibrationOptions options;
  options.select_radial_terms = false;
  run_omni3d(state, options);
}

// Every parameter free, k5 too: the xi / gamma / k1 / k2 / k5 valley.
void BM_Omni3dCalibrateK5Free(benchmark::State& state) {
  CalibrationOptions options;
  options.unfix("k5");
  options.select_radial_terms = false;
  run_omni3d(state, options);
}

// The initialisation alone (the (xi, gamma) search with a linear pose per view): its share of
// BM_Omni3dCalibrate.
void BM_Omni3dInitialise(benchmark::State& state) {
  const Data& d = data(static_cast<int>(state.range(0)));
  InitialisationOptions options;
  options.principal_point = Eigen::Vector2d(511.5, 511.5);
  std::vector<std::optional<Rigid3d>> poses;
  std::vector<RejectedView> rejected;
  for (auto _ : state) {
    rejected.clear();
    benchmark::DoNotOptimize(initialise_calibration(d.views, kBoard, options, &poses, &rejected));
  }
  state.counters["views_used"] = static_cast<double>(d.views.size() - rejected.size());
}

void BM_OpenCVOmnidirCalibrate(benchmark::State& state) {
  const Data& d = data(static_cast<int>(state.range(0)));
  // The board mirrored (y -> -y): the same observations from a sensor with gamma_v > 0.
  std::vector<cv::Mat> object_points, image_points;
  for (const CalibrationView& view : d.views) {
    cv::Mat object(1, kBoard.corner_count(), CV_64FC3), image(1, kBoard.corner_count(), CV_64FC2);
    const std::vector<Eigen::Vector3d> points = kBoard.points();
    for (int k = 0; k < kBoard.corner_count(); ++k) {
      object.at<cv::Vec3d>(0, k) = cv::Vec3d(points[k].x(), -points[k].y(), 0);
      image.at<cv::Vec2d>(0, k) = cv::Vec2d(view.corners_px[k].x(), view.corners_px[k].y());
    }
    object_points.push_back(object);
    image_points.push_back(image);
  }
  cv::Mat K, xi, D, idx;
  std::vector<cv::Mat> rvecs, tvecs;
  double rms = 0;
  for (auto _ : state) {
    K = cv::Mat(), xi = cv::Mat(), D = cv::Mat(), idx = cv::Mat();
    try {
      rms = cv::omnidir::calibrate(
          object_points, image_points, cv::Size(1024, 1024), K, xi, D, rvecs, tvecs, 0,
          cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-8), idx);
    } catch (const cv::Exception& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  // Back to our convention: gamma_v = -fy, k3 = -p1.
  OmnidirParams params;
  params.K = cv::Matx33d(K);
  params.D = cv::Vec4d(D.at<double>(0), D.at<double>(1), D.at<double>(2), D.at<double>(3));
  params.xi = xi.at<double>(0);
  Camera estimate = from_omnidir(params);
  estimate.params()[Camera::kGammaV] = -estimate.params()[Camera::kGammaV];
  estimate.params()[Camera::kK3] = -estimate.params()[Camera::kK3];
  estimate.params()[Camera::kAlpha] = -estimate.params()[Camera::kAlpha];
  state.counters["views_used"] = static_cast<double>(idx.total());
  state.counters["rms_px"] = rms;
  set_parameter_counters(state, estimate);
  state.counters["ray_px"] = ray_error(
      d, [&](const Eigen::Vector3d& p, Eigen::Vector2d* px) { return estimate.project(p, px); });
  double board = 0;
  int count = 0;
  for (size_t i = 0; i < idx.total(); ++i) {
    const int v = idx.at<int>(static_cast<int>(i));
    std::vector<cv::Vec3d> object;
    for (const Eigen::Vector3d& p : kBoard.points()) object.emplace_back(p.x(), -p.y(), 0);
    std::vector<cv::Vec2d> projected;
    cv::omnidir::projectPoints(object, projected, rvecs[i], tvecs[i], K, xi.at<double>(0), D);
    for (size_t k = 0; k < projected.size(); ++k) {
      board += (Eigen::Vector2d(projected[k][0], projected[k][1]) - d.exact[v][k]).norm();
      ++count;
    }
  }
  state.counters["board_px"] = board / std::max(1, count);
}

BENCHMARK(BM_Omni3dCalibrate)
    ->Arg(10)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Omni3dCalibrateAllRadial)
    ->Arg(10)
    ->Arg(20)
    ->Arg(100)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Omni3dCalibrateK5Free)
    ->Arg(10)
    ->Arg(20)
    ->Arg(100)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Omni3dInitialise)->Arg(10)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenCVOmnidirCalibrate)
    ->Arg(10)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace omni3d
