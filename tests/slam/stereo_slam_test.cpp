// The whole SLAM on synthetic tracks with exact bearings: noise-free recovery, the scale from the
// baseline, both initialisations; frames that cannot be used are reported and skipped.
#include "omni3d/slam/stereo_slam.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "omni3d/eval/trajectory_metrics.h"
#include "synthetic_track.h"

namespace omni3d {
namespace {

struct SlamRun {
  std::vector<FrameLog> logs;
  eval::Trajectory trajectory;
  BundleAdjustmentReport global;
};

// Frames of the path; `hook` may replace a frame's features (a blank wall, ...).
template <typename Hook>
SlamRun run_slam(const SlamOptions& options, const std::vector<Rigid3d>& path, Hook hook,
                 double max_range_m = 15.0) {
  std::mt19937_64 rng(31);
  const StereoRig rig = testing::synthetic_rig();
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, 1200);
  StereoSlam slam(rig, options);
  SlamRun run;
  for (int k = 0; k < static_cast<int>(path.size()); ++k) {
    FrameFeatures f = testing::observe_frame(rig, path[k], lm, max_range_m);
    if (!hook(k, &f)) {
      run.logs.push_back(slam.skip(k, k, "missing frame"));
      continue;
    }
    run.logs.push_back(slam.track(k, k, f));
  }
  run.global = slam.finish();
  run.trajectory = slam.trajectory();
  return run;
}

double max_position_error(const eval::Trajectory& est, const std::vector<Rigid3d>& path) {
  double worst = 0;
  for (const eval::TimedPose& p : est) {
    const Rigid3d truth = path[static_cast<int>(p.t)];
    worst = std::max(worst, (p.world_from_body.translation - truth.translation).norm());
    worst = std::max(worst, rotation_angle_between(p.world_from_body, truth));
  }
  return worst;
}

bool keep_all(int, FrameFeatures*) { return true; }

int keyframes(const SlamRun& run) {
  return static_cast<int>(std::count_if(run.logs.begin(), run.logs.end(),
                                        [](const FrameLog& f) { return f.keyframe; }));
}

TEST(StereoSlam, NoiseFreeRecoveryToMicroWithAbsolutePose) {
  const std::vector<Rigid3d> path = testing::make_path(12);
  const SlamRun run = run_slam(SlamOptions{}, path, keep_all);
  ASSERT_EQ(run.trajectory.size(), path.size());
  EXPECT_EQ(run.logs[0].state, TrackState::kInitialised);
  for (std::size_t k = 1; k < run.logs.size(); ++k) {
    EXPECT_EQ(run.logs[k].state, TrackState::kTracking) << k << " " << run.logs[k].message;
    EXPECT_GT(run.logs[k].inliers, 100);
  }
  // 0.5 m a frame, a keyframe at 1 m: the frames between are tracked against the map only.
  EXPECT_EQ(keyframes(run), 6);
  // The scale comes from the baseline alone: no alignment of any kind.
  EXPECT_LT(max_position_error(run.trajectory, path), 1e-6);
  EXPECT_LT(run.global.final_rms_px, 1e-3);
}

// Keyframe options with the translation and tracked-share criteria as given, the others out of
// reach.
SlamOptions keyframe_criterion(double max_translation_m, double tracked_ratio) {
  SlamOptions o;
  o.keyframe_max_translation_m = max_translation_m;
  o.keyframe_max_rotation_rad = 10;
  o.keyframe_min_tracked = 0;
  o.keyframe_tracked_ratio = tracked_ratio;
  return o;
}

// Only the translation criterion: 1.2 m from the last keyframe at 0.5 m a frame (and the path's
// small sway) makes every third frame a keyframe; the others are tracked, exact, and no keyframe.
TEST(StereoSlam, KeyframeWhenTheRobotMovedFarEnough) {
  const std::vector<Rigid3d> path = testing::make_path(12);
  const SlamRun run = run_slam(keyframe_criterion(1.2, 0.0), path, keep_all);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(run.logs[k].keyframe, k % 3 == 0) << k;
    EXPECT_NE(run.logs[k].state, TrackState::kLost) << k;
  }
  EXPECT_LT(max_position_error(run.trajectory, path), 1e-6);
}

// Only the tracked-landmark criterion: sensors that see 6 m far lose the last keyframe's
// landmarks as the robot goes; a keyframe comes when fewer than 60 % of them are tracked, never
// at every frame, and the run stays exact.
TEST(StereoSlam, KeyframeWhenTheTrackedShareOfTheLastKeyframesLandmarksFalls) {
  const std::vector<Rigid3d> path = testing::make_path(16);
  const SlamRun run = run_slam(keyframe_criterion(100, 0.6), path, keep_all, 6.0);
  EXPECT_GT(keyframes(run), 2);
  EXPECT_LT(keyframes(run), 12);
  for (const FrameLog& log : run.logs) EXPECT_NE(log.state, TrackState::kLost) << log.frame;
  EXPECT_LT(max_position_error(run.trajectory, path), 1e-6);
  // A higher bar: more keyframes.
  EXPECT_GT(keyframes(run_slam(keyframe_criterion(100, 0.9), path, keep_all, 6.0)), keyframes(run));
}

TEST(StereoSlam, NoiseFreeRecoveryWithThePapersEssentialInitialisation) {
  const std::vector<Rigid3d> path = testing::make_path(10);
  SlamOptions options;
  options.initialisation = MotionInitialisation::kEssential;
  const SlamRun run = run_slam(options, path, keep_all);
  ASSERT_EQ(run.trajectory.size(), path.size());
  EXPECT_LT(max_position_error(run.trajectory, path), 1e-6);
}

TEST(StereoSlam, NoncentralAbsolutePose) {
  const std::vector<Rigid3d> path = testing::make_path(8);
  SlamOptions options;
  options.absolute.noncentral = true;
  const SlamRun run = run_slam(options, path, keep_all);
  EXPECT_LT(max_position_error(run.trajectory, path), 1e-6);
}

TEST(StereoSlam, PureRotationKeepsItsPlace) {
  std::vector<Rigid3d> path;
  for (int k = 0; k < 6; ++k) {
    path.emplace_back(Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d::UnitZ())),
                      Eigen::Vector3d::Zero());
  }
  const SlamRun run = run_slam(SlamOptions{}, path, keep_all);
  ASSERT_EQ(run.trajectory.size(), path.size());
  EXPECT_LT(max_position_error(run.trajectory, path), 1e-6);
}

TEST(StereoSlam, BlankWallMissingFrameAndStandingStillAreReportedAndTrackingResumes) {
  std::vector<Rigid3d> path = testing::make_path(12);
  path[7] = path[6];  // the robot stands still at frame 7
  const SlamRun run = run_slam(SlamOptions{}, path, [](int k, FrameFeatures* f) {
    if (k == 3) *f = FrameFeatures{};  // a blank wall: no features at all
    if (k == 9) f->high = SensorFeatures{};
    return k != 5;  // frame 5 is missing
  });
  EXPECT_EQ(run.logs[3].state, TrackState::kSkipped);
  EXPECT_NE(run.logs[3].message.find("too few features"), std::string::npos);
  EXPECT_EQ(run.logs[5].state, TrackState::kSkipped);
  EXPECT_EQ(run.logs[9].state, TrackState::kSkipped);
  EXPECT_EQ(run.logs[7].state, TrackState::kTracking);
  EXPECT_FALSE(run.logs[7].keyframe);
  for (int k : {4, 6, 8, 10, 11}) EXPECT_EQ(run.logs[k].state, TrackState::kTracking) << k;
  EXPECT_EQ(run.trajectory.size(), path.size() - 3);
  EXPECT_LT(max_position_error(run.trajectory, path), 1e-6);
}

TEST(StereoSlam, AJumpToUnseenPlaceIsLostThenReinitialised) {
  std::vector<Rigid3d> path = testing::make_path(8);
  // Frame 5 sees other landmarks entirely (a different place): nothing matches the map.
  const SlamRun run = run_slam(SlamOptions{}, path, [](int k, FrameFeatures* f) {
    if (k == 5) {
      for (SensorFeatures* s : {&f->low, &f->high}) s->descriptors = 200.0f - s->descriptors;
    }
    return true;
  });
  EXPECT_EQ(run.logs[5].state, TrackState::kLost);
  EXPECT_NE(run.logs[5].message.find("re-initialised"), std::string::npos);
  EXPECT_EQ(run.logs[6].state, TrackState::kRelocalised);  // frame 4's keyframe still matches
  EXPECT_EQ(run.trajectory.size(), path.size());
}

}  // namespace
}  // namespace omni3d

namespace omni3d {
namespace {

TEST(StereoSlam, ReturningToTheStartClosesALoopAndStaysExact) {
  std::vector<Rigid3d> path;
  for (int k = 0; k < 20; ++k) {
    const bool back = k >= 10;
    path.emplace_back(
        Eigen::Quaterniond(Eigen::AngleAxisd(back ? M_PI : 0.0, Eigen::Vector3d::UnitZ())),
        Eigen::Vector3d(0.5 * (back ? 19 - k : k), 0.0, 0.0));
  }
  SlamOptions options;
  options.loop_closure = true;
  options.loop_min_separation = 6;  // keyframes: about every other frame
  const SlamRun run = run_slam(options, path, keep_all);
  int loops = 0;
  for (const FrameLog& log : run.logs)
    loops += log.message.find("loop closed") != std::string::npos;
  EXPECT_GE(loops, 1);
  EXPECT_LT(max_position_error(run.trajectory, path), 1e-6);
}

}  // namespace
}  // namespace omni3d
