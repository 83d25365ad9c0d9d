// The 180-degree order ambiguity of boards with cols + rows even (board_order.h), on synthetic
// corners of 8x6 and 9x7 boards: the detector may number a board from either end in each image.
#include "omni3d/stereo/board_order.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "../board/synthetic.h"
#include "omni3d/stereo/stereo_calibration.h"

namespace omni3d {
namespace {

Rigid3d rig_high_from_low() {
  return Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX())),
                 Eigen::Vector3d(0.003, -0.002, 0.1));
}

// Views of `board` seen by both sensors; each image's corners reversed (the half turn) at random,
// as a detector with no colour cue may number them; every view flagged ambiguous.
std::vector<StereoView> ambiguous_views(const StereoRig& rig, const BoardSpec& board, int count,
                                        double sigma_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<StereoView> views;
  while (static_cast<int>(views.size()) < count) {
    const Rigid3d pose = testing::random_board_pose(rng, board);
    StereoView v{"view" + std::to_string(views.size()), board.points(), {}, {}, true};
    if (!testing::project_board(rig.low, pose, board, &v.corners_low) ||
        !testing::project_board(rig.high, rig.high_from_low * pose, board, &v.corners_high)) {
      continue;
    }
    testing::add_pixel_noise(rng, sigma_px, &v.corners_low);
    testing::add_pixel_noise(rng, sigma_px, &v.corners_high);
    // Views 0, 2: high reversed; view 1: low reversed; view 3: both; the rest at random.
    const size_t i = views.size();
    const bool reverse_low = i == 1 || i == 3 || (i > 3 && rng() % 2);
    const bool reverse_high = i == 0 || i == 2 || i == 3 || (i > 3 && rng() % 2);
    if (reverse_low) std::reverse(v.corners_low.begin(), v.corners_low.end());
    if (reverse_high) std::reverse(v.corners_high.begin(), v.corners_high.end());
    views.push_back(v);
  }
  return views;
}

class BoardOrder : public ::testing::TestWithParam<BoardSpec> {
 protected:
  StereoRig rig{testing::distorted_test_camera(), testing::distorted_test_camera(),
                rig_high_from_low()};
};

TEST_P(BoardOrder, TheViewsAgreementRecoversTheBaselineExactly) {
  const std::vector<StereoView> views = ambiguous_views(rig, GetParam(), 6, 0.0, 3);
  const StereoCalibrationReport r = calibrate_stereo(rig.low, rig.high, views, {});
  EXPECT_LT((r.rig.high_from_low.translation - rig.high_from_low.translation).norm(), 1e-10)
      << r.brief();
  EXPECT_LT(rotation_angle_between(r.rig.high_from_low, rig.high_from_low), 1e-10);
  EXPECT_LT(r.rms_px, 1e-8);
  EXPECT_NE(r.order_note.find("agreement"), std::string::npos) << r.order_note;
  // Views 0 and 1 have their two images numbered from opposite ends: one of them is reversed.
  EXPECT_TRUE(r.high_order_reversed[0]);
  EXPECT_TRUE(r.high_order_reversed[1]);
  EXPECT_FALSE(r.high_order_reversed[3]);  // both reversed: consistent already
}

TEST_P(BoardOrder, WithNoiseTheBaselineIsWithinItsUncertainty) {
  const std::vector<StereoView> views = ambiguous_views(rig, GetParam(), 8, 0.2, 4);
  const StereoCalibrationReport r = calibrate_stereo(rig.low, rig.high, views, {});
  ASSERT_TRUE(r.covariance_ok) << r.covariance_message;
  EXPECT_LT(std::abs(r.rig.baseline_m() - rig.baseline_m()), 4 * r.baseline_std_m) << r.brief();
  EXPECT_LT(r.rms_px, 0.3);
}

TEST_P(BoardOrder, APriorDecidesEachViewAlone) {
  std::vector<StereoView> views = ambiguous_views(rig, GetParam(), 4, 0.0, 5);
  const BoardOrderReport order = resolve_board_orders(rig.low, rig.high, rig.high_from_low, &views);
  EXPECT_EQ(order.ambiguous, 4);
  EXPECT_NE(order.note.find("prior"), std::string::npos);
  for (const StereoView& v : views) {
    EXPECT_FALSE(v.order_ambiguous);
    const StereoCalibrationReport r = calibrate_stereo(rig.low, rig.high, {v}, {});
    EXPECT_LT((r.rig.high_from_low.translation - rig.high_from_low.translation).norm(), 1e-9)
        << v.name;
  }
}

TEST_P(BoardOrder, OneViewTakesTheShorterBaseline) {
  std::vector<StereoView> views = ambiguous_views(rig, GetParam(), 1, 0.0, 6);  // high reversed
  const BoardOrderReport order = resolve_board_orders(rig.low, rig.high, std::nullopt, &views);
  EXPECT_TRUE(order.reversed[0]) << order.note;
  const StereoCalibrationReport r = calibrate_stereo(rig.low, rig.high, views, {});
  EXPECT_LT((r.rig.high_from_low.translation - rig.high_from_low.translation).norm(), 1e-9);
}

TEST_P(BoardOrder, UnflaggedViewsAreTakenAsGivenAndThenDisagree) {
  // The same views without the flag: the pair numbered from opposite ends spoils the estimate
  // (this is what the resolution prevents).
  std::vector<StereoView> views = ambiguous_views(rig, GetParam(), 6, 0.0, 3);
  for (StereoView& v : views) v.order_ambiguous = false;
  const StereoCalibrationReport r = calibrate_stereo(rig.low, rig.high, views, {});
  EXPECT_TRUE(r.order_note.empty());
  EXPECT_GT(r.rms_px, 1.0);
}

std::string board_name(const ::testing::TestParamInfo<BoardSpec>& param) {
  return std::to_string(param.param.cols) + "x" + std::to_string(param.param.rows);
}

INSTANTIATE_TEST_SUITE_P(EvenBoards, BoardOrder,
                         ::testing::Values(BoardSpec{8, 6, 0.04}, BoardSpec{9, 7, 0.03}),
                         board_name);

}  // namespace
}  // namespace omni3d
