#include "omni3d/stereo/stereo_calibration.h"

#include <gtest/gtest.h>

#include <array>

#include "../board/synthetic.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

// The paper's rig (Table 3): two sensors stacked 10 cm apart, perfectly aligned. Both sensor
// frames have z pointing down in the rig, so the high sensor's centre is at z = -0.1 in the low
// frame and high_from_low = (I, (0, 0, 0.1)).
Rigid3d table3_high_from_low() {
  return Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 0.1));
}

UnifiedCamera<double> high_test_camera() {
  UnifiedCamera<double> c = testing::distorted_test_camera();
  c.params()[UnifiedCamera<double>::kXi] = 0.9;
  c.params()[UnifiedCamera<double>::kU0] = 514.0;
  return c;
}

std::vector<StereoView> make_views(const StereoRig& rig, int count, double sigma_px, unsigned seed,
                                   std::vector<Rigid3d>* low_from_board = nullptr) {
  std::mt19937 rng(seed);
  const BoardSpec board{8, 6, 0.04};
  std::vector<StereoView> views;
  while (static_cast<int>(views.size()) < count) {
    const Rigid3d pose = testing::random_board_pose(rng, board);
    StereoView v;
    v.name = "view" + std::to_string(views.size());
    v.board_points = board.points();
    if (!testing::project_board(rig.low, pose, board, &v.corners_low) ||
        !testing::project_board(rig.high, rig.high_from_low * pose, board, &v.corners_high)) {
      continue;
    }
    testing::add_pixel_noise(rng, sigma_px, &v.corners_low);
    testing::add_pixel_noise(rng, sigma_px, &v.corners_high);
    views.push_back(v);
    if (low_from_board) low_from_board->push_back(pose);
  }
  return views;
}

TEST(StereoCalibration, ExactOnNoiseFreeCorners) {
  const StereoRig truth{testing::distorted_test_camera(), high_test_camera(),
                        table3_high_from_low()};
  std::vector<Rigid3d> poses;
  const auto views = make_views(truth, 6, 0.0, 1, &poses);
  const StereoCalibrationReport r = calibrate_stereo(truth.low, truth.high, views, {});
  // The closed form (eqs 8-9) is already exact without noise; the refinement keeps it.
  EXPECT_LT((r.closed_form_high_from_low.translation - truth.high_from_low.translation).norm(),
            1e-9);
  EXPECT_LT(r.closed_form_rms_m, 1e-9);
  EXPECT_LT((r.rig.high_from_low.translation - truth.high_from_low.translation).norm(), 1e-10);
  EXPECT_LT(rotation_angle_between(r.rig.high_from_low, truth.high_from_low), 1e-10);
  EXPECT_LT(r.rms_px, 1e-8) << r.brief();
  for (size_t i = 0; i < poses.size(); ++i) {
    EXPECT_LT((r.low_from_board[i].translation - poses[i].translation).norm(), 1e-9);
  }
}

TEST(StereoCalibration, NoisyCornersWithinTheReportedStandardDeviations) {
  const StereoRig truth{testing::distorted_test_camera(), high_test_camera(),
                        table3_high_from_low()};
  const double sigma = 0.3;
  const auto views = make_views(truth, 8, sigma, 2);
  const StereoCalibrationReport r = calibrate_stereo(truth.low, truth.high, views, {});
  ASSERT_TRUE(r.covariance_ok) << r.covariance_message;
  // rms of the 2-D distance: sqrt(2) sigma for sigma per axis (less the fitted parameters).
  EXPECT_NEAR(r.rms_px, std::sqrt(2.0) * sigma, 0.1 * sigma) << r.brief();
  const Eigen::Vector3d error = r.rig.high_from_low.translation - truth.high_from_low.translation;
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(r.translation_std_m[i], 0.0);
    EXPECT_LT(std::abs(error[i]), 4.0 * r.translation_std_m[i]) << "axis " << i;
  }
  EXPECT_LT(std::abs(r.rig.baseline_m() - 0.1), 4.0 * r.baseline_std_m);
  EXPECT_LT(rotation_angle_between(r.rig.high_from_low, truth.high_from_low),
            4.0 * r.rotation_std_rad.norm());
  // The joint refinement does not do worse than the closed form on the baseline.
  EXPECT_LE(std::abs(r.rig.baseline_m() - 0.1),
            std::abs(r.closed_form_high_from_low.translation.norm() - 0.1) + 2 * r.baseline_std_m);
}

TEST(StereoCalibration, RefinesIntrinsicsToo) {
  const StereoRig truth{testing::distorted_test_camera(), high_test_camera(),
                        table3_high_from_low()};
  const auto views = make_views(truth, 10, 0.2, 3);
  UnifiedCamera<double> low_start = truth.low, high_start = truth.high;
  low_start.params()[UnifiedCamera<double>::kGammaU] += 3.0;
  high_start.params()[UnifiedCamera<double>::kU0] -= 2.0;
  StereoCalibrationOptions options;
  options.refine_intrinsics = true;
  options.select_tangential = false;  // the skew held at its start (the selection: below)
  const StereoCalibrationReport r = calibrate_stereo(low_start, high_start, views, options);
  ASSERT_TRUE(r.covariance_ok) << r.covariance_message;
  const int gu = UnifiedCamera<double>::kGammaU, u0 = UnifiedCamera<double>::kU0;
  EXPECT_LT(std::abs(r.rig.low.params()[gu] - truth.low.params()[gu]),
            4.0 * r.low_intrinsics_std[gu]);
  EXPECT_LT(std::abs(r.rig.high.params()[u0] - truth.high.params()[u0]),
            4.0 * r.high_intrinsics_std[u0]);
  EXPECT_EQ(r.rig.low.params()[UnifiedCamera<double>::kAlpha], low_start.alpha());  // held
  EXPECT_NEAR(r.rms_px, std::sqrt(2.0) * 0.2, 0.02) << r.brief();
}

// The joint refinement holds what each sensor's calibration held: by default the radial terms
// at exactly 0 (what the information criterion held, docs/calibration_parameters.md), or the
// mask given (CalibrationReport::fixed); an explicit mask that holds nothing frees them.
TEST(StereoCalibration, JointRefinementHoldsWhatTheMonoCalibrationsHeld) {
  using C = UnifiedCamera<double>;
  UnifiedCamera<double> low = testing::distorted_test_camera(), high = high_test_camera();
  for (int i : {C::kK1, C::kK2, C::kK5}) low.params()[i] = 0.0;  // held by the low calibration
  high.params()[C::kK5] = 0.0;                                   // k5 held (the default)
  const StereoRig truth{low, high, table3_high_from_low()};
  const auto views = make_views(truth, 10, 0.2, 5);
  UnifiedCamera<double> low_start = truth.low;
  low_start.params()[C::kGammaU] += 3.0;
  StereoCalibrationOptions options;
  options.refine_intrinsics = true;
  options.select_tangential = false;  // the masks alone (the selection: below)
  const StereoCalibrationReport held = calibrate_stereo(low_start, truth.high, views, options);
  for (int i : {C::kK1, C::kK2, C::kK5}) {
    EXPECT_EQ(held.rig.low.params()[i], 0.0) << "intrinsic " << i;
    EXPECT_TRUE(held.low_fixed[i]);
    EXPECT_EQ(held.low_intrinsics_std[i], 0.0);
  }
  EXPECT_EQ(held.rig.high.params()[C::kK5], 0.0);
  EXPECT_NE(held.rig.high.params()[C::kK1], truth.high.params()[C::kK1]);  // estimated: freed
  EXPECT_FALSE(held.high_fixed[C::kK1]);
  EXPECT_NE(held.rig.low.params()[C::kGammaU], low_start.params()[C::kGammaU]);
  EXPECT_TRUE(held.covariance_ok) << held.covariance_message;

  // The masks of the two calibrations given: the low one held nothing, the high one held k1.
  std::array<bool, 11> none{}, k1{};
  k1[C::kK1] = true;
  options.low_held = none;
  options.high_held = k1;
  const StereoCalibrationReport given = calibrate_stereo(low_start, truth.high, views, options);
  EXPECT_NE(given.rig.low.params()[C::kK1], 0.0);
  EXPECT_NE(given.rig.low.params()[C::kK5], 0.0);
  EXPECT_FALSE(given.low_fixed[C::kK1]);
  EXPECT_EQ(given.rig.high.params()[C::kK1], truth.high.params()[C::kK1]);
  EXPECT_NE(given.rig.high.params()[C::kK5], 0.0);
  EXPECT_TRUE(given.low_fixed[C::kAlpha]);  // options.fixed_intrinsics still held
  EXPECT_EQ(given.rig.low.params()[C::kAlpha], low_start.params()[C::kAlpha]);

  // Without refine_intrinsics every intrinsic is held.
  options.refine_intrinsics = false;
  const StereoCalibrationReport pose_only = calibrate_stereo(low_start, truth.high, views, options);
  for (int i = 0; i < 11; ++i) EXPECT_TRUE(pose_only.low_fixed[i] && pose_only.high_fixed[i]);
}

// Issue 26: two sensors calibrated from 6 views each start the joint refinement with a skew and
// tangential terms of their own that the truth does not have; held at those estimates (the skew)
// or free, they trade with the principal points and the baseline. The information criterion
// holds them at 0, which brings the baseline back within its standard deviation.
TEST(StereoCalibration, SkewAndTangentialTermsTheDataDoNotShowAreHeldAtZero) {
  using C = UnifiedCamera<double>;
  UnifiedCamera<double> low = testing::distorted_test_camera(), high = high_test_camera();
  for (UnifiedCamera<double>* c : {&low, &high}) {
    for (int i : {C::kK3, C::kK4, C::kAlpha, C::kK5}) c->params()[i] = 0.0;
  }
  const StereoRig truth{low, high, table3_high_from_low()};
  const auto views = make_views(truth, 6, 0.05, 7);
  UnifiedCamera<double> low_start = low, high_start = high;  // as 6-view calibrations left them
  low_start.params()[C::kAlpha] = 4e-4;
  low_start.params()[C::kK3] = 3e-4;
  high_start.params()[C::kAlpha] = -4e-4;
  high_start.params()[C::kK4] = -3e-4;
  std::array<bool, 11> calibrated{};  // what their calibrations held: k5
  calibrated[C::kK5] = true;
  StereoCalibrationOptions options;
  options.refine_intrinsics = true;
  options.low_held = options.high_held = calibrated;
  const StereoCalibrationReport r = calibrate_stereo(low_start, high_start, views, options);
  for (int i : {C::kK3, C::kK4, C::kAlpha}) {
    EXPECT_EQ(r.rig.low.params()[i], 0.0) << i;
    EXPECT_EQ(r.rig.high.params()[i], 0.0) << i;
    EXPECT_TRUE(r.low_fixed[i] && r.high_fixed[i]) << i;
  }
  EXPECT_NE(r.model_note.find("held at 0"), std::string::npos) << r.model_note;
  ASSERT_TRUE(r.covariance_ok) << r.covariance_message;
  const double error = std::abs(r.rig.baseline_m() - 0.1);
  EXPECT_LT(error, 3.0 * r.baseline_std_m) << r.brief();
  // Without the selection (the skews held at their starts, the tangential terms free): worse.
  options.select_tangential = false;
  const StereoCalibrationReport kept = calibrate_stereo(low_start, high_start, views, options);
  EXPECT_GT(std::abs(kept.rig.baseline_m() - 0.1), 2.0 * error) << kept.brief();
}

// Tangential terms that the corners do show are kept (as the sensors' calibrations).
TEST(StereoCalibration, TangentialTermsTheDataShowAreKept) {
  using C = UnifiedCamera<double>;
  UnifiedCamera<double> low = testing::distorted_test_camera(), high = high_test_camera();
  low.params()[C::kK3] = 3e-3;
  high.params()[C::kK4] = -3e-3;
  const StereoRig truth{low, high, table3_high_from_low()};
  const auto views = make_views(truth, 6, 0.05, 8);
  std::array<bool, 11> calibrated{};
  calibrated[C::kK5] = true;
  StereoCalibrationOptions options;
  options.refine_intrinsics = true;
  options.low_held = options.high_held = calibrated;
  const StereoCalibrationReport r = calibrate_stereo(low, high, views, options);
  EXPECT_NE(r.model_note.find("as the sensors' calibrations"), std::string::npos) << r.model_note;
  EXPECT_NEAR(r.rig.low.params()[C::kK3], 3e-3, 3.0 * r.low_intrinsics_std[C::kK3]);
  EXPECT_NEAR(r.rig.high.params()[C::kK4], -3e-3, 3.0 * r.high_intrinsics_std[C::kK4]);
  EXPECT_EQ(r.rig.low.params()[C::kAlpha], low.params()[C::kAlpha]);  // held (fixed_intrinsics)
}

// Boards seen by one sensor only join that sensor's intrinsics in the joint refinement (through
// poses of their own): every board view of both sensors counts, as in their own calibrations.
TEST(StereoCalibration, BoardsSeenByOneSensorOnlyRefineItsIntrinsicsToo) {
  using C = UnifiedCamera<double>;
  const StereoRig truth{testing::distorted_test_camera(), high_test_camera(),
                        table3_high_from_low()};
  const auto views = make_views(truth, 4, 0.1, 9);
  const auto others = make_views(truth, 12, 0.1, 10);
  std::vector<SingleSensorView> single;
  for (size_t i = 0; i < others.size(); ++i) {
    const bool high = i % 2 == 1;
    single.push_back({others[i].name, high, others[i].board_points,
                      high ? others[i].corners_high : others[i].corners_low});
  }
  std::array<bool, 11> calibrated{};  // what the calibrations held by default: k5
  calibrated[C::kK5] = true;
  StereoCalibrationOptions options;
  options.refine_intrinsics = true;
  options.select_tangential = false;
  options.low_held = options.high_held = calibrated;
  const StereoCalibrationReport pairs_only =
      calibrate_stereo(truth.low, truth.high, views, options);
  const StereoCalibrationReport all =
      calibrate_stereo(truth.low, truth.high, views, options, single);
  EXPECT_EQ(pairs_only.single_views, 0);
  EXPECT_EQ(all.single_views, 12);
  ASSERT_TRUE(all.covariance_ok && pairs_only.covariance_ok) << all.covariance_message;
  for (int i : {C::kXi, C::kGammaU, C::kU0, C::kV0}) {
    EXPECT_LT(all.low_intrinsics_std[i], 0.8 * pairs_only.low_intrinsics_std[i]) << i;
    EXPECT_LT(all.high_intrinsics_std[i], 0.8 * pairs_only.high_intrinsics_std[i]) << i;
    EXPECT_LT(std::abs(all.rig.low.params()[i] - truth.low.params()[i]),
              4.0 * all.low_intrinsics_std[i])
        << i;
  }
  EXPECT_LT(all.baseline_std_m, pairs_only.baseline_std_m) << all.brief();
  // Without refine_intrinsics they say nothing about the rig: not used.
  options.refine_intrinsics = false;
  EXPECT_EQ(calibrate_stereo(truth.low, truth.high, views, options, single).single_views, 0);
}

TEST(StereoCalibration, BadInputIsAClearError) {
  const StereoRig truth{testing::distorted_test_camera(), high_test_camera(),
                        table3_high_from_low()};
  EXPECT_THROW(calibrate_stereo(truth.low, truth.high, {}, {}), EstimationError);
  auto views = make_views(truth, 2, 0.0, 4);
  views[1].corners_high.pop_back();
  try {
    calibrate_stereo(truth.low, truth.high, views, {});
    FAIL() << "no error";
  } catch (const EstimationError& e) {
    EXPECT_NE(std::string(e.what()).find("view1"), std::string::npos) << e.what();
  }
}

// Issue 26: --low and --high exchanged give a rig as good as the true one, upside down: named
// (the low sensor above the high one); the true rig and a side-by-side one are not.
TEST(StereoCalibration, SwappedSensorsAreNamedFromTheRigAlone) {
  const StereoRig truth{testing::distorted_test_camera(), high_test_camera(),
                        table3_high_from_low()};
  std::vector<StereoView> views = make_views(truth, 6, 0.1, 5);
  const StereoCalibrationReport right = calibrate_stereo(truth.low, truth.high, views, {});
  EXPECT_EQ(swapped_sensors_reason(right.rig), "");
  for (StereoView& v : views) std::swap(v.corners_low, v.corners_high);
  const StereoCalibrationReport swapped = calibrate_stereo(truth.high, truth.low, views, {});
  EXPECT_EQ(implausible_stereo_calibration(swapped), "");  // it fits as well as the true rig
  EXPECT_NEAR(swapped.rig.baseline_m(), 0.1, 1e-3);
  const std::string why = swapped_sensors_reason(swapped.rig);
  EXPECT_NE(why.find("100"), std::string::npos) << why;
  EXPECT_NE(why.find("swapped"), std::string::npos) << why;
  StereoRig side_by_side = truth;
  side_by_side.high_from_low.translation = Eigen::Vector3d(0.12, 0.0, -0.01);
  EXPECT_EQ(swapped_sensors_reason(side_by_side), "");
}

}  // namespace
}  // namespace omni3d
