#pragma once
// A generic RANSAC over an estimator contract, after COLMAP's src/colmap/optim/ransac.h.
//
// An Estimator provides:
//   using X_t = ...; using Y_t = ...; using M_t = ...;     // sample types and model type
//   static constexpr int kMinNumSamples = ...;
//   static std::vector<M_t> Estimate(const std::vector<X_t>& x, const std::vector<Y_t>& y);
//   static void Residuals(const std::vector<X_t>& x, const std::vector<Y_t>& y, const M_t& model,
//                         std::vector<double>* residuals);
// Estimate may return several models (or none for a degenerate sample). Residuals are compared
// with options.max_error directly (same unit as the estimator's residual).
//
//   RansacOptions options;  options.max_error = 1e-3;  options.random_seed = 42;
//   Ransac<EssentialEightPointEstimator> ransac(options);
//   RansacReport<Eigen::Matrix3d> report = ransac.Estimate(bearings_low, bearings_high);
//   if (report.success) { ... report.model, report.inlier_mask ... }
//
// Deterministic: the samples come from a std::mt19937_64 seeded with options.random_seed.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace omni3d {

struct RansacOptions {
  double max_error = 0.0;         // inlier threshold on the estimator's residual (must be > 0)
  double confidence = 0.999;      // probability of drawing one outlier-free sample, in (0, 1)
  int min_iterations = 0;         // run at least this many trials
  int max_iterations = 10000;     // and at most this many
  double min_inlier_ratio = 0.1;  // caps the trial count as if at least this ratio were inliers
  std::uint64_t random_seed = 0;  // seed of the sampler

  // Empty when usable, else what is wrong.
  std::string invalid_reason() const {
    if (!(max_error > 0.0)) return "max_error must be > 0";
    if (!(confidence > 0.0 && confidence < 1.0)) return "confidence must be in (0, 1)";
    if (min_iterations < 0 || max_iterations < 1 || min_iterations > max_iterations) {
      return "need 0 <= min_iterations <= max_iterations, max_iterations >= 1";
    }
    if (!(min_inlier_ratio > 0.0 && min_inlier_ratio <= 1.0)) {
      return "min_inlier_ratio must be in (0, 1]";
    }
    return "";
  }
};

template <typename Model>
struct RansacReport {
  bool success = false;
  int num_trials = 0;             // samples drawn
  int num_inliers = 0;            // support of the best model
  double residual_sum = 0.0;      // sum of the inliers' residuals (the tie break)
  Model model{};                  // best model (valid when success)
  std::vector<char> inlier_mask;  // one entry per sample pair

  std::string brief() const {
    std::ostringstream s;
    s << "RANSAC " << (success ? "succeeded" : "failed") << ": " << num_inliers << "/"
      << inlier_mask.size() << " inliers after " << num_trials << " trials";
    return s.str();
  }
};

// Number of trials after which an outlier-free sample has been drawn with probability
// `confidence`, for an inlier ratio and a sample size.
inline int ransac_required_trials(double inlier_ratio, int sample_size, double confidence) {
  const double all_inliers = std::pow(inlier_ratio, sample_size);
  if (all_inliers >= 1.0) return 1;
  if (all_inliers <= 0.0) return std::numeric_limits<int>::max();
  const double trials = std::log(1.0 - confidence) / std::log(1.0 - all_inliers);
  return trials > 1e9 ? std::numeric_limits<int>::max() : static_cast<int>(std::ceil(trials));
}

template <typename Estimator>
class Ransac {
 public:
  using X_t = typename Estimator::X_t;
  using Y_t = typename Estimator::Y_t;
  using M_t = typename Estimator::M_t;

  explicit Ransac(RansacOptions options) : options_(options) {}

  // Throws std::invalid_argument for bad options or x.size() != y.size(). Returns success =
  // false when there are fewer samples than kMinNumSamples or no sample gave a model.
  RansacReport<M_t> Estimate(const std::vector<X_t>& x, const std::vector<Y_t>& y) const;

 private:
  struct Support {
    int num_inliers = 0;
    double residual_sum = std::numeric_limits<double>::infinity();
    bool better_than(const Support& other) const {
      return num_inliers > other.num_inliers ||
             (num_inliers == other.num_inliers && residual_sum < other.residual_sum);
    }
  };
  Support evaluate(const std::vector<double>& residuals) const {
    Support s;
    s.residual_sum = 0.0;
    for (double r : residuals) {
      if (r <= options_.max_error) {
        ++s.num_inliers;
        s.residual_sum += r;
      }
    }
    return s;
  }

  RansacOptions options_;
};

template <typename Estimator>
RansacReport<typename Estimator::M_t> Ransac<Estimator>::Estimate(const std::vector<X_t>& x,
                                                                  const std::vector<Y_t>& y) const {
  if (const std::string why = options_.invalid_reason(); !why.empty()) {
    throw std::invalid_argument("RansacOptions: " + why);
  }
  if (x.size() != y.size()) throw std::invalid_argument("Ransac: x and y differ in size");
  RansacReport<M_t> report;
  const int n = static_cast<int>(x.size());
  const int k = Estimator::kMinNumSamples;
  report.inlier_mask.assign(n, 0);
  if (n < k) return report;

  std::mt19937_64 rng(options_.random_seed);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::vector<X_t> x_sample(k);
  std::vector<Y_t> y_sample(k);
  std::vector<double> residuals;
  Support best;
  int max_trials =
      std::min(options_.max_iterations,
               ransac_required_trials(options_.min_inlier_ratio, k, options_.confidence));
  max_trials = std::max(max_trials, options_.min_iterations);
  for (int trial = 0; trial < max_trials; ++trial) {
    report.num_trials = trial + 1;
    // Partial Fisher-Yates: the first k entries of `order` become a uniform sample.
    for (int i = 0; i < k; ++i) {
      std::uniform_int_distribution<int> pick(i, n - 1);
      std::swap(order[i], order[pick(rng)]);
      x_sample[i] = x[order[i]];
      y_sample[i] = y[order[i]];
    }
    for (const M_t& model : Estimator::Estimate(x_sample, y_sample)) {
      Estimator::Residuals(x, y, model, &residuals);
      const Support support = evaluate(residuals);
      if (!support.better_than(best)) continue;
      best = support;
      report.model = model;
      report.success = true;
      const double ratio = static_cast<double>(best.num_inliers) / n;
      const int needed = ransac_required_trials(std::max(ratio, options_.min_inlier_ratio), k,
                                                options_.confidence);
      max_trials = std::max(options_.min_iterations, std::min(options_.max_iterations, needed));
    }
  }
  if (!report.success || best.num_inliers < k) {
    report.success = false;
    return report;
  }
  report.num_inliers = best.num_inliers;
  report.residual_sum = best.residual_sum;
  Estimator::Residuals(x, y, report.model, &residuals);
  for (int i = 0; i < n; ++i) report.inlier_mask[i] = residuals[i] <= options_.max_error;
  return report;
}

}  // namespace omni3d
