// Trajectory metrics on hand-computed cases.
#include "omni3d/eval/trajectory_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omni3d/io/error.h"

namespace omni3d::eval {
namespace {

Rigid3d yaw_pose(double yaw, const Eigen::Vector3d& t) {
  return Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())), t);
}

// A curved reference path: positions on a circle of radius 5, heading along it, one pose a metre
// (roughly), with some height change so that alignment is three-dimensional.
AssociatedPairs curved_reference(int n) {
  AssociatedPairs pairs;
  for (int k = 0; k < n; ++k) {
    const double a = 0.2 * k;
    pairs.t.push_back(k);
    pairs.reference.push_back(
        yaw_pose(a + M_PI / 2, Eigen::Vector3d(5 * std::cos(a), 5 * std::sin(a), 0.1 * k)));
  }
  return pairs;
}

TEST(Alignment, Se3RecoversAKnownTransformAndAteIsZero) {
  AssociatedPairs pairs = curved_reference(20);
  const Rigid3d estimate_from_reference(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Vector3d(3, -1, 2));
  for (const Rigid3d& r : pairs.reference) pairs.estimate.push_back(estimate_from_reference * r);
  const Alignment a = align(pairs, AlignmentKind::kSE3);
  EXPECT_EQ(a.kind, AlignmentKind::kSE3);
  EXPECT_NEAR(a.scale, 1.0, 1e-12);
  const Rigid3d expected = estimate_from_reference.inverse();
  EXPECT_LT(rotation_angle_between(a.reference_from_estimate, expected), 1e-9);
  EXPECT_LT((a.reference_from_estimate.translation - expected.translation).norm(), 1e-9);
  const AbsoluteError ate = absolute_trajectory_error(pairs, a);
  EXPECT_LT(ate.rmse_m, 1e-9);
  EXPECT_LT(ate.rotation_rmse_deg, 1e-6);
  // Without alignment the same estimate is far off.
  EXPECT_GT(absolute_trajectory_error(pairs, align(pairs, AlignmentKind::kNone)).rmse_m, 1.0);
}

TEST(Alignment, Sim3RecoversTheScale) {
  AssociatedPairs pairs = curved_reference(15);
  for (const Rigid3d& r : pairs.reference) {
    pairs.estimate.push_back(Rigid3d(r.rotation, 0.5 * r.translation + Eigen::Vector3d(1, 1, 1)));
  }
  const Alignment a = align(pairs, AlignmentKind::kSim3);
  EXPECT_NEAR(a.scale, 2.0, 1e-9);
  EXPECT_LT(absolute_trajectory_error(pairs, a).rmse_m, 1e-9);
  EXPECT_GT(absolute_trajectory_error(pairs, align(pairs, AlignmentKind::kSE3)).rmse_m, 0.5);
}

TEST(AbsoluteTrajectoryError, HandComputedWithoutAlignment) {
  AssociatedPairs pairs;
  pairs.t = {0, 1, 2};
  pairs.reference = {yaw_pose(0, {0, 0, 0}), yaw_pose(0, {1, 0, 0}), yaw_pose(0, {2, 0, 0})};
  pairs.estimate = {yaw_pose(0, {0, 0.3, 0}), yaw_pose(0, {1, 0, 0.4}), yaw_pose(0, {2, 0, 0})};
  const AbsoluteError ate = absolute_trajectory_error(pairs, align(pairs, AlignmentKind::kNone));
  EXPECT_NEAR(ate.rmse_m, std::sqrt((0.09 + 0.16) / 3.0), 1e-12);
  EXPECT_NEAR(ate.mean_m, 0.7 / 3.0, 1e-12);
  EXPECT_NEAR(ate.median_m, 0.3, 1e-12);
  EXPECT_NEAR(ate.max_m, 0.4, 1e-12);
}

// A straight 10 m reference, one pose a metre; the estimate stretched by 1 % along the path.
AssociatedPairs stretched_line(double stretch) {
  AssociatedPairs pairs;
  for (int k = 0; k <= 10; ++k) {
    pairs.t.push_back(k);
    pairs.reference.push_back(yaw_pose(0, {double(k), 0, 0}));
    pairs.estimate.push_back(yaw_pose(0, {stretch * k, 0, 0}));
  }
  return pairs;
}

TEST(RelativePoseError, ScaleErrorIsItsPercentageAtEveryLength) {
  const RelativeError rpe = relative_pose_error(stretched_line(1.01), {1, 2, 5, 20});
  ASSERT_EQ(rpe.lengths.size(), 3u);  // no 20 m segment in a 10 m path
  EXPECT_EQ(rpe.lengths[0].segments, 10);
  EXPECT_EQ(rpe.lengths[1].segments, 9);
  EXPECT_EQ(rpe.lengths[2].segments, 6);
  for (const RelativeErrorAtLength& at : rpe.lengths) {
    EXPECT_NEAR(at.translation_pct, 1.0, 1e-9) << at.length_m;
    EXPECT_NEAR(at.translation_rmse_m, 0.01 * at.length_m, 1e-9);
    EXPECT_NEAR(at.rotation_deg_per_m, 0.0, 1e-12);
  }
  EXPECT_NEAR(rpe.translation_pct, 1.0, 1e-9);
}

TEST(RelativePoseError, RotationDriftInDegreesPerMetre) {
  AssociatedPairs pairs = stretched_line(1.0);
  for (int k = 0; k <= 10; ++k) pairs.estimate[k] = yaw_pose(0.01 * k, {double(k), 0, 0});
  const RelativeError rpe = relative_pose_error(pairs, {2});
  ASSERT_EQ(rpe.lengths.size(), 1u);
  EXPECT_NEAR(rpe.lengths[0].rotation_deg_per_m, 0.01 * 180.0 / M_PI, 1e-9);
}

TEST(Drift, PercentOfDistanceTravelled) {
  const Drift d = drift(stretched_line(1.02));
  EXPECT_NEAR(d.path_length_m, 10.0, 1e-12);
  EXPECT_NEAR(d.final_error_m, 0.2, 1e-12);
  EXPECT_NEAR(d.final_pct, 2.0, 1e-10);
  EXPECT_NEAR(d.mean_pct, 2.0, 1e-10);  // e_k / d_k = 2 % at every k
  EXPECT_NEAR(d.max_error_m, 0.2, 1e-12);
}

TEST(Drift, StartsFromTheFirstPoseWhateverTheEstimateFrame) {
  AssociatedPairs pairs = stretched_line(1.02);
  const Rigid3d offset = yaw_pose(1.0, {5, 5, 1});
  for (Rigid3d& e : pairs.estimate) e = offset * e;
  EXPECT_NEAR(drift(pairs).final_pct, 2.0, 1e-9);
}

TEST(Associate, MatchesTimeStampsWithinTolerance) {
  const Trajectory est = {{0.0, {}}, {1.0005, {}}, {2.5, {}}, {3.0, {}}};
  const Trajectory ref = {{0.0, {}}, {1.0, {}}, {2.0, {}}, {3.0, {}}};
  const AssociatedPairs pairs = associate(est, ref, 1e-3);
  ASSERT_EQ(pairs.size(), 3);
  EXPECT_DOUBLE_EQ(pairs.t[1], 1.0005);
  EXPECT_DOUBLE_EQ(pairs.t[2], 3.0);
}

TEST(Metrics, TooFewPairsIsAnEstimationError) {
  AssociatedPairs pairs = stretched_line(1.0);
  pairs.t.resize(2);
  pairs.reference.resize(2);
  pairs.estimate.resize(2);
  EXPECT_THROW(align(pairs, AlignmentKind::kSE3), EstimationError);
  EXPECT_THROW(alignment_kind_from_string("se4"), std::invalid_argument);
  EXPECT_EQ(alignment_kind_from_string("sim3"), AlignmentKind::kSim3);
}

}  // namespace
}  // namespace omni3d::eval
