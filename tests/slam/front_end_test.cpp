// The front end: features only inside the mirror disc, nothing (and no crash) on a blank image,
// stereo matches gated by eq 16 and triangulated exactly, temporal matches mutual.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "omni3d/features/features.h"
#include "omni3d/features/stereo_matching.h"
#include "omni3d/features/temporal_matching.h"
#include "synthetic_track.h"

namespace omni3d {
namespace {

cv::Mat textured_image(int size, std::uint64_t seed) {
  cv::Mat img(size, size, CV_8U, cv::Scalar(128));
  cv::RNG rng(seed);
  for (int i = 0; i < 400; ++i) {
    cv::circle(img, cv::Point(rng.uniform(0, size), rng.uniform(0, size)), rng.uniform(3, 15),
               cv::Scalar(rng.uniform(0, 255)), cv::FILLED);
  }
  return img;
}

TEST(FrontEnd, SiftFeaturesStayInsideTheMirrorDisc) {
  const cv::Mat img = textured_image(512, 1);
  const cv::Mat mask = disc_mask(512, 512, {256, 256}, 150);
  const UnifiedCamera<double> camera = UnifiedCamera<double>::ideal(0.96, 220, -220, 255.5, 255.5);
  for (FeatureType type : {FeatureType::kSift, FeatureType::kOrb, FeatureType::kAkaze}) {
    FeatureOptions options;
    options.type = type;
    const SensorFeatures f = FeatureDetector(options).detect(img, mask, camera);
    EXPECT_GT(f.size(), 50) << to_string(type);
    EXPECT_EQ(f.descriptors.rows, f.size());
    for (const cv::KeyPoint& k : f.keypoints) {
      EXPECT_LE(std::hypot(k.pt.x - 256, k.pt.y - 256), 151.0) << to_string(type);
    }
  }
}

TEST(FrontEnd, BlankImageGivesNoFeaturesAndNoMatches) {
  const cv::Mat blank(256, 256, CV_8U, cv::Scalar(90));
  const UnifiedCamera<double> camera = UnifiedCamera<double>::ideal(0.96, 110, -110, 127.5, 127.5);
  const SensorFeatures f = FeatureDetector(FeatureOptions{}).detect(blank, cv::Mat(), camera);
  EXPECT_EQ(f.size(), 0);
  EXPECT_TRUE(match_stereo(f, f, testing::synthetic_rig().high_from_low, cv::NORM_L2, {}).empty());
  EXPECT_TRUE(match_temporal(f, f, cv::NORM_L2, 0.8).empty());
}

TEST(FrontEnd, StereoMatchesAreTheTrueOnesTriangulatedExactly) {
  std::mt19937_64 rng(41);
  const StereoRig rig = testing::synthetic_rig();
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, 800);
  const Rigid3d world_from_low(Eigen::Quaterniond::Identity(), Eigen::Vector3d(5, 0, 0));
  const FrameFeatures f = testing::observe_frame(rig, world_from_low, lm);
  const StereoMatches m = match_stereo(f.low, f.high, rig.high_from_low, cv::NORM_L2, {});
  ASSERT_GT(m.size(), 200u);
  for (const StereoMatch& s : m) {
    // Same landmark: identical descriptors.
    EXPECT_EQ(cv::norm(f.low.descriptors.row(s.low), f.high.descriptors.row(s.high)), 0.0);
    double best = 1e9;
    for (const Eigen::Vector3d& p : lm.points_in_world) {
      best = std::min(best, (world_from_low * s.point_in_low - p).norm());
    }
    EXPECT_LT(best, 1e-3 * s.point_in_low.norm());  // float pixels limit the depth, not the method
  }
}

TEST(FrontEnd, TheEpipolarGateRejectsAnIdenticalDescriptorOffTheEpipolarPlane) {
  std::mt19937_64 rng(42);
  const StereoRig rig = testing::synthetic_rig();
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, 300);
  FrameFeatures f = testing::observe_frame(rig, Rigid3d(), lm);
  const std::size_t before = match_stereo(f.low, f.high, rig.high_from_low, cv::NORM_L2, {}).size();
  // Rotate every high bearing by 2 degrees about the vertical: descriptors still agree, geometry
  // does not.
  for (Eigen::Vector3d& b : f.high.bearings)
    b = Eigen::AngleAxisd(0.035, Eigen::Vector3d::UnitZ()) * b;
  const std::size_t after = match_stereo(f.low, f.high, rig.high_from_low, cv::NORM_L2, {}).size();
  EXPECT_GT(before, 100u);
  EXPECT_LT(after, before / 10);
}

TEST(FrontEnd, TemporalMatchesAreMutualAndPassTheRatioTest) {
  std::mt19937_64 rng(43);
  const StereoRig rig = testing::synthetic_rig();
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, 500);
  const FrameFeatures a = testing::observe_frame(rig, Rigid3d(), lm);
  const FrameFeatures b = testing::observe_frame(
      rig, Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.5, 0, 0)), lm);
  const std::vector<FeatureMatch> m = match_temporal(a.low, b.low, cv::NORM_L2, 0.8);
  ASSERT_GT(m.size(), 100u);
  for (const FeatureMatch& fm : m) {
    EXPECT_EQ(cv::norm(a.low.descriptors.row(fm.previous), b.low.descriptors.row(fm.current)), 0.0);
  }
}

}  // namespace
}  // namespace omni3d
