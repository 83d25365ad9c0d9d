#include "omni3d/geometry/essential.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "omni3d/geometry/triangulation.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

constexpr double kRankTolerance = 1e-8;  // relative singular value below which rank drops

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;  // eq 12
  return s;
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

Eigen::Matrix3d second_moment(const Bearings& bearings) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& b : bearings) m += b * b.transpose();
  return m / static_cast<double>(bearings.size());
}

// Conditioning of a bearing set: T = M^(-1/2) makes its second-moment matrix the identity, so
// that every column of A weighs alike (the spherical analogue of Hartley's normalisation).
Eigen::Matrix3d conditioning(const Bearings& bearings) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(second_moment(bearings));
  const Eigen::Vector3d values = eig.eigenvalues().cwiseMax(1e-12 * eig.eigenvalues().maxCoeff());
  return eig.eigenvectors() * values.cwiseSqrt().cwiseInverse().asDiagonal() *
         eig.eigenvectors().transpose();
}

void check_sizes(const Bearings& low, const Bearings& high, const char* who) {
  if (low.size() != high.size()) {
    throw std::invalid_argument(std::string(who) + ": low and high bearings differ in number");
  }
  if (low.size() < 8) {
    throw EstimationError(std::string(who) + ": need at least 8 bearing pairs, got " +
                          std::to_string(low.size()));
  }
}

// Reasons for which no essential matrix exists, diagnosed before RANSAC so that the error says
// which one it is.
void check_not_degenerate(const Bearings& low, const Bearings& high, double max_error_rad) {
  // Zero baseline: one rotation maps every bearing (Kabsch on the sphere).
  Eigen::Matrix3d correlation = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < low.size(); ++i) correlation += high[i] * low[i].transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(correlation, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant();
  const Eigen::Matrix3d rotation = svd.matrixU() * fix * svd.matrixV().transpose();
  double worst = 0.0;
  for (size_t i = 0; i < low.size(); ++i) {
    worst = std::max(worst, angle_between(rotation * low[i], high[i]));
  }
  if (worst <= max_error_rad) {
    throw EstimationError(
        "relative pose: zero baseline: a pure rotation explains every bearing pair, so the "
        "translation (and E) is undetermined");
  }
  // Every point in one plane through a centre (e.g. coplanar with the baseline): the bearings
  // span a great circle only.
  for (const Bearings* set : {&low, &high}) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(second_moment(*set));
    if (eig.eigenvalues()[0] <= kRankTolerance * eig.eigenvalues()[2]) {
      throw EstimationError(
          std::string("relative pose: every point lies in one plane through the ") +
          (set == &low ? "low" : "high") +
          " sensor's centre (coplanar with the baseline?): the epipolar "
          "geometry is undetermined");
    }
  }
}

}  // namespace

Eigen::Matrix3d enforce_essential_constraints(const Eigen::Matrix3d& e) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(e, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d& s = svd.singularValues();
  const double mean = 0.5 * (s[0] + s[1]);  // eq 15: D^ = diag((a+b)/2, (a+b)/2, 0)
  return svd.matrixU() * Eigen::Vector3d(mean, mean, 0.0).asDiagonal() * svd.matrixV().transpose();
}

Eigen::Matrix3d essential_eight_point(const Bearings& low, const Bearings& high) {
  check_sizes(low, high, "eight-point");
  const Eigen::Matrix3d t_low = conditioning(low), t_high = conditioning(high);
  const int n = static_cast<int>(low.size());
  Eigen::Matrix<double, Eigen::Dynamic, 9> a(n, 9);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x1 = t_low * low[i], x2 = t_high * high[i];
    // Eq 13: x2_r x1_c e_rc, e in row-major order (eq 14's vector e).
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) a(i, 3 * r + c) = x2[r] * x1[c];
    }
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  if (!(s[7] > kRankTolerance * s[0])) {
    throw EstimationError(
        "eight-point: degenerate bearing pairs (the system Ae = 0 of eq 14 has a null space of "
        "dimension > 1: a zero baseline, points coplanar with the baseline, or a planar scene)");
  }
  const Eigen::Matrix<double, 9, 1> e = svd.matrixV().col(8);
  Eigen::Matrix3d conditioned;
  conditioned << e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8];
  const Eigen::Matrix3d essential =
      enforce_essential_constraints(t_high.transpose() * conditioned * t_low);
  return essential / essential.norm() * std::sqrt(2.0);  // singular values (1, 1, 0)
}

double epipolar_angular_error(const Eigen::Matrix3d& e, const Eigen::Vector3d& bearing_low,
                              const Eigen::Vector3d& bearing_high) {
  const Eigen::Vector3d normal = e * bearing_low;  // N2 = E X_S1
  const double scale = normal.norm() * bearing_high.norm();
  if (!(scale > 1e-300)) return 0.5 * M_PI;
  return std::asin(std::min(1.0, std::abs(bearing_high.dot(normal)) / scale));  // eq 16
}

Eigen::Matrix3d essential_from_pose(const Rigid3d& high_from_low) {
  const double baseline = high_from_low.translation.norm();
  if (!(baseline > 1e-12)) {
    throw EstimationError("essential matrix: zero baseline, there is no epipolar geometry");
  }
  return skew(high_from_low.translation / baseline) * high_from_low.rotation.toRotationMatrix();
}

std::array<Rigid3d, 4> decompose_essential(const Eigen::Matrix3d& e) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(e, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU(), v = svd.matrixV();
  // With det U = det V = +1 the rotations of eq 17 with +u3 are the ones with det = +1.
  if (u.determinant() < 0) u = -u;
  if (v.determinant() < 0) v = -v;
  Eigen::Matrix3d w;
  w << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const Eigen::Matrix3d r_a = u * w * v.transpose();              // eq 17's R3 = (u2, -u1, u3) V^T
  const Eigen::Matrix3d r_b = u * w.transpose() * v.transpose();  // eq 17's R1 = (-u2, u1, u3) V^T
  const Eigen::Vector3d t = u.col(2);  // left null vector of E = [t]x R (see the header)
  return {Rigid3d(r_a, t), Rigid3d(r_a, -t), Rigid3d(r_b, t), Rigid3d(r_b, -t)};
}

PoseChoice choose_pose(const Eigen::Matrix3d& e, const Bearings& low, const Bearings& high) {
  if (low.size() != high.size()) {
    throw std::invalid_argument("choose_pose: low and high bearings differ in number");
  }
  PoseChoice choice;
  choice.candidates = decompose_essential(e);
  for (int k = 0; k < 4; ++k) {
    double sum = 0.0;
    int used = 0;
    for (size_t i = 0; i < low.size(); ++i) {
      const Triangulation t = triangulate_midpoint(choice.candidates[k], low[i], high[i]);
      if (!t.valid) continue;
      sum += t.angular_error_a + t.angular_error_b;
      ++used;
    }
    if (used == 0) {
      throw EstimationError("pose choice (Fig 9): no bearing pair can be triangulated");
    }
    choice.mean_error_rad[k] = sum / (2.0 * used);
    if (choice.chosen < 0 || choice.mean_error_rad[k] < choice.mean_error_rad[choice.chosen]) {
      choice.chosen = k;
    }
  }
  return choice;
}

std::vector<Eigen::Matrix3d> EssentialEightPointEstimator::Estimate(const Bearings& low,
                                                                    const Bearings& high) {
  try {
    return {essential_eight_point(low, high)};
  } catch (const EstimationError&) {
    return {};
  }
}

void EssentialEightPointEstimator::Residuals(const Bearings& low, const Bearings& high,
                                             const Eigen::Matrix3d& e,
                                             std::vector<double>* residuals) {
  residuals->resize(low.size());
  for (size_t i = 0; i < low.size(); ++i) {
    (*residuals)[i] = epipolar_angular_error(e, low[i], high[i]);
  }
}

std::string RelativePoseOptions::invalid_reason() const {
  if (!(max_error_rad > 0.0 && max_error_rad < 0.5 * M_PI)) {
    return "max_error_rad must be in (0, pi/2)";
  }
  RansacOptions ransac;
  ransac.max_error = max_error_rad;
  ransac.confidence = confidence;
  ransac.max_iterations = max_iterations;
  return ransac.invalid_reason();
}

std::string RelativePoseReport::brief() const {
  std::ostringstream s;
  s << ransac.brief() << "; inlier rms " << inlier_rms_error_rad << " rad; Fig 9 errors (rad):";
  for (int k = 0; k < 4; ++k) {
    s << (k == choice.chosen ? " [" : " ") << choice.mean_error_rad[k]
      << (k == choice.chosen ? "]" : "");
  }
  return s.str();
}

RelativePoseReport estimate_relative_pose(const Bearings& low, const Bearings& high,
                                          const RelativePoseOptions& options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) {
    throw std::invalid_argument("RelativePoseOptions: " + why);
  }
  check_sizes(low, high, "relative pose");
  check_not_degenerate(low, high, options.max_error_rad);

  RansacOptions ransac_options;
  ransac_options.max_error = options.max_error_rad;
  ransac_options.confidence = options.confidence;
  ransac_options.max_iterations = options.max_iterations;
  ransac_options.random_seed = options.random_seed;
  RelativePoseReport report;
  report.ransac = Ransac<EssentialEightPointEstimator>(ransac_options).Estimate(low, high);
  if (!report.ransac.success) {
    throw EstimationError(
        "relative pose: RANSAC found no essential matrix with 8 inliers or more (" +
        report.ransac.brief() + ")");
  }
  Bearings inlier_low, inlier_high;
  for (size_t i = 0; i < low.size(); ++i) {
    if (!report.ransac.inlier_mask[i]) continue;
    inlier_low.push_back(low[i]);
    inlier_high.push_back(high[i]);
  }
  report.essential = report.ransac.model;
  if (options.refit_on_inliers) {
    try {
      report.essential = essential_eight_point(inlier_low, inlier_high);
    } catch (const EstimationError&) {
      // Keep the RANSAC model: the inliers alone are degenerate for the linear refit.
    }
  }
  double sum_squares = 0.0;
  for (size_t i = 0; i < inlier_low.size(); ++i) {
    const double err = epipolar_angular_error(report.essential, inlier_low[i], inlier_high[i]);
    sum_squares += err * err;
  }
  report.inlier_rms_error_rad = std::sqrt(sum_squares / inlier_low.size());
  report.choice = choose_pose(report.essential, inlier_low, inlier_high);
  report.high_from_low = report.choice.candidates[report.choice.chosen];
  return report;
}

}  // namespace omni3d
