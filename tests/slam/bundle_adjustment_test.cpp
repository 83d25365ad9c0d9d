// Bundle adjustment (eqs 19-20) on exact synthetic observations: perturbed poses and points
// return to the truth, with the metric scale from the rig's baseline alone.
#include "omni3d/slam/bundle_adjustment.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace omni3d
