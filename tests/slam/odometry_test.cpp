// Issue 23: wheel odometry as the SLAM's motion prior, on synthetic tracks with exact bearings:
// the relative-motion factor's conventions, frames that vision cannot use following the odometry
// (and the map resuming there), a vision pose far from the odometry refused. The odometry file's
// reader: tests/pipelines/odometry_file_test.cpp.
#include "omni3d/slam/odometry.h"

#include <gtest/gtest.h>

#include "synthetic_track.h"

namespace omni3d {
namespace {

// The rig body of the renders: x forward, z up; the low sensor 180 degrees about x, 5 cm ahead.
Rigid3d body_from_low() {
  return Rigid3d(Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0), Eigen::Vector3d(0.05, 0.0, 0.0));
}

// The odometry of the body along a path of the low sensor (t = frame index), its positions
// moved by `offset` at frames >= `from`.
Odometry odometry_of(const std::vector<Rigid3d>& path, int from = 1 << 30,
                     const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  Odometry o;
  o.body_from_low = body_from_low();
  for (int k = 0; k < static_cast<int>(path.size()); ++k) {
    Rigid3d world_from_body = path[k] * body_from_low().inverse();
    if (k >= from) world_from_body.translation += offset;
    o.poses.push_back({static_cast<double>(k), world_from_body});
  }
  return o;
}

TEST(OdometryPrior, TheFactorIsZeroAtTheMeasuredMotionAndWhitenedInTheBodyFrame) {
  const std::vector<Rigid3d> path = testing::make_path(3);
  const Odometry o = odometry_of(path);
  RelativeMotion m;
  ASSERT_TRUE(o.motion(0.0, 1.0, &m));
  EXPECT_LT(relative_motion_residual(m, path[0], path[1]).norm(), 1e-9);
  EXPECT_LT((low_motion(m).translation - (path[0].inverse() * path[1]).translation).norm(), 1e-12);
  // Frame 1 moved 1 cm along the body x (forward) of frame 0, the frame of the residual: residual
  // x = 0.01 / sigma_x, the rest 0.
  const Eigen::Vector3d forward =
      path[0].rotation * body_from_low().inverse().rotation * Eigen::Vector3d::UnitX();
  Rigid3d moved = path[1];
  moved.translation += 0.01 * forward;
  const Eigen::Matrix<double, 6, 1> r = relative_motion_residual(m, path[0], moved);
  EXPECT_NEAR(r[0], 0.01 / m.sigma[0], 1e-6);
  EXPECT_LT(r.tail<5>().norm(), 0.02 * std::abs(r[0]));
  // Interpolated between poses, and not outside them.
  Rigid3d half;
  ASSERT_TRUE(o.world_from_body(0.5, &half));
  EXPECT_LT((half.translation - 0.5 * (o.poses[0].world_from_body.translation +
                                       o.poses[1].world_from_body.translation))
                .norm(),
            1e-12);
  EXPECT_FALSE(o.motion(0.0, 2.5, &m));
  // sigmas grow with the distance, never below the floor
  const OdometryNoise noise;
  const auto still = odometry_sigma(Rigid3d(), noise);
  EXPECT_NEAR(still[0], noise.floor_m, 1e-15);
  const auto metre =
      odometry_sigma(Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d::UnitX()), noise);
  EXPECT_NEAR(metre[0], std::hypot(noise.distance_sigma_per_m, noise.floor_m), 1e-12);
}

// Frames vision cannot use: 3 and 9 blank (skipped), 5 to 7 each of another place (lost, three
// one-keyframe segments). Without odometry the lost segments restart at the last pose and the
// trajectory is off by the steps missed; with it every frame has a pose, the segments are tied to
// the map by the odometry, and the whole is exact.
TEST(OdometryPrior, FramesVisionCannotUseFollowTheOdometryAndTheMapResumesThere) {
  const std::vector<Rigid3d> path = testing::make_path(12);
  std::mt19937_64 rng(31);
  const StereoRig rig = testing::synthetic_rig();
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, 1200);
  const auto run = [&](bool with_odometry) {
    StereoSlam slam(rig, SlamOptions{});
    if (with_odometry) slam.set_odometry(odometry_of(path));
    std::vector<FrameLog> logs;
    for (int k = 0; k < 12; ++k) {
      FrameFeatures f = testing::observe_frame(rig, path[k], lm);
      if (k == 3 || k == 9) f = FrameFeatures{};
      if (k >= 5 && k <= 7) {
        for (SensorFeatures* s : {&f.low, &f.high}) s->descriptors = 50.0f * k - s->descriptors;
      }
      logs.push_back(slam.track(k, k, f));
    }
    slam.finish();
    return std::make_pair(logs, slam.trajectory());
  };
  const auto [logs, trajectory] = run(true);
  for (int k : {5, 6, 7}) EXPECT_EQ(logs[k].state, TrackState::kLost) << k;
  EXPECT_NE(logs[5].message.find("re-initialised at the odometry's pose"), std::string::npos);
  EXPECT_EQ(logs[3].state, TrackState::kSkipped);
  EXPECT_NE(logs[3].message.find("pose from the odometry"), std::string::npos);
  ASSERT_EQ(trajectory.size(), 12u);
  double worst = 0;
  for (const eval::TimedPose& p : trajectory) {
    worst = std::max(worst, (p.world_from_body.translation - path[int(p.t)].translation).norm());
  }
  EXPECT_LT(worst, 1e-4);
  const auto [logs_alone, alone] = run(false);
  ASSERT_EQ(alone.size(), 10u);  // the skipped frames have no pose
  double worst_alone = 0;
  for (const eval::TimedPose& p : alone) {
    worst_alone =
        std::max(worst_alone, (p.world_from_body.translation - path[int(p.t)].translation).norm());
  }
  EXPECT_GT(worst_alone, 0.4);  // at least a step lost
}

// Where vision ties consecutive keyframes by many landmarks the local BA is vision's alone, so that
// the odometry cannot change which frames become keyframes there: with an odometry 3 cm off from
// frame 6 (within its gate), the poses before the global BA are vision's to the bit; with its
// factors in every local BA (a threshold no pair reaches) they are not.
TEST(OdometryPrior, WhereKeyframesShareManyLandmarksTheLocalBAIsVisionsAlone) {
  const std::vector<Rigid3d> path = testing::make_path(10);
  std::mt19937_64 rng(37);
  const StereoRig rig = testing::synthetic_rig();
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, 1200);
  const auto run = [&](bool with_odometry, int below_shared) {
    SlamOptions options;
    options.odometry_local_ba_below_shared = below_shared;
    StereoSlam slam(rig, options);
    if (with_odometry) slam.set_odometry(odometry_of(path, 6, Eigen::Vector3d(0.03, 0, 0)));
    for (int k = 0; k < 10; ++k) {
      const FrameLog log = slam.track(k, k, testing::observe_frame(rig, path[k], lm));
      EXPECT_TRUE(log.state == TrackState::kTracking || k == 0) << k << ": " << log.message;
    }
    return std::make_pair(slam.trajectory(), slam.map().keyframes.size());
  };
  const auto [alone, keyframes] = run(false, 200);
  ASSERT_GE(keyframes, 4u);
  const auto same = [](const eval::Trajectory& a, const eval::Trajectory& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i].world_from_body.translation != b[i].world_from_body.translation ||
          a[i].world_from_body.rotation.coeffs() != b[i].world_from_body.rotation.coeffs()) {
        return false;
      }
    }
    return true;
  };
  EXPECT_TRUE(same(run(true, 200).first, alone));
  EXPECT_FALSE(same(run(true, 1 << 30).first, alone));
}

// An odometry that jumped 1 m at frame 6: vision's (exact) pose there differs from it by far more
// than its noise, so it is refused ("disagrees with the odometry"); with a gate that wide it is
// not.
TEST(OdometryPrior, AVisionPoseFarFromTheOdometryIsRefused) {
  const std::vector<Rigid3d> path = testing::make_path(8);
  std::mt19937_64 rng(31);
  const StereoRig rig = testing::synthetic_rig();
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, 1200);
  for (const double gate : {8.0, 1e6}) {
    SlamOptions options;
    options.odometry_gate = gate;
    StereoSlam slam(rig, options);
    slam.set_odometry(odometry_of(path, 6, Eigen::Vector3d(1.0, 0, 0)));
    FrameLog six;
    for (int k = 0; k < 7; ++k) {
      const FrameLog log = slam.track(k, k, testing::observe_frame(rig, path[k], lm));
      if (k == 6) six = log;
    }
    if (gate < 100) {
      EXPECT_EQ(six.state, TrackState::kLost);
      EXPECT_NE(six.message.find("disagrees with the odometry"), std::string::npos) << six.message;
    } else {
      EXPECT_EQ(six.state, TrackState::kTracking) << six.message;
    }
  }
}

}  // namespace
}  // namespace omni3d
