// Issue 22 item 6: when a SLAM run has failed (exit 3 in `omni3d slam`): no pose, or poses for
// fewer than kMinTrackedShare of the frames it was given.
#include "omni3d/slam/sequence_slam.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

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

}  // namespace
}  // namespace omni3d
