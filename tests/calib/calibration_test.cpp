#include "omni3d/calib/calibration.h"

#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include <cstdio>
#include <limits>
#include <stdexcept>

#include "../board/synthetic.h"
#include "omni3d/board/board_pose.h"
#include "omni3d/costs/reprojection_cost.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;
const BoardSpec kBoard{8, 6, 0.04};

struct SyntheticSet {
  std::vector<CalibrationView> views;
  std::vector<Rigid3d> poses;
};

SyntheticSet make_views(const Camera& camera, int count, unsigned seed, double noise_px) {
  std::mt19937 rng(seed);
  SyntheticSet set;
  while (static_cast<int>(set.views.size()) < count) {
    const Rigid3d pose = testing::random_board_pose(rng, kBoard);
    CalibrationView view{"view" + std::to_string(set.views.size()), {}};
    if (!testing::project_board(camera, pose, kBoard, &view.corners_px)) continue;
    testing::add_pixel_noise(rng, noise_px, &view.corners_px);
    set.views.push_back(view);
    set.poses.push_back(pose);
  }
  return set;
}

// Mean distance between the true, noise-free corner pixels and those of the estimated model and
// poses (free of the gauge between the frame's tilt and u0, v0, k3, k4), over views of `set`
// other than `skip`.
double mean_model_error(const CalibrationReport& report, const SyntheticSet& set,
                        const Camera& truth, int skip = -1) {
  double sum = 0.0;
  int count = 0;
  for (size_t v = 0; v < set.views.size(); ++v) {
    if (static_cast<int>(v) == skip) continue;
    for (const Eigen::Vector3d& point : kBoard.points()) {
      Eigen::Vector2d expected, estimated;
      if (!truth.project(set.poses[v] * point, &expected) ||
          !report.camera.project(report.views[v].sensor_from_board * point, &estimated)) {
        return std::numeric_limits<double>::infinity();
      }
      sum += (expected - estimated).norm();
      ++count;
    }
  }
  return sum / count;
}

// Every parameter free (k5 too: the test camera has one), no radial-term selection.
CalibrationOptions options_with_guess(const Eigen::Vector2d& principal_point) {
  CalibrationOptions options;
  options.unfix("k5");
  options.select_radial_terms = false;
  options.init.principal_point = principal_point;
  return options;
}

// The default options (k5 held, radial terms chosen) with the image centre as the guess.
CalibrationOptions default_options() {
  CalibrationOptions options;
  options.init.principal_point = Eigen::Vector2d(511.5, 511.5);
  return options;
}

// The test camera without k5 (held by default).
Camera distorted_without_k5() {
  Camera camera = testing::distorted_test_camera();
  camera.params()[Camera::kK5] = 0.0;
  return camera;
}

void expect_relative(const Camera& estimate, const Camera& truth, double tolerance) {
  for (int i = 0; i < Camera::N; ++i) {
    const double scale = std::max(std::abs(truth.params()[i]), 1e-300);
    EXPECT_LE(std::abs(estimate.params()[i] - truth.params()[i]) / scale, tolerance)
        << Camera::names()[i] << ": " << estimate.params()[i] << " vs " << truth.params()[i];
  }
}

TEST(Calibration, NoiseFreeRefinementRecoversEveryParameter) {
  const Camera truth = testing::distorted_test_camera();
  const SyntheticSet set = make_views(truth, 20, 21, 0.0);
  // Start: distortion and skew zero, xi and gamma 5 % off, poses from that camera.
  Camera start = Camera::ideal(truth.xi() * 1.05, truth.gamma_u() * 0.95, truth.gamma_v() * 0.95,
                               truth.u0() + 4, truth.v0() - 3);
  std::vector<Rigid3d> poses;
  for (const CalibrationView& view : set.views) {
    poses.push_back(estimate_board_pose(start, view.corners_px, kBoard.points()));
  }
  const CalibrationReport report =
      refine_calibration(start, poses, set.views, kBoard, options_with_guess({512, 512}));
  expect_relative(report.camera, truth, 1e-6);
  EXPECT_LT(report.rms_px, 1e-6);
  for (size_t v = 0; v < set.views.size(); ++v) {
    EXPECT_LT(rotation_angle_between(report.views[v].sensor_from_board, set.poses[v]), 1e-8);
  }
}

TEST(Calibration, NoiseFreeFromNoGuessRecoversEveryParameter) {
  const Camera truth = testing::distorted_test_camera();
  const SyntheticSet set = make_views(truth, 20, 22, 0.0);
  // Only the image centre is known.
  const CalibrationReport report = calibrate(set.views, kBoard, options_with_guess({511.5, 511.5}));
  EXPECT_TRUE(report.rejected.empty());
  expect_relative(report.camera, truth, 1e-6);
}

TEST(Calibration, NoisyParametersLieWithinThreeSigmaOfTheReportedStd) {
  const Camera truth = testing::distorted_test_camera();
  const SyntheticSet set = make_views(truth, 30, 23, 0.3);
  const CalibrationReport report = calibrate(set.views, kBoard, options_with_guess({511.5, 511.5}));
  ASSERT_TRUE(report.covariance_ok) << report.covariance_message;
  for (int i = 0; i < Camera::N; ++i) {
    const double error = std::abs(report.camera.params()[i] - truth.params()[i]);
    EXPECT_GT(report.std_dev[i], 0.0) << Camera::names()[i];
    EXPECT_LE(error, 3.0 * report.std_dev[i]) << Camera::names()[i] << " std " << report.std_dev[i];
  }
  // xi, gamma, the radial terms and (u0, v0, k3, k4 against a small tilt of the frame, which the
  // poses absorb) are strongly correlated, so some std are large; the estimated model and poses
  // together are accurate: they put the board corners within a fraction of the noise of the
  // true, noise-free projections.
  EXPECT_LT(mean_model_error(report, set, truth), 0.1);
  EXPECT_LT(report.std_dev[Camera::kU0], 2.0);
  // rms of 2-D residuals for 0.3 px per-axis noise is about 0.42 px.
  EXPECT_GT(report.rms_px, 0.35);
  EXPECT_LT(report.rms_px, 0.47);
}

TEST(Calibration, ReportsCorrelationsAndWarnsOfPairsAbove099) {
  const Camera truth = testing::distorted_test_camera();
  const SyntheticSet set = make_views(truth, 30, 23, 0.3);
  CalibrationOptions options = options_with_guess({511.5, 511.5});
  options.fix("k5");
  const CalibrationReport report = calibrate(set.views, kBoard, options);
  ASSERT_TRUE(report.covariance_ok) << report.covariance_message;
  size_t above = 0;
  for (int i = 0; i < Camera::N; ++i) {
    for (int j = 0; j < Camera::N; ++j) {
      const double c = report.correlation(i, j);
      if (i == Camera::kK5 || j == Camera::kK5) {
        EXPECT_TRUE(std::isnan(c)) << "a fixed parameter has no correlation";
        continue;
      }
      EXPECT_NEAR(c, report.correlation(j, i), 1e-12);
      EXPECT_LE(std::abs(c), 1.0 + 1e-9);
      if (i == j) {
        EXPECT_NEAR(c, 1.0, 1e-9);
      }
      if (i < j && std::abs(c) > kCorrelationWarning) ++above;
    }
  }
  EXPECT_EQ(report.correlation_warnings.size(), above);
  // xi and gamma trade along the unified model's valley (section 3.1): strongly correlated.
  EXPECT_GT(std::abs(report.correlation(Camera::kXi, Camera::kGammaU)), 0.5);
  for (const std::string& w : report.correlation_warnings) {
    EXPECT_NE(report.full().find(w), std::string::npos);
  }
}

TEST(Calibration, FixedParametersStayAtTheirStart) {
  Camera truth = testing::distorted_test_camera();
  truth.params()[Camera::kAlpha] = 0.0;
  truth.params()[Camera::kK5] = 0.0;
  const SyntheticSet set = make_views(truth, 15, 24, 0.0);
  CalibrationOptions options = options_with_guess({511.5, 511.5});
  options.fix("skew");
  options.fix("k5");
  EXPECT_THROW(options.fix("k6"), std::invalid_argument);
  const CalibrationReport report = calibrate(set.views, kBoard, options);
  EXPECT_EQ(report.camera.params()[Camera::kAlpha], 0.0);
  EXPECT_EQ(report.camera.params()[Camera::kK5], 0.0);
  EXPECT_EQ(report.std_dev[Camera::kAlpha], 0.0);
  expect_relative(report.camera, truth, 1e-6);
}

TEST(Calibration, HoldsK5ByDefault) {
  EXPECT_TRUE(CalibrationOptions{}.fixed[Camera::kK5]);
  for (int i = 0; i < Camera::N; ++i) {
    if (i != Camera::kK5) {
      EXPECT_FALSE(CalibrationOptions{}.fixed[i]) << Camera::names()[i];
    }
  }
  CalibrationOptions options;
  options.unfix("k5");
  EXPECT_FALSE(options.fixed[Camera::kK5]);
  // An unknown name is its reader's to refuse (unknown_intrinsic_reason); here, a broken contract.
  EXPECT_EQ(unknown_intrinsic_reason("k5"), "");
  EXPECT_NE(unknown_intrinsic_reason("k6").find("unknown parameter 'k6' (known: xi,"),
            std::string::npos)
      << unknown_intrinsic_reason("k6");
  try {
    options.unfix("k6");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "CalibrationOptions::unfix: " + unknown_intrinsic_reason("k6"));
  }
}

// Issue 12: with k5 free, xi, gamma and the radial terms trade along a valley that the views
// hardly see (correlations above 0.99, and a warning says so); with k5 held (the default, and the
// truth's value here) xi and gamma are recovered to 1 % and 0.5 % from noisy corners.
TEST(Calibration, WithK5HeldXiAndGammaAreToldApart) {
  const Camera truth = distorted_without_k5();
  const SyntheticSet set = make_views(truth, 20, 29, 0.1);
  const CalibrationOptions held = default_options();
  const CalibrationReport report = calibrate(set.views, kBoard, held);
  EXPECT_LT(std::abs(report.camera.xi() / truth.xi() - 1), 0.01) << report.full();
  EXPECT_LT(std::abs(report.camera.gamma_u() / truth.gamma_u() - 1), 0.005) << report.full();
  EXPECT_LT(std::abs(report.camera.gamma_v() / truth.gamma_v() - 1), 0.005) << report.full();

  CalibrationOptions free = held;
  free.unfix("k5");
  free.select_radial_terms = false;  // every radial term estimated
  const CalibrationReport valley = calibrate(set.views, kBoard, free);
  ASSERT_TRUE(valley.covariance_ok) << valley.covariance_message;
  EXPECT_GT(std::abs(valley.correlation(Camera::kXi, Camera::kK5)), kCorrelationWarning);
  EXPECT_GT(std::abs(valley.correlation(Camera::kXi, Camera::kGammaU)), kCorrelationWarning);
  EXPECT_FALSE(valley.correlation_warnings.empty());
  std::printf(
      "[ figure ] xi error %.4f %% (k5 held) vs %.4f %% (k5 free); gamma_u %.4f %% vs %.4f %%\n",
      100 * (report.camera.xi() / truth.xi() - 1), 100 * (valley.camera.xi() / truth.xi() - 1),
      100 * (report.camera.gamma_u() / truth.gamma_u() - 1),
      100 * (valley.camera.gamma_u() / truth.gamma_u() - 1));
  for (const std::string& w : valley.correlation_warnings)
    std::printf("  k5 free: %s\n", w.c_str());
  for (const std::string& w : report.correlation_warnings)
    std::printf("  k5 held: %s\n", w.c_str());
}

// Issue 12: views in a narrow band of elevations (as Table 1's renders) of a sensor with no
// distortion: with k1 and k2 free, xi, gamma_u, k1 and k2 trade along the valley (correlations
// above 0.99) and xi and gamma drift; the default compares none, k1, k1 + k2 by the Bayesian
// information criterion, finds that the terms do not pay for themselves, holds them at 0 and
// recovers xi and gamma.
TEST(Calibration, HoldsRadialTermsThatTheViewsDoNotSupport) {
  const Camera truth = Camera::ideal(0.95, 300.0, -301.0, 512.3, 509.7);
  std::mt19937 rng(31);
  SyntheticSet set;
  while (set.views.size() < 20) {
    const Rigid3d pose = testing::random_board_pose(rng, kBoard, -0.15, 0.3, 0.6, 1.0, 0.5);
    CalibrationView view{"view" + std::to_string(set.views.size()), {}};
    if (!testing::project_board(truth, pose, kBoard, &view.corners_px)) continue;
    testing::add_pixel_noise(rng, 0.1, &view.corners_px);
    set.views.push_back(view);
    set.poses.push_back(pose);
  }
  const CalibrationOptions automatic = default_options();
  const CalibrationReport report = calibrate(set.views, kBoard, automatic);
  ASSERT_EQ(report.radial_models.size(), 3u);
  EXPECT_EQ(report.radial_models[0].terms, "none");
  EXPECT_EQ(report.radial_models[2].terms, "k1 k2");
  EXPECT_EQ(report.radial_choice, 0) << report.full();
  EXPECT_TRUE(report.fixed[Camera::kK1] && report.fixed[Camera::kK2]);
  EXPECT_EQ(report.camera.params()[Camera::kK1], 0.0);
  EXPECT_EQ(report.std_dev[Camera::kK1], 0.0);
  EXPECT_LT(std::abs(report.camera.xi() / truth.xi() - 1), 0.01) << report.full();
  EXPECT_LT(std::abs(report.camera.gamma_u() / truth.gamma_u() - 1), 0.005) << report.full();
  EXPECT_NE(report.full().find("radial terms none"), std::string::npos);

  CalibrationOptions all = automatic;
  all.select_radial_terms = false;
  const CalibrationReport valley = calibrate(set.views, kBoard, all);
  EXPECT_TRUE(valley.radial_models.empty());
  EXPECT_EQ(valley.radial_choice, -1);
  ASSERT_TRUE(valley.covariance_ok) << valley.covariance_message;
  EXPECT_GT(std::abs(valley.correlation(Camera::kXi, Camera::kK1)), kCorrelationWarning);
  // The full model fits the noise a little better (the criterion's penalty is what it pays).
  EXPECT_LE(valley.rms_px, report.rms_px);
  EXPECT_GT(valley.std_dev[Camera::kXi], 5.0 * report.std_dev[Camera::kXi]);
  std::printf(
      "[ figure ] narrow band, no distortion: xi error %.4f %% (auto: none) vs %.4f %% "
      "(k1 k2 free), gamma_u %.4f %% vs %.4f %%; std of xi %.2g vs %.2g\n",
      100 * (report.camera.xi() / truth.xi() - 1), 100 * (valley.camera.xi() / truth.xi() - 1),
      100 * (report.camera.gamma_u() / truth.gamma_u() - 1),
      100 * (valley.camera.gamma_u() / truth.gamma_u() - 1), report.std_dev[Camera::kXi],
      valley.std_dev[Camera::kXi]);
}

// A lens's distortion is far above the noise: the criterion keeps k1 and k2.
TEST(Calibration, KeepsTheRadialTermsOfADistortedSensor) {
  const Camera truth = distorted_without_k5();
  const SyntheticSet set = make_views(truth, 15, 32, 0.1);
  const CalibrationOptions automatic = default_options();
  const CalibrationReport report = calibrate(set.views, kBoard, automatic);
  ASSERT_EQ(report.radial_models.size(), 3u);
  EXPECT_EQ(report.radial_choice, 2) << report.full();
  EXPECT_GT(report.radial_models[0].bic, report.radial_models[2].bic);
  EXPECT_FALSE(report.fixed[Camera::kK1] || report.fixed[Camera::kK2]);
  EXPECT_NEAR(report.camera.params()[Camera::kK1], truth.params()[Camera::kK1],
              3 * report.std_dev[Camera::kK1]);
  // k5 freed: a fourth model; noise-free data with a k5 choose it.
  Camera with_k5 = testing::distorted_test_camera();
  CalibrationOptions k5 = automatic;
  k5.unfix("k5");
  const CalibrationReport exact = calibrate(make_views(with_k5, 15, 33, 0.0).views, kBoard, k5);
  ASSERT_EQ(exact.radial_models.size(), 4u);
  EXPECT_EQ(exact.radial_models[3].terms, "k1 k2 k5");
  EXPECT_EQ(exact.radial_choice, 3) << exact.full();
  expect_relative(exact.camera, with_k5, 1e-6);
}

// The standard deviations (the normal matrix with the poses eliminated) agree with
// ceres::Covariance on the same problem, the rotation and translation in separate blocks.
TEST(Calibration, CovarianceAgreesWithCeresCovariance) {
  const Camera truth = testing::distorted_test_camera();
  const SyntheticSet set = make_views(truth, 12, 34, 0.2);
  CalibrationOptions options = options_with_guess({511.5, 511.5});
  options.fix("k5");
  const CalibrationReport report = calibrate(set.views, kBoard, options);
  ASSERT_TRUE(report.covariance_ok) << report.covariance_message;
  ASSERT_EQ(report.views.size(), set.views.size());

  Eigen::Matrix<double, 11, 1> intrinsics = report.camera.params();
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<Eigen::Vector3d> translations;
  for (const ViewResult& view : report.views) {
    rotations.push_back(view.sensor_from_board.rotation);
    translations.push_back(view.sensor_from_board.translation);
  }
  ceres::Problem problem;
  const std::vector<Eigen::Vector3d> points = kBoard.points();
  for (size_t v = 0; v < set.views.size(); ++v) {
    for (size_t k = 0; k < points.size(); ++k) {
      problem.AddResidualBlock(
          BoardReprojectionError::Create(set.views[v].corners_px[k], points[k]), nullptr,
          intrinsics.data(), rotations[v].coeffs().data(), translations[v].data());
    }
    problem.SetManifold(rotations[v].coeffs().data(), new ceres::EigenQuaternionManifold);
  }
  problem.SetManifold(intrinsics.data(), new ceres::SubsetManifold(Camera::N, {Camera::kK5}));
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {
      {intrinsics.data(), intrinsics.data()}};
  ASSERT_TRUE(covariance.Compute(blocks, &problem));
  Eigen::Matrix<double, 11, 11, Eigen::RowMajor> cov;
  covariance.GetCovarianceBlock(intrinsics.data(), intrinsics.data(), cov.data());
  const double corners = static_cast<double>(set.views.size() * points.size());
  const double free_parameters = 10 + 6 * static_cast<double>(set.views.size());
  const double variance = report.rms_px * report.rms_px * corners / (2 * corners - free_parameters);
  for (int i = 0; i < Camera::N; ++i) {
    if (i == Camera::kK5) {
      EXPECT_EQ(report.std_dev[i], 0.0);
      continue;
    }
    EXPECT_NEAR(report.std_dev[i], std::sqrt(cov(i, i) * variance), 1e-6 * report.std_dev[i])
        << Camera::names()[i];
  }
  EXPECT_NEAR(report.correlation(Camera::kXi, Camera::kGammaU),
              cov(Camera::kXi, Camera::kGammaU) /
                  std::sqrt(cov(Camera::kXi, Camera::kXi) * cov(Camera::kGammaU, Camera::kGammaU)),
              1e-6);
}

TEST(Calibration, HuberLossResistsAViewWithWrongCorners) {
  const Camera truth = testing::distorted_test_camera();
  SyntheticSet set = make_views(truth, 15, 25, 0.1);
  for (int k = 0; k < 6; ++k) set.views[3].corners_px[k] += Eigen::Vector2d(8.0, -6.0);
  CalibrationOptions plain = options_with_guess({511.5, 511.5});
  plain.outlier_factor = 0;  // measure the loss alone
  CalibrationOptions robust = plain;
  robust.huber_px = 1.0;
  const double plain_error = mean_model_error(calibrate(set.views, kBoard, plain), set, truth, 3);
  const double robust_error = mean_model_error(calibrate(set.views, kBoard, robust), set, truth, 3);
  EXPECT_LT(robust_error, 0.5 * plain_error);
}

TEST(Calibration, ReportsViewsThatAreNotUsedByName) {
  const Camera truth = testing::distorted_test_camera();
  SyntheticSet set = make_views(truth, 12, 26, 0.0);
  set.views[4].corners_px.pop_back();  // wrong corner count
  std::reverse(set.views[7].corners_px.begin(), set.views[7].corners_px.begin() + 20);  // scrambled
  const CalibrationReport report = calibrate(set.views, kBoard, options_with_guess({511.5, 511.5}));
  ASSERT_EQ(report.rejected.size(), 2u);
  EXPECT_EQ(report.rejected[0].name, "view4");
  EXPECT_NE(report.rejected[0].reason.find("47 corners"), std::string::npos);
  EXPECT_EQ(report.rejected[1].name, "view7");
  EXPECT_EQ(report.views.size(), 10u);
  EXPECT_LT(report.rms_px, 1e-6);
}

TEST(Calibration, RejectsASingleViewAndBoardsAllInTheSamePose) {
  const Camera truth = testing::distorted_test_camera();
  SyntheticSet set = make_views(truth, 1, 27, 0.0);
  EXPECT_THROW(calibrate(set.views, kBoard, options_with_guess({511.5, 511.5})), EstimationError);
  for (int i = 0; i < 5; ++i) set.views.push_back(set.views.front());
  try {
    calibrate(set.views, kBoard, options_with_guess({511.5, 511.5}));
    FAIL() << "no error for boards all in the same pose";
  } catch (const EstimationError& e) {
    EXPECT_NE(std::string(e.what()).find("same pose"), std::string::npos) << e.what();
  }
  // No principal point guess: a caller's mistake (the command line always gives one), not a failed
  // estimation (io/include/omni3d/io/error.h).
  EXPECT_THROW(calibrate(make_views(truth, 5, 28, 0).views, kBoard, CalibrationOptions{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace omni3d

namespace omni3d {
namespace {

// A wide-angle lens without a mirror like the real Fisheye1 set's (xi 1.29, strong barrel k1, on
// 1032 x 778 images), boards close and toward the edges: the undistorted initial model fits
// some views' linear poses at more than 15 px (the former fixed limit, which refused them); the
// limit relative to the views' own median keeps every view and the refinement recovers the lens.
TEST(Calibration, AWideAngleLensIsInitialisedFromEveryView) {
  Camera truth = Camera::ideal(1.29, 770.0, 769.0, 544.1, 378.3);
  truth.params()[Camera::kK1] = -0.264;
  truth.params()[Camera::kK2] = 0.022;
  std::mt19937 rng(26);
  std::vector<CalibrationView> views;
  while (views.size() < 12) {
    const Rigid3d pose = testing::random_board_pose(rng, kBoard, 0.1, 0.9, 0.2, 0.35, 0.7);
    CalibrationView view{"view" + std::to_string(views.size()), {}};
    if (!testing::project_board(truth, pose, kBoard, &view.corners_px)) continue;
    const bool inside =
        std::all_of(view.corners_px.begin(), view.corners_px.end(), [](const Eigen::Vector2d& p) {
          return p.x() >= 0 && p.y() >= 0 && p.x() <= 1031 && p.y() <= 777;
        });
    if (inside) views.push_back(view);
  }
  CalibrationOptions options;
  options.init.mirror_reflection = false;
  options.init.principal_point = Eigen::Vector2d(515.5, 388.5);
  options.select_radial_terms = false;
  // The worst view's linear pose under the initial model: beyond the former 15 px.
  std::vector<std::optional<Rigid3d>> poses;
  std::vector<RejectedView> over_median;
  InitialisationOptions strict = options.init;
  strict.max_view_rms_factor = 1.0;
  strict.min_view_rms_limit = 0.0;
  initialise_calibration(views, kBoard, strict, &poses, &over_median);
  double worst = 0.0;
  for (const RejectedView& r : over_median) {
    worst = std::max(worst, std::stod(r.reason.substr(r.reason.find("reprojects at ") + 14)));
  }
  const CalibrationReport report = calibrate(views, kBoard, options);
  std::printf(
      "[ figure ] wide-angle: worst initial view %.2f px, start rms %.2f px, final %.2e px, "
      "%zu views\n",
      worst, report.initial_rms_px, report.rms_px, report.views.size());
  EXPECT_GT(worst, 15.0) << "the start must be one the former limit refused";
  EXPECT_TRUE(report.rejected.empty()) << report.full();
  EXPECT_EQ(report.views.size(), views.size());
  EXPECT_LT(report.rms_px, 1e-3);
  EXPECT_NEAR(report.camera.xi(), truth.xi(), 1e-3);
}

// One view's corners moved by `shift_px` away from the image centre, by the sign of its square's
// colour: the bias that alternates with the corners' polarity, as a refinement biased near the
// rim moves them. (A shift of every corner alike, or of the half of the board nearer the rim only,
// is mostly absorbed by the view's pose: its rms stays within 1.6 x the others', which no limit of
// several times the median tells apart from real views.)
void shift_view(const BoardSpec& board, double shift_px, CalibrationView* view) {
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      Eigen::Vector2d& p = view->corners_px[board.index(r, c)];
      const double sign = (r + c) % 2 ? -1.0 : 1.0;
      p += sign * shift_px * (p - Eigen::Vector2d(511.5, 511.5)).normalized();
    }
  }
}

// Issue 26: one view's corners off by 0.1 px (the cornerSubPix grid near the rim) moved the
// parameters by about a standard deviation (the former limit, max(5 x median, 1 px), kept it).
// The view stands out of the others' residuals (5 x the median rms): it is named with its reason,
// kept out, and the parameters stay within a tenth of their spread without it.
TEST(Calibration, AViewShiftedByATenthOfAPixelIsKeptOutByName) {
  const Camera truth = distorted_without_k5();
  SyntheticSet set = make_views(truth, 12, 31, 0.015);
  std::vector<CalibrationView> without = set.views;
  without.erase(without.begin() + 5);
  const CalibrationReport reference = calibrate(without, kBoard, default_options());
  ASSERT_TRUE(reference.covariance_ok);
  ASSERT_TRUE(reference.rejected.empty());
  shift_view(kBoard, 0.1, &set.views[5]);
  const CalibrationReport report = calibrate(set.views, kBoard, default_options());
  ASSERT_EQ(report.rejected.size(), 1u) << report.full();
  EXPECT_EQ(report.rejected[0].name, "view5");
  EXPECT_NE(report.rejected[0].reason.find("outlier"), std::string::npos);
  EXPECT_NE(report.rejected[0].reason.find("refined again alone"), std::string::npos);
  EXPECT_NE(report.full().find("rejected view5: outlier"), std::string::npos);
  ASSERT_EQ(report.views.size(), 11u);
  for (int i = 0; i < Camera::N; ++i) {
    EXPECT_LE(std::abs(report.camera.params()[i] - reference.camera.params()[i]),
              0.1 * reference.std_dev[i])
        << Camera::names()[i];
  }
}

// The limit (3 x the median view rms, at least 0.02 px) keeps every view of a set whose corners
// have one noise level: exact corners, and Gaussian noise of 0.015 and 0.3 px per axis.
TEST(Calibration, ViewsOfOneNoiseLevelAreAllKept) {
  const Camera truth = testing::distorted_test_camera();
  for (const double noise_px : {0.0, 0.015, 0.3}) {
    for (unsigned seed : {32u, 33u}) {
      const SyntheticSet set = make_views(truth, 12, seed, noise_px);
      const CalibrationReport report = calibrate(set.views, kBoard, default_options());
      EXPECT_TRUE(report.rejected.empty()) << noise_px << " " << seed << "\n" << report.full();
      EXPECT_EQ(report.views.size(), 12u);
    }
  }
}

}  // namespace
}  // namespace omni3d
