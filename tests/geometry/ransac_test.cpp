#include "omni3d/geometry/ransac.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>

namespace omni3d {
namespace {

// A toy estimator: a 2D line through the origin y = m x, from one sample.
struct SlopeEstimator {
  using X_t = double;
  using Y_t = double;
  using M_t = double;
  static constexpr int kMinNumSamples = 1;
  static std::vector<double> Estimate(const std::vector<double>& x, const std::vector<double>& y) {
    if (std::abs(x[0]) < 1e-12) return {};
    return {y[0] / x[0]};
  }
  static void Residuals(const std::vector<double>& x, const std::vector<double>& y, double m,
                        std::vector<double>* residuals) {
    residuals->resize(x.size());
    for (size_t i = 0; i < x.size(); ++i) (*residuals)[i] = std::abs(y[i] - m * x[i]);
  }
};

struct SlopeData {
  std::vector<double> x, y;
  std::vector<char> is_inlier;
};

SlopeData make_slope_data(int n, double outlier_ratio, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-10.0, 10.0), coin(0.0, 1.0);
  SlopeData d;
  for (int i = 0; i < n; ++i) {
    const double x = uniform(rng);
    const bool inlier = coin(rng) >= outlier_ratio;
    d.x.push_back(x);
    d.y.push_back(inlier ? 2.5 * x : uniform(rng) * 3.0);
    d.is_inlier.push_back(inlier);
  }
  return d;
}

TEST(Ransac, FindsModelAmongOutliersAndReportsInliers) {
  const SlopeData d = make_slope_data(300, 0.6, 3);
  RansacOptions options;
  options.max_error = 1e-6;
  options.random_seed = 11;
  const RansacReport<double> report = Ransac<SlopeEstimator>(options).Estimate(d.x, d.y);
  ASSERT_TRUE(report.success) << report.brief();
  EXPECT_NEAR(report.model, 2.5, 1e-12);
  int agree = 0;
  for (size_t i = 0; i < d.x.size(); ++i) agree += report.inlier_mask[i] == d.is_inlier[i];
  EXPECT_EQ(agree, 300);
  EXPECT_LT(report.num_trials, 100);  // adaptive stopping after a good model
}

TEST(Ransac, SameSeedSameResultDifferentSeedStillCorrect) {
  const SlopeData d = make_slope_data(200, 0.5, 5);
  RansacOptions options;
  options.max_error = 1e-6;
  options.random_seed = 1;
  const auto a = Ransac<SlopeEstimator>(options).Estimate(d.x, d.y);
  const auto b = Ransac<SlopeEstimator>(options).Estimate(d.x, d.y);
  EXPECT_EQ(a.num_trials, b.num_trials);
  EXPECT_EQ(a.model, b.model);
  EXPECT_EQ(a.inlier_mask, b.inlier_mask);
  options.random_seed = 2;
  const auto c = Ransac<SlopeEstimator>(options).Estimate(d.x, d.y);
  EXPECT_NEAR(c.model, 2.5, 1e-12);
}

TEST(Ransac, TooFewSamplesOrNoModelFailsCleanly) {
  RansacOptions options;
  options.max_error = 1e-6;
  const auto empty = Ransac<SlopeEstimator>(options).Estimate({}, {});
  EXPECT_FALSE(empty.success);
  const auto zeros = Ransac<SlopeEstimator>(options).Estimate({0.0, 0.0}, {1.0, 2.0});
  EXPECT_FALSE(zeros.success);
  options.max_error = 0.0;
  EXPECT_THROW(Ransac<SlopeEstimator>(options).Estimate({1.0}, {1.0}), std::invalid_argument);
}

TEST(Ransac, RequiredTrialsFormula) {
  // log(1 - 0.99) / log(1 - 0.5^8) = 1176.6
  EXPECT_EQ(ransac_required_trials(0.5, 8, 0.99), 1177);
  EXPECT_EQ(ransac_required_trials(1.0, 8, 0.99), 1);
}

}  // namespace
}  // namespace omni3d
