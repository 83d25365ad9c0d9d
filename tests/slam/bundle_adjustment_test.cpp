// Bundle adjustment (eqs 19-20) on exact synthetic observations: perturbed poses and points
// return to the truth, with the metric scale from the rig's baseline alone.
#include "omni3d/slam/bundle_adjustment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "cost_check.h"
#include "synthetic_track.h"

namespace omni3d {
namespace {

struct Scene {
  StereoRig rig = testing::synthetic_rig();
  std::vector<Rigid3d> path;
  SlamMap truth;
};

// Landmarks observed exactly (double pixels) by both sensors of every keyframe that sees them.
Scene make_scene(std::mt19937_64& rng, int keyframes, int points) {
  Scene s;
  s.path = testing::make_path(keyframes);
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, points);
  for (int k = 0; k < keyframes; ++k) {
    Keyframe kf;
    kf.frame = k;
    kf.set_world_from_low(s.path[k]);
    s.truth.keyframes.push_back(kf);
  }
  for (const Eigen::Vector3d& p : lm.points_in_world) {
    Landmark l{p, {}};
    for (int k = 0; k < keyframes; ++k) {
      const Eigen::Vector3d in_low = s.path[k].inverse() * p;
      Eigen::Vector2d px_low, px_high;
      if (in_low.norm() > 12 || !s.rig.low.project(in_low, &px_low) ||
          !s.rig.high.project(s.rig.high_from_low * in_low, &px_high)) {
        continue;
      }
      l.observations.push_back({k, Sensor::kLow, px_low});
      l.observations.push_back({k, Sensor::kHigh, px_high});
    }
    if (l.observations.size() >= 4) s.truth.landmarks.push_back(l);
  }
  return s;
}

SlamMap perturbed(std::mt19937_64& rng, const SlamMap& truth, double pose_sigma,
                  double point_sigma) {
  std::normal_distribution<double> n(0.0, 1.0);
  SlamMap m = truth;
  for (std::size_t k = 1; k < m.keyframes.size(); ++k) {
    const Rigid3d delta(
        Eigen::Quaterniond(Eigen::AngleAxisd(pose_sigma * 0.1 * n(rng), testing::random_unit(rng))),
        pose_sigma * Eigen::Vector3d(n(rng), n(rng), n(rng)));
    m.keyframes[k].set_world_from_low(delta * m.keyframes[k].world_from_low());
  }
  for (Landmark& l : m.landmarks)
    l.point_in_world += point_sigma * Eigen::Vector3d(n(rng), n(rng), n(rng));
  return m;
}

TEST(BundleAdjustment, GlobalNoiseFreeRecoveryToMicroAndMetricScale) {
  std::mt19937_64 rng(21);
  const Scene s = make_scene(rng, 8, 400);
  ASSERT_GT(s.truth.landmarks.size(), 150u);
  SlamMap map = perturbed(rng, s.truth, 0.02, 0.02);
  BundleAdjustmentOptions options = global_window(map);
  options.max_iterations = 100;
  const BundleAdjustmentReport r = bundle_adjust(s.rig, options, &map);
  EXPECT_EQ(r.linear_solver, "DENSE_SCHUR");
  EXPECT_EQ(r.fixed_keyframes, 1);  // the gauge: the first keyframe
  EXPECT_EQ(r.outliers_removed, 0);
  EXPECT_LT(r.final_rms_px, 1e-6);
  for (std::size_t k = 0; k < map.keyframes.size(); ++k) {
    const Rigid3d est = map.keyframes[k].world_from_low(), truth = s.path[k];
    EXPECT_LT((est.translation - truth.translation).norm(), 1e-6) << k;
    EXPECT_LT(rotation_angle_between(est, truth), 1e-6) << k;
  }
}

TEST(BundleAdjustment, SparseSchurAboveTheDenseLimitAndLocalWindowHoldsOlderKeyframes) {
  std::mt19937_64 rng(22);
  const Scene s = make_scene(rng, 8, 300);
  SlamMap map = perturbed(rng, s.truth, 0.0, 0.0);
  // Perturb only the last three keyframes; the local window optimises them, the rest are held.
  for (int k = 5; k < 8; ++k) {
    map.keyframes[k].set_world_from_low(
        Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.01, -0.01, 0.005)) *
        map.keyframes[k].world_from_low());
  }
  BundleAdjustmentOptions options;
  options.variable_keyframes = {5, 6, 7};
  options.dense_schur_max_keyframes = 2;
  const BundleAdjustmentReport r = bundle_adjust(s.rig, options, &map);
  EXPECT_EQ(r.linear_solver, "SPARSE_SCHUR");
  EXPECT_EQ(r.variable_keyframes, 3);
  EXPECT_GT(r.fixed_keyframes, 0);
  for (int k = 0; k < 8; ++k) {
    EXPECT_LT((map.keyframes[k].world_from_low().translation - s.path[k].translation).norm(), 1e-6);
  }
}

// Landmarks that only one keyframe saw (the low and high views of one stereo frame, the newest
// points of every keyframe) say nothing of the poses: they keep their place in their keyframe,
// rigidly, whatever their own (noisy) pixels and however the poses move; no depth shrinks toward
// the sensor (no scale collapse). The poses still come back to the truth from the shared points.
TEST(BundleAdjustment, LandmarksOfOneStereoFrameStayRigidWithTheirKeyframe) {
  std::mt19937_64 rng(24);
  Scene s = make_scene(rng, 6, 300);
  const std::size_t shared = s.truth.landmarks.size();
  std::normal_distribution<double> pixel_noise(0.0, 0.7);
  for (const Eigen::Vector3d& p : testing::make_landmarks(rng, 200).points_in_world) {
    const int k = static_cast<int>(s.truth.landmarks.size() % 6);
    const Eigen::Vector3d in_low = s.path[k].inverse() * p;
    Eigen::Vector2d px_low, px_high;
    if (in_low.norm() > 12 || !s.rig.low.project(in_low, &px_low) ||
        !s.rig.high.project(s.rig.high_from_low * in_low, &px_high)) {
      continue;
    }
    const Eigen::Vector2d noise_low(pixel_noise(rng), pixel_noise(rng));
    const Eigen::Vector2d noise_high(pixel_noise(rng), pixel_noise(rng));
    s.truth.landmarks.push_back(
        {p, {{k, Sensor::kLow, px_low + noise_low}, {k, Sensor::kHigh, px_high + noise_high}}});
  }
  ASSERT_GT(s.truth.landmarks.size(), shared + 100);
  SlamMap map = perturbed(rng, s.truth, 0.02, 0.0);
  // As the SLAM places them: triangulated in the keyframe, put in the world by its (wrong) pose.
  std::vector<Eigen::Vector3d> in_keyframe;
  for (std::size_t l = shared; l < map.landmarks.size(); ++l) {
    const int k = map.landmarks[l].observations.front().keyframe;
    in_keyframe.push_back(s.path[k].inverse() * s.truth.landmarks[l].point_in_world);
    map.landmarks[l].point_in_world = map.keyframes[k].world_from_low() * in_keyframe.back();
  }
  BundleAdjustmentOptions options = global_window(map);
  options.max_iterations = 100;
  const BundleAdjustmentReport r = bundle_adjust(s.rig, options, &map);
  EXPECT_EQ(r.landmarks, static_cast<int>(shared));  // the one-frame points are not solved
  EXPECT_LT(r.final_rms_px, 1e-6);
  for (std::size_t l = shared; l < map.landmarks.size(); ++l) {
    const Landmark& lm = map.landmarks[l];
    const Rigid3d world_from_k = map.keyframes[lm.observations.front().keyframe].world_from_low();
    EXPECT_LT((world_from_k.inverse() * lm.point_in_world - in_keyframe[l - shared]).norm(), 1e-9);
    EXPECT_LT((lm.point_in_world - s.truth.landmarks[l].point_in_world).norm(), 1e-6) << l;
  }
}

// The solver for long runs: conjugate gradients on the reduced camera system, SCHUR_JACOBI.
TEST(BundleAdjustment, IterativeSchurAboveItsLimitRecoversTheTruth) {
  std::mt19937_64 rng(25);
  const Scene s = make_scene(rng, 8, 300);
  SlamMap map = perturbed(rng, s.truth, 0.02, 0.02);
  BundleAdjustmentOptions options = global_window(map);
  options.max_iterations = 100;
  options.dense_schur_max_keyframes = 2;
  options.iterative_schur_min_keyframes = 3;
  const BundleAdjustmentReport r = bundle_adjust(s.rig, options, &map);
  EXPECT_EQ(r.linear_solver, "ITERATIVE_SCHUR + SCHUR_JACOBI");
  for (int k = 0; k < 8; ++k) {
    EXPECT_LT((map.keyframes[k].world_from_low().translation - s.path[k].translation).norm(), 1e-6);
  }
}

TEST(BundleAdjustment, GrossOutliersAreDroppedByTheRobustLossAndTheCut) {
  std::mt19937_64 rng(23);
  Scene s = make_scene(rng, 6, 300);
  SlamMap map = s.truth;
  for (std::size_t l = 0; l < map.landmarks.size(); l += 20) {
    map.landmarks[l].observations[0].pixel += Eigen::Vector2d(25, -30);
  }
  map = perturbed(rng, map, 0.01, 0.01);
  const BundleAdjustmentReport r = bundle_adjust(s.rig, global_window(map), &map);
  EXPECT_GE(r.outliers_removed, static_cast<int>(map.landmarks.size() / 20));
  for (int k = 0; k < 6; ++k) {
    EXPECT_LT((map.keyframes[k].world_from_low().translation - s.path[k].translation).norm(), 1e-4);
  }
}

// The analytic cost is the automatically differentiated one: residuals and Jacobians (both
// sensors, the quaternion slightly off unit length as a solver step leaves it before the manifold
// normalises it), and both fail where the point does not project.
TEST(BundleAdjustment, AnalyticCostIsTheAutomaticallyDifferentiatedOne) {
  const StereoRig rig = testing::synthetic_rig();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Sensor sensor = trial % 2 ? Sensor::kHigh : Sensor::kLow;
    const UnifiedCamera<double>& camera = sensor == Sensor::kLow ? rig.low : rig.high;
    const Rigid3d c = sensor == Sensor::kLow ? Rigid3d() : rig.high_from_low;
    Eigen::Vector4d q(u(rng), u(rng), u(rng), u(rng));
    q *= (1.0 + 1e-3 * u(rng)) / q.norm();
    const Eigen::Vector3d t(u(rng), u(rng), u(rng));
    // A point 2-10 m out in a random direction from the sensor, seen through the rotation.
    const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Quaterniond qq(q[3], q[0], q[1], q[2]);
    const Eigen::Vector3d point = qq.inverse() * ((5.0 + 4.0 * u(rng)) * dir - t);
    const Eigen::Vector2d observed(500 + 50 * u(rng), 500 + 50 * u(rng));
    const std::unique_ptr<ceres::CostFunction> autodiff(
        StereoRigProjectionError::CreateAutoDiff(camera, c, observed));
    const StereoRigProjectionCost analytic(camera, c, observed);
    const double* params[3] = {q.data(), t.data(), point.data()};
    if (!testing::expect_same_cost(*autodiff, analytic, params, trial)) continue;
    ++compared;
    // Without Jacobians the same residual.
    double r_ana[2], j_ana[3][12], r_only[2];
    double* jac_ana[3] = {j_ana[0], j_ana[1], j_ana[2]};
    ASSERT_TRUE(analytic.Evaluate(params, r_ana, jac_ana));
    EXPECT_TRUE(analytic.Evaluate(params, r_only, nullptr));
    EXPECT_EQ(r_only[0], r_ana[0]);
  }
  EXPECT_GT(compared, 20);
}

}  // namespace
}  // namespace omni3d
