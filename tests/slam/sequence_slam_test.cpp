// Issue 22 item 6: when a SLAM run has failed (exit 3 in `omni3d slam`): no pose, or poses for
// fewer than kMinTrackedShare of the frames it was given. And run_frames_slam's frames from a
// callback (issue 28: the estimator reads no file).
#include "omni3d/slam/sequence_slam.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "synthetic_track.h"

namespace omni3d {
namespace {

// `states` as the frames of a run, with a pose for every frame that the tracker placed.
SequenceSlamResult run_of(const std::vector<TrackState>& states) {
  SequenceSlamResult result;
  for (size_t k = 0; k < states.size(); ++k) {
    FrameLog f;
    f.frame = static_cast<int>(k);
    f.state = states[k];
    f.message = states[k] == TrackState::kSkipped ? "too few features" : "";
    result.frames.push_back(f);
    if (states[k] != TrackState::kSkipped && states[k] != TrackState::kLost) {
      result.trajectory.push_back({static_cast<double>(k), Rigid3d()});
    }
  }
  return result;
}

constexpr TrackState kInit = TrackState::kInitialised, kTrack = TrackState::kTracking,
                     kSkip = TrackState::kSkipped, kLost = TrackState::kLost;

TEST(TrackingFailure, NoPoseIsAFailureThatSaysWhy) {
  EXPECT_EQ(tracking_failure(run_of({kSkip, kSkip, kSkip})),
            "0 poses of 3 frames (3 skipped, 0 lost): no frame was tracked; frame 0: too few "
            "features");
  EXPECT_EQ(tracking_failure(run_of({})),
            "0 poses of 0 frames (0 skipped, 0 lost): no frame was "
            "tracked");
}

TEST(TrackingFailure, FewerThanHalfTheFramesWithAPoseIsAFailure) {
  ASSERT_EQ(kMinTrackedShare, 0.5);
  EXPECT_EQ(tracking_failure(run_of({kInit, kSkip, kLost, kSkip})),
            "1 poses of 4 frames (2 skipped, 1 lost): fewer than 50 % of the frames were "
            "tracked; frame 1: too few features");
  EXPECT_EQ(tracking_failure(run_of({kInit, kTrack, kLost, kSkip})), "");  // exactly half
  EXPECT_EQ(tracking_failure(run_of({kInit})), "");
}

// run_frames_slam takes its frames from the callback, in order, with their own numbers: a frame
// without its high image and an unreadable one are skipped with their reasons before any feature
// is computed; the masks are asked once, at the first stereo pair, with no images under no_mirror.
TEST(RunFramesSlam, TakesItsFramesFromTheCallbackAndSkipsThoseWithoutAStereoPair) {
  const cv::Mat grey(64, 64, CV_8UC1, cv::Scalar(0));
  std::vector<SlamFrame> frames = {{0, 0, grey, cv::Mat(), ""},
                                   {1, 100000000, cv::Mat(), cv::Mat(), "cam0/1.png: unreadable"},
                                   {5, 500000000, grey, grey, ""},
                                   {6, 600000000, grey, grey, ""}};
  size_t next = 0;
  const NextSlamFrame give = [&]() -> std::optional<SlamFrame> {
    if (next == frames.size()) return std::nullopt;
    return frames[next++];
  };
  int masks_asked = 0;
  const SlamMasks masks = [&](const cv::Mat& low, const cv::Mat& high) {
    ++masks_asked;
    EXPECT_TRUE(low.empty() && high.empty());  // no_mirror: nothing to search a circle in
    return std::pair(cv::Mat(), cv::Mat());
  };
  std::vector<std::pair<int, int>> progress;
  SequenceSlamOptions options;
  options.no_mirror = true;
  const SequenceSlamResult r = run_frames_slam(
      give, 7, masks, testing::synthetic_rig(), options,
      [&](const FrameLog&, int done, int total) { progress.emplace_back(done, total); });
  ASSERT_EQ(r.frames.size(), 4u);
  EXPECT_EQ(r.frames[0].message, "no high image (SLAM needs a stereo pair)");
  EXPECT_EQ(r.frames[1].message, "cam0/1.png: unreadable");
  EXPECT_EQ(r.frames[2].frame, 5);
  for (const FrameLog& f : r.frames) EXPECT_EQ(f.state, TrackState::kSkipped) << f.message;
  EXPECT_EQ(masks_asked, 1);
  EXPECT_EQ(progress, (std::vector<std::pair<int, int>>{{1, 7}, {2, 7}, {6, 7}, {7, 7}}));
  EXPECT_TRUE(r.trajectory.empty());
  EXPECT_NE(tracking_failure(r).find("no frame was tracked"), std::string::npos);
}

}  // namespace
}  // namespace omni3d
