// The physical (non-central) calibration from synthetic truth: board corners projected through
// the exact reflection (CatadioptricSensor::project_exact, the renderer's geometry) of a camera
// displaced and tilted off F', calibrated with the unified model and then the physical one.
#include "omni3d/calib/physical_calibration.h"

#include <gtest/gtest.h>

#include <random>

#include "omni3d/board/pose_sampling.h"
#include "synthetic.h"

namespace omni3d {
namespace {

using namespace physical;

const BoardSpec kBoard{8, 6, 0.04};
const HyperbolicMirror kMirror{0.0281, 0.0234, 0.03};

CatadioptricSensor true_sensor(const Eigen::Vector3d& offset, const Eigen::Vector2d& tilt_xy) {
  PinholeCamera camera;
  camera.width = camera.height = 1024;
  camera.fx = 0.95 * 512.0 * (kMirror.d() - kMirror.surface_z(kMirror.rim_radius)) /
              kMirror.rim_radius;
  camera.fy = 1.001 * camera.fx;
  camera.cx = 513.2;
  camera.cy = 509.9;
  camera.k1 = -0.01;
  camera.k2 = 0.002;
  const Rigid3d nominal = CatadioptricSensor::nominal_placement(kMirror);
  const Eigen::Vector3d tilt(tilt_xy.x(), tilt_xy.y(), 0.0);
  const Eigen::Quaterniond rotation =
      tilt.norm() > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized()))
                      : Eigen::Quaterniond::Identity();
  return CatadioptricSensor(kMirror, camera,
                            Rigid3d(nominal.rotation * rotation, nominal.translation + offset));
}

// Views whose every corner is seen through the mirror and inside the image.
std::vector<CalibrationView> exact_views(const CatadioptricSensor& sensor, int count,
                                         double noise_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<CalibrationView> views;
  for (int attempt = 0; attempt < 50 * count && static_cast<int>(views.size()) < count;
       ++attempt) {
    const Rigid3d pose = sample_sensor_from_board(rng, kBoard, PoseSampling{});
    CalibrationView view{"view" + std::to_string(views.size()), {}};
    for (const Eigen::Vector3d& point : kBoard.points()) {
      Eigen::Vector2d px;
      if (!sensor.project_exact(pose * point, &px) || px.x() < 0 || px.y() < 0 ||
          px.x() > 1023 || px.y() > 1023) {
        break;
      }
      view.corners_px.push_back(px);
    }
    if (view.corners_px.size() != kBoard.points().size()) continue;
    if (noise_px > 0) testing::add_pixel_noise(rng, noise_px, &view.corners_px);
    views.push_back(view);
  }
  return views;
}

struct Calibrated {
  CalibrationReport unified;
  PhysicalCalibrationReport physical;
};

Calibrated calibrate_both(const std::vector<CalibrationView>& views) {
  CalibrationOptions options;
  options.init.principal_point = Eigen::Vector2d(511.5, 511.5);
  // Both models on the same views: the unified model's misfit is what is measured, not outliers.
  options.outlier_factor = 0.0;
  Calibrated out;
  out.unified = calibrate(views, kBoard, options);
  PhysicalCalibrationOptions physical_options;
  physical_options.mirror = kMirror;
  out.physical = calibrate_physical(out.unified, views, kBoard, physical_options);
  return out;
}

struct Errors {
  double offset_m = 0, tilt_rad = 0, a_rel = 0, b_rel = 0;
};

Errors errors_of(const PhysicalCamera<double>& model, const CatadioptricSensor& truth) {
  const PhysicalCamera<double> expected = PhysicalCamera<double>::from_sensor(truth);
  const Rigid3d estimated = model.sensor_from_camera(), true_pose = truth.sensor_from_camera();
  return {(estimated.translation - true_pose.translation).norm(),
          estimated.rotation.angularDistance(true_pose.rotation),
          std::abs(model.params()[kA] / expected.params()[kA] - 1.0),
          std::abs(model.params()[kB] / expected.params()[kB] - 1.0)};
}

TEST(PhysicalCalibration, NoiseFreeCornersGiveTheTrueSensor) {
  const CatadioptricSensor truth =
      true_sensor(Eigen::Vector3d(2e-3, -0.5e-3, 1e-3), Eigen::Vector2d(0.0087, -0.004));
  const Calibrated fit = calibrate_both(exact_views(truth, 16, 0.0, 1));
  ASSERT_EQ(fit.physical.views.size(), 16u);
  const PhysicalCamera<double> expected = PhysicalCamera<double>::from_sensor(truth);
  for (int i = 0; i < kParams; ++i) {
    const double scale = i == kA || i == kB ? expected.params()[i]
                         : i <= kCy         ? 1.0
                                            : 1e-3;
    EXPECT_NEAR(fit.physical.camera.params()[i], expected.params()[i], 1e-6 * scale) << names()[i];
  }
  std::printf("%s", fit.physical.full().c_str());
  EXPECT_LT(fit.physical.rms_px, 1e-6);
  EXPECT_GT(fit.unified.rms_px, 100.0 * fit.physical.rms_px);
  EXPECT_NE(fit.physical.verdict.find("support the physical"), std::string::npos)
      << fit.physical.verdict;
}

TEST(PhysicalCalibration, ATenthOfAPixelOfNoiseMeetsTheIssuesGoals) {
  const CatadioptricSensor truth =
      true_sensor(Eigen::Vector3d(2e-3, 0.0, 1e-3), Eigen::Vector2d(0.0087, 0.0));
  const Calibrated fit = calibrate_both(exact_views(truth, 24, 0.1, 2));
  const Errors e = errors_of(fit.physical.camera, truth);
  std::printf("offset %.4f mm, tilt %.4f deg, a %.4f %%, b %.4f %%, std a %.3g b %.3g m\n",
              1e3 * e.offset_m, e.tilt_rad * 180 / M_PI, 100 * e.a_rel, 100 * e.b_rel,
              fit.physical.std_dev[kA], fit.physical.std_dev[kB]);
  std::printf("%s", fit.physical.full().c_str());
  EXPECT_TRUE(fit.physical.covariance_ok);
  EXPECT_LT(e.offset_m, 1e-4);
  EXPECT_LT(e.tilt_rad, 0.05 * M_PI / 180);
  EXPECT_LT(e.a_rel, 1e-3);
  EXPECT_LT(e.b_rel, 1e-3);
  // 0.1 px per axis: 0.141 px in 2-D, less the parameters' share of the residuals.
  EXPECT_NEAR(fit.physical.rms_px, 0.1 * std::sqrt(2.0), 0.01);
}

}  // namespace
}  // namespace omni3d
