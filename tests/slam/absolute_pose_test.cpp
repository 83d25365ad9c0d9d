// Absolute pose (OpenGV P3P / GP3P in our RANSAC) on exact synthetic rays, then with outliers.
#include "omni3d/slam/absolute_pose.h"

#include <gtest/gtest.h>

#include "synthetic_track.h"

namespace omni3d {
namespace {

struct Correspondences {
  std::vector<BodyRay> rays;
  std::vector<Eigen::Vector3d> points;
};

Correspondences make(std::mt19937_64& rng, const Rigid3d& world_from_low, const StereoRig& rig,
                     int n, bool with_high, double outlier_fraction) {
  std::uniform_real_distribution<double> u(-6, 6), unit(0, 1);
  Correspondences c;
  const Rigid3d low_from_high = rig.high_from_low.inverse();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng) * 0.5);
    const bool high = with_high && i % 2 == 1;
    const Eigen::Vector3d origin = high ? low_from_high.translation : Eigen::Vector3d::Zero();
    Eigen::Vector3d dir = (world_from_low.inverse() * p - origin).normalized();
    if (unit(rng) < outlier_fraction) dir = testing::random_unit(rng);
    c.rays.push_back({origin, dir});
    c.points.push_back(p);
  }
  return c;
}

void expect_pose_near(const Rigid3d& a, const Rigid3d& b, double tol) {
  EXPECT_LT(rotation_angle_between(a, b), tol);
  EXPECT_LT((a.translation - b.translation).norm(), tol);
}

TEST(AbsolutePose, CentralNoiseFreeRecoveryToMicro) {
  std::mt19937_64 rng(3);
  const StereoRig rig = testing::synthetic_rig();
  const Rigid3d truth(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Vector3d(1.0, -0.5, 0.2));
  const Correspondences c = make(rng, truth, rig, 60, false, 0.0);
  const AbsolutePoseReport r = estimate_absolute_pose(c.rays, c.points, {});
  ASSERT_TRUE(r.success);
  EXPECT_EQ(r.num_inliers, 60);
  expect_pose_near(r.world_from_body, truth, 1e-6);
}

TEST(AbsolutePose, NoncentralUsesBothSensorsAndRejectsOutliers) {
  std::mt19937_64 rng(4);
  const StereoRig rig = testing::synthetic_rig();
  const Rigid3d truth(Eigen::Quaterniond(Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ())),
                      Eigen::Vector3d(0.5, 0.2, 0.0));
  const Correspondences c = make(rng, truth, rig, 100, true, 0.3);
  AbsolutePoseOptions options;
  options.noncentral = true;
  const AbsolutePoseReport r = estimate_absolute_pose(c.rays, c.points, options);
  ASSERT_TRUE(r.success);
  EXPECT_GE(r.num_inliers, 55);
  EXPECT_LE(r.num_inliers, 80);
  expect_pose_near(r.world_from_body, truth, 1e-6);
}

TEST(AbsolutePose, NoisyBearingsWithinTolerance) {
  std::mt19937_64 rng(5);
  const StereoRig rig = testing::synthetic_rig();
  const Rigid3d truth(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.5, 0, 0));
  Correspondences c = make(rng, truth, rig, 200, false, 0.0);
  for (BodyRay& r : c.rays) r.direction = testing::perturb(rng, r.direction, 5e-4);
  const AbsolutePoseReport r = estimate_absolute_pose(c.rays, c.points, {});
  ASSERT_TRUE(r.success);
  expect_pose_near(r.world_from_body, truth, 5e-3);
}

TEST(AbsolutePose, TooFewPairsIsNoPoseNotACrash) {
  const AbsolutePoseReport r =
      estimate_absolute_pose({BodyRay{}, BodyRay{}}, {{1, 0, 0}, {0, 1, 0}}, {});
  EXPECT_FALSE(r.success);
}

}  // namespace
}  // namespace omni3d
