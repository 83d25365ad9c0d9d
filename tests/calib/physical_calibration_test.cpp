// The physical (non-central) calibration from synthetic truth: board corners projected through
// the exact reflection (CatadioptricSensor::project_exact, the renderer's geometry) of a camera
// displaced and tilted off F', calibrated with the unified model and then the physical one.
#include "omni3d/calib/physical_calibration.h"

#include <gtest/gtest.h>

#include <optional>
#include <random>

#include "../board/synthetic.h"
#include "omni3d/board/pose_sampling.h"
#include "omni3d/io/error.h"
#include "omni3d/pipelines/calib_files.h"

namespace omni3d {
namespace {

using namespace physical;

const BoardSpec kBoard{8, 6, 0.04};
const HyperbolicMirror kMirror{0.0281, 0.0234, 0.03};

CatadioptricSensor true_sensor(const Eigen::Vector3d& offset, const Eigen::Vector2d& tilt_xy) {
  PinholeCamera camera;
  camera.width = camera.height = 1024;
  camera.fx =
      0.95 * 512.0 * (kMirror.d() - kMirror.surface_z(kMirror.rim_radius)) / kMirror.rim_radius;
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
  for (int attempt = 0; attempt < 50 * count && static_cast<int>(views.size()) < count; ++attempt) {
    const Rigid3d pose = sample_sensor_from_board(rng, kBoard, PoseSampling{});
    CalibrationView view{"view" + std::to_string(views.size()), {}};
    for (const Eigen::Vector3d& point : kBoard.points()) {
      Eigen::Vector2d px;
      if (!sensor.project_exact(pose * point, &px) || px.x() < 0 || px.y() < 0 || px.x() > 1023 ||
          px.y() > 1023) {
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

// The exact rim image of `truth` as the border circle's observation.
RimObservation exact_rim(const CatadioptricSensor& truth) {
  RimObservation rim;
  EXPECT_TRUE(PhysicalCamera<double>::from_sensor(truth).rim_image(&rim.centre, &rim.radius_px));
  return rim;
}

Calibrated calibrate_both(const std::vector<CalibrationView>& views,
                          const std::optional<RimObservation>& rim,
                          const HyperbolicMirror& nominal = kMirror) {
  CalibrationOptions options;
  options.init.principal_point = Eigen::Vector2d(511.5, 511.5);
  // Both models on the same views: the unified model's misfit is what is measured, not outliers.
  options.outlier_factor = 0.0;
  Calibrated out;
  out.unified = calibrate(views, kBoard, options);
  PhysicalCalibrationOptions physical_options;
  physical_options.mirror = nominal;
  physical_options.rim = rim;
  out.physical = calibrate_physical(out.unified, views, kBoard, physical_options);
  return out;
}

TEST(PhysicalCalibration, NoiseFreeCornersGiveTheTrueSensor) {
  const CatadioptricSensor truth =
      true_sensor(Eigen::Vector3d(2e-3, -0.5e-3, 1e-3), Eigen::Vector2d(0.0087, -0.004));
  const Calibrated fit = calibrate_both(exact_views(truth, 16, 0.0, 1), exact_rim(truth));
  ASSERT_EQ(fit.physical.views.size(), 16u);
  EXPECT_FALSE(fit.physical.scale_held);
  EXPECT_FALSE(fit.physical.fixed[kA]);
  EXPECT_FALSE(fit.physical.fixed[kB]);
  const PhysicalCamera<double> expected = PhysicalCamera<double>::from_sensor(truth);
  for (int i = 0; i < kParams; ++i) {
    const double scale = i == kA || i == kB ? expected.params()[i] : i <= kCy ? 1.0 : 1e-3;
    EXPECT_NEAR(fit.physical.camera.params()[i], expected.params()[i], 1e-6 * scale) << names()[i];
  }
  EXPECT_LT(fit.physical.rms_px, 1e-6);
  EXPECT_GT(fit.unified.rms_px, 100.0 * fit.physical.rms_px);
  EXPECT_NE(fit.physical.verdict.find("support the physical"), std::string::npos)
      << fit.physical.verdict;
}

// Without the border circle the corners do not tell the mirror's scale: a is held at its nominal
// value (here 2 % off the truth) and reported so, b / a is fitted; the start a 2 % too large,
// with a and b both asked free, gives a sensor that reprojects the noise-free corners to
// within the scale's small parallax, with a exactly the nominal.
TEST(PhysicalCalibration, WithoutTheRimTheMirrorsScaleIsHeldAndSaidSo) {
  const CatadioptricSensor truth =
      true_sensor(Eigen::Vector3d(2e-3, -0.5e-3, 1e-3), Eigen::Vector2d(0.0087, -0.004));
  const HyperbolicMirror nominal{1.02 * kMirror.a, kMirror.b, kMirror.rim_radius};
  const Calibrated fit = calibrate_both(exact_views(truth, 12, 0.0, 1), std::nullopt, nominal);
  EXPECT_TRUE(fit.physical.scale_held);
  EXPECT_TRUE(fit.physical.fixed[kA]);
  EXPECT_FALSE(fit.physical.fixed[kB]);
  EXPECT_EQ(fit.physical.camera.params()[kA], nominal.a);
  EXPECT_EQ(fit.physical.std_dev[kA], 0.0);
  EXPECT_NE(fit.physical.full().find("the mirror's scale"), std::string::npos);
  EXPECT_NE(pipelines::physical_calibration_yaml(fit.physical, 1024, 1024).find("scale_note"),
            std::string::npos);
  EXPECT_LT(fit.physical.rms_px, 0.05);
}

// With 0.1 px of noise the corners alone hardly determine the mirror's scale
// (physical_calibration.h): the mirror's drawing gives a and b, its rim's image the camera's
// distance. The pose and the intrinsics then lie within 3 of their reported standard deviations of
// the truth.
TEST(PhysicalCalibration, ATenthOfAPixelOfNoiseLiesWithinThreeSigma) {
  const CatadioptricSensor truth =
      true_sensor(Eigen::Vector3d(2e-3, 0.0, 1e-3), Eigen::Vector2d(0.0087, 0.0));
  const std::vector<CalibrationView> views = exact_views(truth, 24, 0.1, 2);
  CalibrationOptions options;
  options.init.principal_point = Eigen::Vector2d(511.5, 511.5);
  options.outlier_factor = 0.0;
  const CalibrationReport unified = calibrate(views, kBoard, options);
  PhysicalCalibrationOptions physical_options;
  physical_options.mirror = kMirror;
  physical_options.fix("a");
  physical_options.fix("b");
  RimObservation rim;
  const PhysicalCamera<double> expected = PhysicalCamera<double>::from_sensor(truth);
  ASSERT_TRUE(expected.rim_image(&rim.centre, &rim.radius_px));
  rim.centre += Eigen::Vector2d(0.08, -0.05);  // the border circle's error
  rim.radius_px -= 0.1;
  physical_options.rim = rim;
  const PhysicalCalibrationReport fit =
      calibrate_physical(unified, views, kBoard, physical_options);
  ASSERT_TRUE(fit.covariance_ok) << fit.covariance_message;
  int checked = 0;
  for (int i = kFx; i < kParams; ++i) {
    if (fit.fixed[i]) continue;
    EXPECT_LT(std::abs(fit.camera.params()[i] - expected.params()[i]), 3.0 * fit.std_dev[i])
        << names()[i];
    EXPECT_GT(fit.std_dev[i], 0.0) << names()[i];
    ++checked;
  }
  EXPECT_EQ(checked, 11);
  // 0.1 px per axis: 0.141 px in 2-D, less the parameters' share of the residuals.
  EXPECT_NEAR(fit.rms_px, 0.1 * std::sqrt(2.0), 0.01);
  EXPECT_LT(fit.rms_px, unified.rms_px);
}

TEST(PhysicalCalibration, UnknownParameterNamesAreBadInput) {
  PhysicalCalibrationOptions options;
  EXPECT_THROW(options.fix("xi"), std::invalid_argument);
  options.fix("offset_z");
  EXPECT_TRUE(options.fixed[kOffsetZ]);
}

}  // namespace
}  // namespace omni3d
