// evaluate() against answers computed independently, by hand, on trajectories built to have them:
// a pure offset, a rotation of the world, a scale, and noise of known variance.
#include "omni3d/eval/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "omni3d/io/error.h"

namespace omni3d::eval {
namespace {

// A planar loop with a height change: pose k at t = 0.1 k s on an ellipse, heading along it.
Trajectory reference(int n) {
  Trajectory t;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    const Eigen::Vector3d p(6 * std::cos(a), 3 * std::sin(a), 0.5 * std::sin(2 * a));
    t.push_back(
        {0.1 * k, Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())), p)});
  }
  return t;
}

Trajectory moved(const Trajectory& t, const Rigid3d& left, double scale = 1.0) {
  Trajectory out = t;
  for (TimedPose& p : out) {
    p.world_from_body =
        left * Rigid3d(p.world_from_body.rotation, scale * p.world_from_body.translation);
  }
  return out;
}

EvaluationOptions with(AlignmentKind alignment, double delta = 1,
                       DeltaUnit unit = DeltaUnit::kFrames) {
  EvaluationOptions o;
  o.alignment = alignment;
  o.delta = delta;
  o.delta_unit = unit;
  return o;
}

void expect_all(const ErrorStatistics& s, double value, double tolerance) {
  EXPECT_NEAR(s.rmse, value, tolerance);
  EXPECT_NEAR(s.mean, value, tolerance);
  EXPECT_NEAR(s.median, value, tolerance);
  EXPECT_NEAR(s.min, value, tolerance);
  EXPECT_NEAR(s.max, value, tolerance);
  EXPECT_NEAR(s.std_dev, 0.0, tolerance);
}

TEST(ErrorStatistics, HandComputed) {
  const ErrorStatistics s = error_statistics({4, 1, 3, 2});
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.std_dev, std::sqrt(1.25));  // population std: numpy's and evo's
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 4);
  EXPECT_DOUBLE_EQ(s.sse, 30);
}

TEST(Evaluate, PureOffsetIsItsLengthWithoutAlignmentAndZeroWithIt) {
  const Trajectory truth = reference(200);
  const Eigen::Vector3d offset(0.3, -0.4, 1.2);  // |offset| = 1.3
  const Trajectory est = moved(truth, Rigid3d(Eigen::Quaterniond::Identity(), offset));
  const Evaluation none = evaluate(truth, est, with(AlignmentKind::kNone));
  EXPECT_EQ(none.pairs.size(), 200);
  expect_all(none.ape_translation, 1.3, 1e-12);
  expect_all(none.ape_rotation, 0.0, 1e-6);
  EXPECT_NEAR(none.ape_translation.sse, 200 * 1.69, 1e-9);
  expect_all(none.rpe.translation, 0.0, 1e-12);  // a constant offset moves no relative motion
  EXPECT_EQ(none.rpe.translation.count, 199);
  for (AlignmentKind k : {AlignmentKind::kSE3, AlignmentKind::kSim3, AlignmentKind::kFirstPose}) {
    EXPECT_LT(evaluate(truth, est, with(k)).ape_translation.max, 1e-9) << to_string(k);
  }
  ASSERT_TRUE(none.drift);
  EXPECT_NEAR(none.drift->final_pct, 0.0, 1e-9);  // the first pose put on the truth's
}

TEST(Evaluate, RotatedWorldMovesEachPositionByTheChordOfItsAngle) {
  const Trajectory truth = reference(120);
  const double angle = 0.4;  // about z: |R p - p| = 2 sin(angle / 2) |p_xy|
  const Rigid3d turn(Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())),
                     Eigen::Vector3d::Zero());
  const Evaluation none = evaluate(truth, moved(truth, turn), with(AlignmentKind::kNone));
  for (int k = 0; k < none.pairs.size(); ++k) {
    const double chord =
        2 * std::sin(angle / 2) * truth[k].world_from_body.translation.head<2>().norm();
    EXPECT_NEAR(none.ape.errors_m[k], chord, 1e-12) << k;
    EXPECT_NEAR(none.ape.rotation_errors_deg[k], angle * 180 / M_PI, 1e-9) << k;
  }
  expect_all(none.ape_rotation, angle * 180 / M_PI, 1e-9);
  expect_all(none.rpe.rotation, 0.0, 1e-6);
  const Evaluation se3 = evaluate(truth, moved(truth, turn), with(AlignmentKind::kSE3));
  EXPECT_LT(se3.ape_translation.max, 1e-9);
  EXPECT_LT(se3.ape_rotation.max, 1e-6);
}

TEST(Evaluate, ScaleIsUndoneBySim3AndMeasuredByRpeOtherwise) {
  const Trajectory truth = reference(100);
  const double s = 0.8;
  const Trajectory est = moved(truth, Rigid3d(), s);
  const Evaluation sim3 = evaluate(truth, est, with(AlignmentKind::kSim3));
  EXPECT_NEAR(sim3.ape.alignment.scale, 1 / s, 1e-9);
  EXPECT_LT(sim3.ape_translation.max, 1e-9);
  EXPECT_LT(sim3.rpe.translation.max, 1e-9);
  // Without scale, each relative translation is short by (1 - s) of its length.
  const Evaluation none = evaluate(truth, est, with(AlignmentKind::kNone, 3));
  for (size_t k = 0; k < none.rpe.first.size(); ++k) {
    const int i = none.rpe.first[k], j = none.rpe.second[k];
    EXPECT_EQ(j, i + 3);
    const double length =
        (truth[j].world_from_body.translation - truth[i].world_from_body.translation).norm();
    EXPECT_NEAR(none.rpe.translation_m[k], (1 - s) * length, 1e-12);
  }
  // Position error without alignment: (1 - s) |p|.
  for (int k = 0; k < none.pairs.size(); ++k) {
    EXPECT_NEAR(none.ape.errors_m[k], (1 - s) * truth[k].world_from_body.translation.norm(), 1e-12);
  }
}

TEST(Evaluate, NoiseOfKnownVarianceGivesItsStatistics) {
  // Gaussian noise of sigma per axis on every position: |e| is sigma times a chi variable with 3
  // degrees of freedom (rms sigma sqrt 3, mean sigma 2 sqrt(2 / pi), std sigma sqrt(3 - 8 / pi));
  // a relative motion carries the noise of two poses (rms sigma sqrt 6). 20000 poses: the
  // estimates' sampling errors are below 1 %, the tolerances 3 %.
  const Trajectory truth = reference(20000);
  Trajectory est = truth;
  const double sigma = 0.02;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  for (TimedPose& p : est) {
    p.world_from_body.translation += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  }
  const Evaluation e = evaluate(truth, est, with(AlignmentKind::kNone));
  EXPECT_NEAR(e.ape_translation.rmse / (sigma * std::sqrt(3.0)), 1.0, 0.03);
  EXPECT_NEAR(e.ape_translation.mean / (sigma * 2 * std::sqrt(2 / M_PI)), 1.0, 0.03);
  EXPECT_NEAR(e.ape_translation.std_dev / (sigma * std::sqrt(3 - 8 / M_PI)), 1.0, 0.03);
  EXPECT_NEAR(e.rpe.translation.rmse / (sigma * std::sqrt(6.0)), 1.0, 0.03);
  // SE3 alignment fits 6 of the 60000 degrees of freedom: the rms hardly changes.
  const Evaluation se3 = evaluate(truth, est, with(AlignmentKind::kSE3));
  EXPECT_NEAR(se3.ape_translation.rmse / e.ape_translation.rmse, 1.0, 1e-3);
}

TEST(Evaluate, DeltaInMetresUsesTheReferencePath) {
  const Trajectory truth = reference(400);  // ellipse: about 29 m around
  const Evaluation e = evaluate(truth, truth, with(AlignmentKind::kNone, 2.0, DeltaUnit::kMetres));
  ASSERT_FALSE(e.rpe.first.empty());
  for (size_t k = 0; k < e.rpe.first.size(); ++k) {
    const int i = e.rpe.first[k], j = e.rpe.second[k];
    EXPECT_GE(e.distance_m[j] - e.distance_m[i], 2.0);
    EXPECT_LT(e.distance_m[j - 1] - e.distance_m[i], 2.0);
  }
  EXPECT_EQ(e.rpe.first.size(), relative_pose_error(e.pairs, {2.0}).lengths[0].segments);
  EXPECT_THROW(evaluate(truth, truth, with(AlignmentKind::kNone, 100.0, DeltaUnit::kMetres)),
               EstimationError);
  EXPECT_THROW(evaluate(truth, truth, with(AlignmentKind::kNone, 1.5)), std::invalid_argument);
}

TEST(Evaluate, AssociationTakesTheNearestStampWithinTheTolerance) {
  Trajectory truth = reference(50);
  Trajectory est = truth;
  for (TimedPose& p : est) p.t += 0.004;  // 4 ms late: within evo's 10 ms
  EXPECT_EQ(evaluate(truth, est, with(AlignmentKind::kNone)).pairs.size(), 50);
  EXPECT_LT(evaluate(truth, est, with(AlignmentKind::kNone)).ape_translation.max, 1e-12);
  // Reference stamps 6 ms apart around each estimate: the nearer one (t + 2 ms) is taken.
  const Trajectory dense = {{0.995, Rigid3d(Eigen::Quaterniond::Identity(), {1, 0, 0})},
                            {1.002, Rigid3d()},
                            {1.995, Rigid3d(Eigen::Quaterniond::Identity(), {1, 0, 0})},
                            {2.002, Rigid3d()}};
  const Trajectory at = {{1.0, Rigid3d()}, {2.0, Rigid3d()}};
  const Evaluation e = evaluate(dense, at, with(AlignmentKind::kNone));
  EXPECT_EQ(e.ape_translation.max, 0.0);
  EvaluationOptions tight = with(AlignmentKind::kNone);
  tight.max_time_difference_s = 0.001;
  try {
    evaluate(truth, est, tight);
    FAIL();
  } catch (const EstimationError& error) {
    EXPECT_NE(std::string(error.what()).find("within 0.001 s"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace omni3d::eval
