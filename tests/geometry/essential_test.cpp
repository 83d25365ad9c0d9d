#include "omni3d/geometry/essential.h"

#include <gtest/gtest.h>

#include "omni3d/io/error.h"
#include "synthetic_bearings.h"

namespace omni3d {
namespace {

using testing::make_pairs;
using testing::perturb;
using testing::random_pose;
using testing::random_unit;

double essential_distance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return std::min((a - b).norm(), (a + b).norm());  // E is defined up to sign
}

double translation_direction_error(const Rigid3d& estimate, const Rigid3d& truth) {
  const Eigen::Vector3d a = estimate.translation.normalized(), b = truth.translation.normalized();
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

TEST(EightPoint, ExactOnNoiseFreeBearingsAllAroundTheSphere) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const Rigid3d truth = random_pose(rng, M_PI, 0.1 + trial * 0.05);
    const auto pairs = make_pairs(rng, truth, 8 + trial * 5);
    const Eigen::Matrix3d e = essential_eight_point(pairs.low, pairs.high);
    EXPECT_LT(essential_distance(e, essential_from_pose(truth)), 1e-9) << "trial " << trial;
    for (size_t i = 0; i < pairs.low.size(); ++i) {
      EXPECT_LT(epipolar_angular_error(e, pairs.low[i], pairs.high[i]), 1e-10);
    }
  }
}

TEST(EightPoint, ExactInANarrowFieldOfViewThanksToConditioning) {
  std::mt19937_64 rng(2);
  const Rigid3d truth = random_pose(rng, 0.2, 0.2);
  const auto pairs = make_pairs(rng, truth, 50, /*cone_half_angle=*/0.15, 5.0, 20.0);
  const Eigen::Matrix3d e = essential_eight_point(pairs.low, pairs.high);
  EXPECT_LT(essential_distance(e, essential_from_pose(truth)), 1e-7);
}

TEST(EssentialConstraints, Equation15GivesTwoEqualSingularValuesAndAZero) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = normal(rng);
    const Eigen::Matrix3d e = enforce_essential_constraints(m);
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(e);
    EXPECT_NEAR(svd.singularValues()[0], svd.singularValues()[1], 1e-12);
    EXPECT_NEAR(svd.singularValues()[2], 0.0, 1e-12);
    // It is the closest one: no nearby essential matrix is closer to m.
    for (int k = 0; k < 20; ++k) {
      Eigen::Matrix3d delta;
      for (int i = 0; i < 9; ++i) delta(i / 3, i % 3) = 1e-3 * normal(rng);
      EXPECT_LE((m - e).norm(), (m - enforce_essential_constraints(e + delta)).norm() + 1e-12);
    }
  }
}

TEST(EpipolarAngularError, IsTheAngleToTheEpipolarPlane) {
  std::mt19937_64 rng(4);
  const Rigid3d truth = random_pose(rng, 1.0, 0.3);
  const Eigen::Matrix3d e = essential_from_pose(truth);
  const auto pairs = make_pairs(rng, truth, 30);
  for (size_t i = 0; i < pairs.low.size(); ++i) {
    const Eigen::Vector3d normal = (e * pairs.low[i]).normalized();
    const double angle = 0.01 * static_cast<double>(i + 1);
    const Eigen::Vector3d tilted = std::cos(angle) * pairs.high[i] + std::sin(angle) * normal;
    EXPECT_NEAR(epipolar_angular_error(e, pairs.low[i], tilted), angle, 1e-12);
  }
}

TEST(Decomposition, FourCandidatesAllReproduceE) {
  std::mt19937_64 rng(5);
  const Rigid3d truth = random_pose(rng, M_PI, 1.0);
  const Eigen::Matrix3d e = essential_from_pose(truth);
  for (const Rigid3d& c : decompose_essential(e)) {
    EXPECT_NEAR(c.rotation.toRotationMatrix().determinant(), 1.0, 1e-12);
    EXPECT_NEAR(c.translation.norm(), 1.0, 1e-12);
    EXPECT_LT(essential_distance(essential_from_pose(c), e), 1e-12);
  }
}

TEST(Decomposition, Figure9ChoosesTheTruthInRandomConfigurations) {
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 200; ++trial) {
    const Rigid3d truth = random_pose(rng, M_PI, 0.05 + 0.01 * (trial % 50));
    // Half the trials all around the sphere (no "in front"), half in a cone like a pinhole.
    const double cone = trial % 2 == 0 ? M_PI : 0.6;
    const auto pairs = make_pairs(rng, truth, 20, cone, 0.5, 8.0);
    const PoseChoice choice = choose_pose(essential_from_pose(truth), pairs.low, pairs.high);
    const Rigid3d& chosen = choice.candidates[choice.chosen];
    EXPECT_LT(rotation_angle_between(chosen, truth), 1e-9) << "trial " << trial;
    EXPECT_LT(translation_direction_error(chosen, truth), 1e-9) << "trial " << trial;
    for (int k = 0; k < 4; ++k) {
      if (k != choice.chosen) {
        EXPECT_GT(choice.mean_error_rad[k], 0.1);  // aberrant (Fig 9)
      }
    }
    EXPECT_LT(choice.mean_error_rad[choice.chosen], 1e-9);
  }
}

TEST(RelativePose, RansacFindsTheTruthWithFortyPercentOutliers) {
  std::mt19937_64 rng(7);
  const Rigid3d truth = random_pose(rng, 0.5, 0.2);
  auto pairs = make_pairs(rng, truth, 300);
  std::vector<char> is_outlier(pairs.low.size(), 0);
  for (size_t i = 0; i < pairs.low.size(); i += 5) {
    for (size_t j = i; j < i + 2; ++j) {  // 2 of every 5
      pairs.high[j] = random_unit(rng);
      is_outlier[j] = 1;
    }
  }
  RelativePoseOptions options;
  options.max_error_rad = 1e-4;
  options.random_seed = 99;
  const RelativePoseReport report = estimate_relative_pose(pairs.low, pairs.high, options);
  EXPECT_LT(rotation_angle_between(report.high_from_low, truth), 1e-9) << report.brief();
  EXPECT_LT(translation_direction_error(report.high_from_low, truth), 1e-9);
  int missed_inliers = 0, accepted_outliers = 0;
  for (size_t i = 0; i < is_outlier.size(); ++i) {
    missed_inliers += !is_outlier[i] && !report.ransac.inlier_mask[i];
    accepted_outliers += is_outlier[i] && report.ransac.inlier_mask[i];
  }
  EXPECT_EQ(missed_inliers, 0);
  EXPECT_LE(accepted_outliers, 2);  // a random bearing lands within 1e-4 rad of its plane rarely
}

TEST(RelativePose, NoisyBearingsMeetATolerance) {
  std::mt19937_64 rng(8);
  const Rigid3d truth = random_pose(rng, 0.5, 0.3);
  auto pairs = make_pairs(rng, truth, 400, M_PI, 1.0, 5.0);
  const double sigma = 1e-3;  // about 1 px for a 1000 px wide omnidirectional image
  for (auto& b : pairs.low) b = perturb(rng, b, sigma);
  for (auto& b : pairs.high) b = perturb(rng, b, sigma);
  RelativePoseOptions options;
  options.max_error_rad = 4.0 * sigma;
  const RelativePoseReport report = estimate_relative_pose(pairs.low, pairs.high, options);
  EXPECT_LT(rotation_angle_between(report.high_from_low, truth), 2e-3) << report.brief();
  EXPECT_LT(translation_direction_error(report.high_from_low, truth), 2e-2);
  EXPECT_GT(report.ransac.num_inliers, 380);
}

TEST(RelativePose, SameSeedSameBytes) {
  std::mt19937_64 rng(9);
  const Rigid3d truth = random_pose(rng, 0.5, 0.2);
  auto pairs = make_pairs(rng, truth, 100);
  for (size_t i = 0; i < 30; ++i) pairs.high[i] = random_unit(rng);
  RelativePoseOptions options;
  options.random_seed = 5;
  const auto a = estimate_relative_pose(pairs.low, pairs.high, options);
  const auto b = estimate_relative_pose(pairs.low, pairs.high, options);
  EXPECT_EQ(a.essential, b.essential);
  EXPECT_EQ(a.ransac.num_trials, b.ransac.num_trials);
}

TEST(Degenerate, FewerThanEightPairs) {
  std::mt19937_64 rng(10);
  const Rigid3d truth = random_pose(rng, 0.5, 0.2);
  const auto pairs = make_pairs(rng, truth, 7);
  EXPECT_THROW(essential_eight_point(pairs.low, pairs.high), EstimationError);
  try {
    estimate_relative_pose(pairs.low, pairs.high, RelativePoseOptions{});
    FAIL() << "no error";
  } catch (const EstimationError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 8"), std::string::npos) << e.what();
  }
}

TEST(Degenerate, EveryPointCoplanarWithTheBaseline) {
  std::mt19937_64 rng(11);
  const Rigid3d truth = random_pose(rng, 0.5, 0.2);
  const Eigen::Vector3d centre_high_in_low = -(truth.rotation.conjugate() * truth.translation);
  const Eigen::Vector3d normal = centre_high_in_low.cross(random_unit(rng)).normalized();
  Bearings low, high;
  std::uniform_real_distribution<double> coord(-5.0, 5.0);
  for (int i = 0; i < 40; ++i) {
    Eigen::Vector3d p(coord(rng), coord(rng), coord(rng));
    p -= p.dot(normal) * normal;  // into the plane through both centres
    low.push_back(p.normalized());
    high.push_back((truth * p).normalized());
  }
  EXPECT_THROW(essential_eight_point(low, high), EstimationError);
  try {
    estimate_relative_pose(low, high, RelativePoseOptions{});
    FAIL() << "no error";
  } catch (const EstimationError& e) {
    EXPECT_NE(std::string(e.what()).find("coplanar with the baseline"), std::string::npos)
        << e.what();
  }
}

TEST(Degenerate, ZeroBaseline) {
  std::mt19937_64 rng(12);
  const Rigid3d rotation_only(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, random_unit(rng))),
                              Eigen::Vector3d::Zero());
  const auto pairs = make_pairs(rng, rotation_only, 50);
  EXPECT_THROW(essential_eight_point(pairs.low, pairs.high), EstimationError);
  EXPECT_THROW(essential_from_pose(rotation_only), EstimationError);
  try {
    estimate_relative_pose(pairs.low, pairs.high, RelativePoseOptions{});
    FAIL() << "no error";
  } catch (const EstimationError& e) {
    EXPECT_NE(std::string(e.what()).find("zero baseline"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace omni3d
