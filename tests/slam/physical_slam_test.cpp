// The SLAM with the physical (non-central) models (issue 25): synthetic tracks seen by sensors
// whose cameras sit off F' and are tilted, each landmark's pixel the exact reflection off the
// mirror (PhysicalCamera::project, tested against the renderer's reflection in
// tests/model/physical_camera_test.cpp). With the physical models the path comes back exact (the
// unified models' floor beside it: scenarios/model/physical_slam.yaml).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>

#include "cost_check.h"
#include "omni3d/slam/bundle_adjustment.h"
#include "omni3d/slam/stereo_slam.h"
#include "placed_sensor.h"
#include "synthetic_track.h"

namespace omni3d {
namespace {

using testing::camera;
using testing::mirror;
using testing::placed;

// Both models of one placement of both cameras, the high sensor as synthetic_rig's.
struct Rigs {
  StereoRig unified;  // what the front end lifts with; the unified SLAM's whole model
  PhysicalRig physical;
};
Rigs rigs(const Eigen::Vector3d& low_mm, double low_deg, const Eigen::Vector3d& high_mm,
          double high_deg) {
  const CatadioptricSensor low = placed(low_mm, low_deg), high = placed(high_mm, high_deg);
  Rigs r;
  r.unified.low = low.unified_camera();
  r.unified.high = high.unified_camera();
  r.unified.high_from_low = testing::synthetic_rig().high_from_low;
  r.physical = {PhysicalCamera<double>::from_sensor(low), PhysicalCamera<double>::from_sensor(high),
                r.unified.high_from_low};
  return r;
}

// The landmarks each sensor sees through its real mirror, at the pixel the detector reports
// (float), with the unified bearing the front end gives it.
SensorFeatures observe(const PhysicalCamera<double>& truth, const UnifiedCamera<double>& unified,
                       const Rigid3d& sensor_from_world, const testing::SyntheticLandmarks& lm) {
  SensorFeatures f;
  for (int i = 0; i < static_cast<int>(lm.points_in_world.size()); ++i) {
    const Eigen::Vector3d p = sensor_from_world * lm.points_in_world[i];
    Eigen::Vector2d px;
    if (p.norm() > 15.0 || !truth.project(p, &px)) continue;
    if (px.x() < 0 || px.y() < 0 || px.x() > 1023 || px.y() > 1023) continue;
    const cv::KeyPoint kp(static_cast<float>(px.x()), static_cast<float>(px.y()), 3.0f);
    Eigen::Vector3d bearing;
    if (!unified.lift(Eigen::Vector2d(kp.pt.x, kp.pt.y), &bearing)) continue;
    f.keypoints.push_back(kp);
    f.bearings.push_back(bearing.normalized());
    f.descriptors.push_back(lm.descriptors.row(i));
  }
  return f;
}

struct SlamRun {
  eval::Trajectory trajectory;
  std::vector<FrameLog> logs;
  double final_rms_px = 0;
};

SlamRun run(const Rigs& r, bool physical, const std::vector<Rigid3d>& path) {
  std::mt19937_64 rng(31);
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, 1200);
  StereoSlam slam(r.unified, SlamOptions{});
  if (physical) slam.set_physical(r.physical);
  SlamRun out;
  for (int k = 0; k < static_cast<int>(path.size()); ++k) {
    const Rigid3d low_from_world = path[k].inverse();
    const FrameFeatures f{
        observe(r.physical.low, r.unified.low, low_from_world, lm),
        observe(r.physical.high, r.unified.high, r.physical.high_from_low * low_from_world, lm)};
    out.logs.push_back(slam.track(k, k, f));
  }
  out.final_rms_px = slam.finish().final_rms_px;
  out.trajectory = slam.trajectory();
  return out;
}

double max_position_error(const eval::Trajectory& est, const std::vector<Rigid3d>& path) {
  double worst = 0;
  for (const eval::TimedPose& p : est) {
    worst = std::max(
        worst, (p.world_from_body.translation - path[static_cast<int>(p.t)].translation).norm());
  }
  return worst;
}

TEST(PhysicalSlam, DisplacedAndTiltedCamerasTrackExactlyWithThePhysicalModels) {
  const Rigs r = rigs({2, 0, 1}, 0.5, {-1, 2, 0}, 0.3);
  const std::vector<Rigid3d> path = testing::make_path(6);
  const SlamRun physical = run(r, true, path);
  ASSERT_EQ(physical.trajectory.size(), path.size());
  for (std::size_t k = 1; k < physical.logs.size(); ++k) {
    EXPECT_EQ(physical.logs[k].state, TrackState::kTracking) << k << physical.logs[k].message;
    EXPECT_GT(physical.logs[k].inliers, 100);
  }
  EXPECT_LT(max_position_error(physical.trajectory, path), 1e-5);
  EXPECT_LT(physical.final_rms_px, 1e-3);
}

TEST(PhysicalSlam, LiftDropsThePixelsThatMissTheMirrorAndKeepsOrigins) {
  const PhysicalCamera<double> cam = PhysicalCamera<double>::from_sensor(placed({2, 0, 0}, 0));
  SensorFeatures f;
  f.keypoints = {cv::KeyPoint(511.5f, 200.0f, 3), cv::KeyPoint(2.0f, 2.0f, 3),
                 cv::KeyPoint(800.0f, 511.5f, 3)};
  f.descriptors = (cv::Mat_<float>(3, 2) << 1, 2, 3, 4, 5, 6);
  f.bearings.assign(3, Eigen::Vector3d::UnitZ());
  const SensorFeatures lifted = lift_physical(cam, f);
  ASSERT_EQ(lifted.size(), 2);  // the corner pixel sees past the rim
  ASSERT_EQ(lifted.origins.size(), 2u);
  EXPECT_EQ(lifted.descriptors.at<float>(1, 0), 5.0f);
  for (int i = 0; i < 2; ++i) {
    // The origin is on the mirror and the direction leaves it toward the pixel's point.
    EXPECT_NEAR(lifted.origins[i].z(), mirror().surface_z(lifted.origins[i].head<2>().norm()),
                1e-12);
    Eigen::Vector2d px;
    ASSERT_TRUE(cam.project(lifted.origins[i] + 3.0 * lifted.bearings[i], &px));
    EXPECT_NEAR(px.x(), lifted.keypoints[i].pt.x, 1e-6);
    EXPECT_NEAR(px.y(), lifted.keypoints[i].pt.y, 1e-6);
  }
  // Already lifted: unchanged.
  EXPECT_EQ(lift_physical(cam, lifted).origins, lifted.origins);
}

TEST(PhysicalSlam, BundleAdjustmentResidualIsThePhysicalProjection) {
  const Rigs r = rigs({0, 3, 0}, 1.0, {1, 0, 0}, 0.0);
  const Eigen::Vector3d point(1.5, -2.0, 0.3);
  Keyframe kf;
  kf.set_world_from_low(
      Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ())),
              Eigen::Vector3d(0.3, 0.1, 0.0)));
  const Eigen::Vector3d in_high =
      r.physical.high_from_low * (kf.world_from_low().inverse() * point);
  Eigen::Vector2d px;
  ASSERT_TRUE(r.physical.high.project(in_high, &px));
  const Landmark landmark{point, {}};
  const Observation obs{0, Sensor::kHigh, px + Eigen::Vector2d(0.25, -0.5)};
  Eigen::Vector2d residual;
  ASSERT_TRUE(observation_residual(r.unified, kf, landmark, obs, &residual, &r.physical));
  EXPECT_NEAR(residual.x(), -0.25, 1e-9);
  EXPECT_NEAR(residual.y(), 0.5, 1e-9);
  // The unified model of the displaced camera is off by its floor.
  ASSERT_TRUE(observation_residual(r.unified, kf, landmark, obs, &residual));
  EXPECT_GT((residual - Eigen::Vector2d(-0.25, 0.5)).norm(), 0.05);
}

TEST(PhysicalSlam, AnalyticJacobiansMatchAutomaticDifferentiation) {
  const Rigs r = rigs({2, 0, 1}, 0.5, {-1, 2, 0}, 0.3);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const bool high = trial % 2;
    const PhysicalCamera<double>& camera = high ? r.physical.high : r.physical.low;
    const Rigid3d c = high ? r.physical.high_from_low : Rigid3d();
    Eigen::Vector4d q(u(rng), u(rng), u(rng), u(rng));
    q /= q.norm();
    const Eigen::Vector3d t(u(rng), u(rng), u(rng));
    // A point 2-10 m out, 0.3-1.2 rad below the horizon of the sensor (z down toward the camera).
    const double azimuth = M_PI * u(rng), elevation = 0.75 + 0.45 * u(rng);
    const Eigen::Vector3d dir(std::cos(elevation) * std::cos(azimuth),
                              std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
    const Eigen::Quaterniond qq(q[3], q[0], q[1], q[2]);
    const Eigen::Vector3d in_low = c.inverse() * ((6.0 + 4.0 * u(rng)) * dir);
    const Eigen::Vector3d point = qq.inverse() * (in_low - t);
    const Eigen::Vector2d observed(500 + 50 * u(rng), 500 + 50 * u(rng));
    const std::unique_ptr<ceres::CostFunction> autodiff(
        PhysicalRigProjectionError::CreateAutoDiff(camera, c, observed));
    const PhysicalRigProjectionCost analytic(PhysicalProjection(camera), c, observed);
    const double* params[3] = {q.data(), t.data(), point.data()};
    compared += testing::expect_same_cost(*autodiff, analytic, params, trial);
  }
  EXPECT_GT(compared, 15);
}

}  // namespace
}  // namespace omni3d
