// Relocalisation in the whole map after the newest keyframes fail, and localisation of a second
// drive in a fixed map, on synthetic tracks with exact bearings (synthetic_track.h).
#include <gtest/gtest.h>

#include <algorithm>

#include "omni3d/slam/stereo_slam.h"
#include "synthetic_track.h"

namespace omni3d {
namespace {

constexpr double kRangeM = 5.0;  // so that places 6 m apart share no landmark

// The features of the landmarks that the view sees, each with a strength of its own (its
// descriptor's first value), as a corner is strong in every view: place recognition votes with the
// strongest.
FrameFeatures view(const Rigid3d& world_from_low, const testing::SyntheticLandmarks& lm) {
  FrameFeatures f = testing::observe_frame(testing::synthetic_rig(), world_from_low, lm, kRangeM);
  for (SensorFeatures* s : {&f.low, &f.high}) {
    for (int i = 0; i < s->size(); ++i) s->keypoints[i].response = s->descriptors.at<float>(i, 0);
  }
  return f;
}

struct Drive {
  std::vector<FrameLog> logs;
  eval::Trajectory trajectory;
};

Drive drive(StereoSlam* slam, const std::vector<Rigid3d>& path,
            const testing::SyntheticLandmarks& lm) {
  Drive d;
  for (int k = 0; k < static_cast<int>(path.size()); ++k) {
    d.logs.push_back(slam->track(k, k, view(path[k], lm)));
  }
  slam->finish();
  d.trajectory = slam->trajectory();
  return d;
}

double max_position_error(const eval::Trajectory& est, const std::vector<Rigid3d>& path) {
  double worst = 0;
  for (const eval::TimedPose& p : est) {
    const Rigid3d& truth = path[static_cast<int>(p.t)];
    worst = std::max(worst, (p.world_from_body.translation - truth.translation).norm());
  }
  return worst;
}

testing::SyntheticLandmarks landmarks() {
  std::mt19937_64 rng(7);
  return testing::make_landmarks(rng, 3000);
}

// 1 m steps along the corridor, then back near the start: the newest keyframes (13-18 m) see
// nothing of the start (range 5 m), the map's first keyframes do.
std::vector<Rigid3d> out_and_back() {
  std::vector<Rigid3d> path = testing::make_path(19, 1.0, 0.0);
  path.push_back(Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())),
                         Eigen::Vector3d(0.4, 0.2, 0.0)));
  path.push_back(Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())),
                         Eigen::Vector3d(0.9, 0.2, 0.0)));
  return path;
}

TEST(Relocalisation, AJumpBackToTheStartIsRelocalisedInTheMapNotANewSegment) {
  const testing::SyntheticLandmarks lm = landmarks();
  const std::vector<Rigid3d> path = out_and_back();
  StereoSlam slam(testing::synthetic_rig(), SlamOptions{});
  const Drive d = drive(&slam, path, lm);
  EXPECT_EQ(d.logs[19].state, TrackState::kRelocalised) << d.logs[19].message;
  EXPECT_NE(d.logs[19].message.find("place recognition"), std::string::npos);
  EXPECT_EQ(d.logs[20].state, TrackState::kTracking) << d.logs[20].message;
  for (const Keyframe& kf : slam.map().keyframes) EXPECT_EQ(kf.segment, 0);
  EXPECT_EQ(d.trajectory.size(), path.size());
  EXPECT_LT(max_position_error(d.trajectory, path), 1e-6);
}

TEST(Relocalisation, WithoutTheMapSearchTheJumpIsLostInANewSegment) {
  const testing::SyntheticLandmarks lm = landmarks();
  const std::vector<Rigid3d> path = out_and_back();
  SlamOptions options;
  options.relocalise_in_map = false;
  StereoSlam slam(testing::synthetic_rig(), options);
  const Drive d = drive(&slam, path, lm);
  EXPECT_EQ(d.logs[19].state, TrackState::kLost);
  EXPECT_EQ(slam.map().keyframes.back().segment, 1);
  EXPECT_GT(max_position_error(d.trajectory, path), 1.0);
}

// The first drive's map, fixed; a second drive through the same corridor on another line.
TEST(Localisation, ASecondDriveIsLocatedInTheFixedMapWhichStaysAsItWas) {
  const testing::SyntheticLandmarks lm = landmarks();
  const std::vector<Rigid3d> first = testing::make_path(15, 1.0, 0.0);
  StereoSlam mapping(testing::synthetic_rig(), SlamOptions{});
  drive(&mapping, first, lm);
  FixedSlamMap fixed{mapping.map(), mapping.keyframe_features()};
  const SlamMap before = fixed.map;

  std::vector<Rigid3d> second;
  for (int k = 0; k < 12; ++k) {
    second.emplace_back(
        Eigen::Quaterniond(Eigen::AngleAxisd(0.2 - 0.03 * k, Eigen::Vector3d::UnitZ())),
        Eigen::Vector3d(12.5 - 0.8 * k, 0.6, 0.05));
  }
  // Frame 5: another place entirely (nothing matches): lost, no pose; frame 6 is located again.
  StereoSlam slam(testing::synthetic_rig(), SlamOptions{}, fixed);
  Drive d;
  for (int k = 0; k < static_cast<int>(second.size()); ++k) {
    FrameFeatures f = view(second[k], lm);
    if (k == 5) {
      for (SensorFeatures* s : {&f.low, &f.high}) s->descriptors = 200.0f - s->descriptors;
    }
    d.logs.push_back(slam.track(k, k, f));
  }
  slam.finish();
  d.trajectory = slam.trajectory();
  ASSERT_EQ(d.logs[0].state, TrackState::kRelocalised) << d.logs[0].message;
  EXPECT_EQ(d.logs[5].state, TrackState::kLost);
  EXPECT_EQ(d.logs[6].state, TrackState::kRelocalised) << d.logs[6].message;
  for (int k : {1, 2, 3, 4, 7, 8, 9, 10, 11}) EXPECT_EQ(d.logs[k].state, TrackState::kTracking);
  EXPECT_EQ(d.trajectory.size(), second.size() - 1);
  EXPECT_LT(max_position_error(d.trajectory, second), 1e-6);
  ASSERT_EQ(slam.map().keyframes.size(), before.keyframes.size());
  ASSERT_EQ(slam.map().landmarks.size(), before.landmarks.size());
  for (std::size_t l = 0; l < before.landmarks.size(); ++l) {
    ASSERT_EQ(slam.map().landmarks[l].point_in_world, before.landmarks[l].point_in_world);
    ASSERT_EQ(slam.map().landmarks[l].observations.size(), before.landmarks[l].observations.size());
  }
}

TEST(Localisation, AMapWhoseFeaturesDisagreeWithItsKeyframesIsRefused) {
  FixedSlamMap fixed;
  fixed.map.keyframes.resize(2);
  fixed.keyframes.resize(1);
  EXPECT_THROW(StereoSlam(testing::synthetic_rig(), SlamOptions{}, fixed), std::invalid_argument);
  fixed.keyframes.resize(2);
  fixed.keyframes[1].landmark_of_low = {3};
  fixed.keyframes[1].features.low.keypoints.resize(1);
  fixed.keyframes[1].features.low.bearings.resize(1);
  fixed.keyframes[1].features.low.descriptors = cv::Mat::zeros(1, 128, CV_32F);
  EXPECT_NE(fixed.invalid_reason().find("out of range"), std::string::npos);
}

}  // namespace
}  // namespace omni3d

namespace omni3d {
namespace {

// Out along the corridor, then a jump into a part the map never saw (lost: a new segment begun at
// the last pose, 12 m off), driven back toward the mapped part: a keyframe of the new segment
// recognises the map, and the whole segment is moved into it.
std::vector<Rigid3d> out_jump_and_back(int back_frames) {
  std::vector<Rigid3d> path = testing::make_path(11, 1.0, 0.0);
  for (int k = 0; k < back_frames; ++k) {
    path.push_back(Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(22.0 - k, 0.3, 0.0)));
  }
  return path;
}

TEST(Relocalisation, ASegmentBegunByALossRejoinsTheMapWhenItsKeyframeRecognisesIt) {
  const testing::SyntheticLandmarks lm = landmarks();
  const std::vector<Rigid3d> path = out_jump_and_back(10);
  StereoSlam slam(testing::synthetic_rig(), SlamOptions{});
  const Drive d = drive(&slam, path, lm);
  EXPECT_EQ(d.logs[11].state, TrackState::kLost);
  int rejoined = 0;
  for (const FrameLog& log : d.logs) rejoined += log.message.find("rejoined") != std::string::npos;
  EXPECT_EQ(rejoined, 1);
  for (const Keyframe& kf : slam.map().keyframes) EXPECT_EQ(kf.segment, 0);
  EXPECT_EQ(d.trajectory.size(), path.size());
  EXPECT_LT(max_position_error(d.trajectory, path), 1e-6);
}

TEST(Relocalisation, ASegmentThatNeverSeesTheMapAgainStaysApart) {
  const testing::SyntheticLandmarks lm = landmarks();
  const std::vector<Rigid3d> path = out_jump_and_back(3);  // 22 to 20 m: nothing of the map
  StereoSlam slam(testing::synthetic_rig(), SlamOptions{});
  const Drive d = drive(&slam, path, lm);
  EXPECT_EQ(d.logs[11].state, TrackState::kLost);
  EXPECT_EQ(slam.map().keyframes.back().segment, 1);
  EXPECT_GT(max_position_error(d.trajectory, path), 5.0);
}

}  // namespace
}  // namespace omni3d
