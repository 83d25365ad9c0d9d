// Trajectories sampled at a frame rate, and the simulated wheel odometry.
#include <gtest/gtest.h>

#include "omni3d/sim/trajectory.h"

namespace omni3d::sim {
namespace {

TEST(Trajectory, LineAtFrameRate) {
  TrajectorySpec spec;
  spec.kind = TrajectorySpec::Kind::kLine;
  spec.start = Eigen::Vector2d(1, 1);
  spec.end = Eigen::Vector2d(1, 3);
  spec.speed = 0.5;
  spec.frame_rate = 2.0;
  spec.height = 0.8;
  const auto frames = sample_trajectory(spec);
  ASSERT_EQ(frames.size(), 9u);  // 2 m at 0.25 m per frame, both ends
  EXPECT_DOUBLE_EQ(frames[4].time, 2.0);
  EXPECT_LT((frames[8].world_from_rig.translation - Eigen::Vector3d(1, 3, 0.8)).norm(), 1e-9);
  // Forward (rig x) along the direction of travel, z up.
  const Eigen::Vector3d forward = frames[3].world_from_rig.rotation * Eigen::Vector3d::UnitX();
  EXPECT_LT((forward - Eigen::Vector3d(0, 1, 0)).norm(), 1e-9);
}

TEST(Trajectory, LoopClosesAndSplinePassesWaypoints) {
  TrajectorySpec loop;
  loop.kind = TrajectorySpec::Kind::kLoop;
  loop.radii = Eigen::Vector2d(2, 1);
  loop.speed = 0.05;
  loop.frame_rate = 1.0;
  const auto frames = sample_trajectory(loop);
  EXPECT_LT(
      (frames.front().world_from_rig.translation - frames.back().world_from_rig.translation).norm(),
      0.06);
  TrajectorySpec spline;
  spline.kind = TrajectorySpec::Kind::kSpline;
  spline.waypoints = {{0, 0}, {2, 1}, {4, 0}};
  spline.speed = 0.01;
  spline.frame_rate = 1.0;
  double closest = 1e9;
  for (const auto& f : sample_trajectory(spline)) {
    closest =
        std::min(closest, (f.world_from_rig.translation.head<2>() - Eigen::Vector2d(2, 1)).norm());
  }
  EXPECT_LT(closest, 0.01);
}

TEST(Trajectory, OdometryIsExactWithoutNoiseAndSeededWithIt) {
  TrajectorySpec spec;
  spec.kind = TrajectorySpec::Kind::kLoop;
  spec.radii = Eigen::Vector2d(3, 2);
  spec.speed = 0.5;
  spec.frame_rate = 2.0;
  const auto truth = sample_trajectory(spec);
  const auto exact = simulate_odometry(truth, OdometryNoise{0, 0, 0}, 1);
  double worst = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    worst = std::max(
        worst, (exact[i].world_from_rig.translation - truth[i].world_from_rig.translation).norm());
  }
  EXPECT_LT(worst, 1e-9);
  const auto noisy = simulate_odometry(truth, OdometryNoise{}, 7);
  const auto again = simulate_odometry(truth, OdometryNoise{}, 7);
  const double drift =
      (noisy.back().world_from_rig.translation - truth.back().world_from_rig.translation).norm();
  EXPECT_GT(drift, 0.01);
  EXPECT_EQ(noisy.back().world_from_rig.translation, again.back().world_from_rig.translation);
}

}  // namespace
}  // namespace omni3d::sim
