// The paper's initialisation (E on bearings at k-1, k; Fig 9; eq 18's scale) on exact data.
#include "omni3d/slam/motion_essential.h"

#include <gtest/gtest.h>

#include "synthetic_track.h"

namespace omni3d {
namespace {

struct TwoFrames {
  std::vector<Eigen::Vector3d> previous, current, points_previous, points_current;
};

TwoFrames make(std::mt19937_64& rng, const Rigid3d& current_from_previous, int n) {
  const testing::BearingPairs pairs =
      testing::make_pairs(rng, current_from_previous, n, M_PI, 1.5, 12.0);
  TwoFrames f{pairs.low, pairs.high, {}, {}};
  for (int i = 0; i < n; i += 3) {  // a third of them were also triangulated by the stereo rig
    f.points_previous.push_back(pairs.points_in_low[i]);
    f.points_current.push_back(current_from_previous * pairs.points_in_low[i]);
  }
  return f;
}

TEST(MotionEssential, NoiseFreeRecoveryWithTheScaleExactFromStereoPoints) {
  std::mt19937_64 rng(11);
  const Rigid3d truth(Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ())),
                      Eigen::Vector3d(0.48, 0.1, 0.02));
  const TwoFrames f = make(rng, truth, 150);
  const EssentialMotion m =
      estimate_motion_essential(f.previous, f.current, f.points_previous, f.points_current, {});
  ASSERT_TRUE(m.success) << m.why_not;
  EXPECT_NEAR(m.scale_m, truth.translation.norm(), 1e-6);
  EXPECT_LT(rotation_angle_between(m.current_from_previous, truth), 1e-6);
  EXPECT_LT((m.current_from_previous.translation - truth.translation).norm(), 1e-6);
  // Fig 9: the chosen candidate reprojects near zero, the other three are aberrant.
  const PoseChoice& c = m.relative.choice;
  for (int i = 0; i < 4; ++i) {
    if (i == c.chosen)
      EXPECT_LT(c.mean_error_rad[i], 1e-6);
    else
      EXPECT_GT(c.mean_error_rad[i], 1e-2);
  }
}

TEST(MotionEssential, NoisyBearingsAndStereoPointsWithinTolerance) {
  std::mt19937_64 rng(12);
  const Rigid3d truth(Eigen::Quaterniond(Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitZ())),
                      Eigen::Vector3d(0.5, -0.05, 0.0));
  TwoFrames f = make(rng, truth, 300);
  for (auto& b : f.previous) b = testing::perturb(rng, b, 3e-4);
  for (auto& b : f.current) b = testing::perturb(rng, b, 3e-4);
  std::normal_distribution<double> depth_noise(0.0, 0.02);
  for (auto& p : f.points_current) p += depth_noise(rng) * p.normalized();
  const EssentialMotion m =
      estimate_motion_essential(f.previous, f.current, f.points_previous, f.points_current, {});
  ASSERT_TRUE(m.success) << m.why_not;
  EXPECT_NEAR(m.scale_m, 0.5025, 0.02);
  EXPECT_LT(rotation_angle_between(m.current_from_previous, truth), 2e-3);
}

TEST(MotionEssential, PureRotationIsReportedNotACrash) {
  std::mt19937_64 rng(13);
  const Rigid3d truth(Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ())),
                      Eigen::Vector3d::Zero());
  const TwoFrames f = make(rng, truth, 100);
  const EssentialMotion m =
      estimate_motion_essential(f.previous, f.current, f.points_previous, f.points_current, {});
  // Without translation E carries no motion: either a clear failure, or a zero-length t from
  // eq 18 with the right rotation.
  if (m.success) {
    EXPECT_LT(m.current_from_previous.translation.norm(), 1e-6);
    EXPECT_LT(rotation_angle_between(m.current_from_previous, truth), 1e-6);
  } else {
    EXPECT_FALSE(m.why_not.empty());
  }
}

TEST(MotionEssential, TooFewStereoPointsForTheScale) {
  std::mt19937_64 rng(14);
  const TwoFrames f = make(rng, Rigid3d(Eigen::Quaterniond::Identity(), {0.5, 0, 0}), 30);
  const EssentialMotion m = estimate_motion_essential(f.previous, f.current, {}, {}, {});
  EXPECT_FALSE(m.success);
  EXPECT_NE(m.why_not.find("eq 18"), std::string::npos);
}

}  // namespace
}  // namespace omni3d
