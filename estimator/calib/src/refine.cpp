// Eq 7 in Ceres: intrinsics + every board pose, Levenberg-Marquardt, covariance.
#include <ceres/ceres.h>
#include <ceres/product_manifold.h>

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "intrinsics_covariance.h"
#include "omni3d/board/board_pose.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/costs/reprojection_cost.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;
// A board pose [qx qy qz qw tx ty tz], tangent (rotation 3, translation 3).
using Pose = Eigen::Matrix<double, 7, 1>;
using PoseManifold =
    ceres::ProductManifold<ceres::EigenQuaternionManifold, ceres::EuclideanManifold<3>>;

Rigid3d pose_of(const Pose& pose) {
  return Rigid3d(Eigen::Quaterniond(pose[3], pose[0], pose[1], pose[2]), pose.tail<3>());
}

std::vector<int> fixed_indices(const std::array<bool, 11>& fixed) {
  std::vector<int> indices;
  for (int i = 0; i < Camera::N; ++i) {
    if (fixed[i]) indices.push_back(i);
  }
  return indices;
}

// Correlation of the free intrinsics from their covariance; a warning per pair above
// kCorrelationWarning (the data hardly tell them apart: their errors trade along a valley).
void set_correlations(const Eigen::Matrix<double, 11, 11, Eigen::RowMajor>& cov,
                      const std::array<bool, 11>& fixed, CalibrationReport* report) {
  report->correlation.setConstant(std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < Camera::N; ++i) {
    for (int j = 0; j < Camera::N; ++j) {
      if (fixed[i] || fixed[j] || !(cov(i, i) > 0) || !(cov(j, j) > 0)) continue;
      report->correlation(i, j) = cov(i, j) / std::sqrt(cov(i, i) * cov(j, j));
    }
  }
  for (int i = 0; i < Camera::N; ++i) {
    for (int j = i + 1; j < Camera::N; ++j) {
      const double c = report->correlation(i, j);
      if (!(std::abs(c) > kCorrelationWarning)) continue;
      std::ostringstream text;
      text << Camera::names()[i] << " and " << Camera::names()[j] << " correlate "
           << std::setprecision(4) << c << " (the data hardly tell them apart)";
      report->correlation_warnings.push_back(text.str());
    }
  }
}

// The normal matrix J^T J of the free intrinsics with the poses eliminated (its Schur
// complement), whose inverse is their covariance for unit-variance residuals. J is Ceres' own
// (loss and manifolds applied) at the solution, its columns the intrinsics' free parameters
// then 6 per view; each row (one residual) touches the intrinsics and one view.
Eigen::MatrixXd reduced_normal_matrix(const ceres::CRSMatrix& jacobian, int free_intrinsics,
                                      int views, bool* poses_determined) {
  const int f = free_intrinsics;
  Eigen::MatrixXd reduced = Eigen::MatrixXd::Zero(f, f);
  std::vector<Eigen::MatrixXd> intrinsics_pose(views, Eigen::MatrixXd::Zero(f, 6));
  std::vector<Eigen::Matrix<double, 6, 6>> pose_pose(views, Eigen::Matrix<double, 6, 6>::Zero());
  Eigen::VectorXd a(f);
  Eigen::Matrix<double, 6, 1> p;
  for (int row = 0; row < jacobian.num_rows; ++row) {
    a.setZero();
    p.setZero();
    int view = -1;
    for (int k = jacobian.rows[row]; k < jacobian.rows[row + 1]; ++k) {
      const int col = jacobian.cols[k];
      if (col < f) {
        a[col] = jacobian.values[k];
        continue;
      }
      view = (col - f) / 6;
      p[(col - f) % 6] = jacobian.values[k];
    }
    reduced.noalias() += a * a.transpose();
    if (view < 0) continue;
    intrinsics_pose[view].noalias() += a * p.transpose();
    pose_pose[view].noalias() += p * p.transpose();
  }
  *poses_determined = true;
  for (int v = 0; v < views; ++v) {
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> pose(pose_pose[v]);
    if (pose.info() != Eigen::Success || !pose.isPositive() ||
        !(pose.vectorD().minCoeff() > 1e-12 * pose.vectorD().maxCoeff())) {
      *poses_determined = false;
      continue;
    }
    reduced.noalias() -= intrinsics_pose[v] * pose.solve(intrinsics_pose[v].transpose());
  }
  return reduced;
}

}  // namespace

bool free_intrinsics_covariance(ceres::Problem* problem, double* intrinsics,
                                std::vector<Pose>& poses, int free_intrinsics,
                                Eigen::MatrixXd* covariance) {
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.parameter_blocks.push_back(intrinsics);
  for (Pose& pose : poses) evaluate.parameter_blocks.push_back(pose.data());
  evaluate.apply_loss_function = true;
  ceres::CRSMatrix jacobian;
  if (!problem->Evaluate(evaluate, nullptr, nullptr, nullptr, &jacobian)) return false;
  bool poses_determined = false;
  const Eigen::MatrixXd reduced = reduced_normal_matrix(
      jacobian, free_intrinsics, static_cast<int>(poses.size()), &poses_determined);
  if (!poses_determined || !(reduced.diagonal().minCoeff() > 0)) return false;
  const Eigen::VectorXd scale = reduced.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scale.asDiagonal() * reduced *
                                                             scale.asDiagonal());
  const Eigen::VectorXd& values = eigen.eigenvalues();  // ascending
  if (eigen.info() != Eigen::Success || !(values[0] > 1e-14 * values[values.size() - 1])) {
    return false;
  }
  *covariance = scale.asDiagonal() * eigen.eigenvectors() * values.cwiseInverse().asDiagonal() *
                eigen.eigenvectors().transpose() * scale.asDiagonal();
  return true;
}

ceres::Solver::Options calibration_solver_options(const CalibrationOptions& options) {
  return solver_options({.linear_solver = ceres::DENSE_SCHUR,  // poses eliminated, intrinsics kept
                         .max_iterations = options.max_iterations,
                         .function_tolerance = options.function_tolerance,
                         .gradient_tolerance = 1e-16,
                         .parameter_tolerance = options.parameter_tolerance,
                         .threads = options.threads});
}

namespace {

// Standard deviations of the intrinsics: the covariance above scaled by the residual variance
// estimate  sum r^2 / (residuals - free parameters).
void compute_std_dev(ceres::Problem* problem, double* intrinsics, std::vector<Pose>& poses,
                     const CalibrationOptions& options, CalibrationReport* report) {
  const std::vector<int> held = fixed_indices(options.fixed);
  const int free_intrinsics = Camera::N - static_cast<int>(held.size());
  report->std_dev.fill(0.0);
  report->covariance_ok = true;
  report->covariance_message.clear();
  report->correlation_warnings.clear();
  if (free_intrinsics == 0) return;
  Eigen::MatrixXd free_covariance;
  if (!free_intrinsics_covariance(problem, intrinsics, poses, free_intrinsics, &free_covariance)) {
    report->std_dev.fill(std::numeric_limits<double>::quiet_NaN());
    report->covariance_ok = false;
    report->covariance_message = "the Jacobian is rank-deficient (parameters not observable)";
    return;
  }
  std::vector<int> free;
  for (int i = 0; i < Camera::N; ++i) {
    if (!options.fixed[i]) free.push_back(i);
  }
  Eigen::Matrix<double, 11, 11, Eigen::RowMajor> cov = Eigen::Matrix<double, 11, 11>::Zero();
  for (int i = 0; i < free_intrinsics; ++i) {
    for (int j = 0; j < free_intrinsics; ++j) cov(free[i], free[j]) = free_covariance(i, j);
  }
  double cost = 0.0;
  problem->Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  const int residuals = problem->NumResiduals();
  const int free_parameters = free_intrinsics + 6 * static_cast<int>(poses.size());
  const double variance = residuals > free_parameters ? 2.0 * cost / (residuals - free_parameters)
                                                      : std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < Camera::N; ++i) {
    report->std_dev[i] = options.fixed[i] ? 0.0 : std::sqrt(std::max(0.0, cov(i, i)) * variance);
  }
  set_correlations(cov, options.fixed, report);
}

// Eq 7 over every corner of every view: the intrinsics (the held ones on a SubsetManifold) and
// one pose block per view (BoardViewReprojectionError), in one buffer.
struct Eq7Problem {
  Eigen::Matrix<double, 11, 1> intrinsics;
  std::vector<Pose> poses;
  ceres::Problem problem;

  Eq7Problem(const Camera& camera, const std::vector<Rigid3d>& sensor_from_board,
             const std::vector<CalibrationView>& views, const std::vector<Eigen::Vector3d>& points,
             const CalibrationOptions& options)
      : intrinsics(camera.params()), poses(views.size()) {
    for (size_t v = 0; v < views.size(); ++v) {
      if (views[v].corners_px.size() != points.size()) {
        throw EstimationError("calibration: view '" + views[v].name + "' has " +
                              std::to_string(views[v].corners_px.size()) + " corners, the board " +
                              std::to_string(points.size()));
      }
      poses[v] << sensor_from_board[v].rotation.coeffs(), sensor_from_board[v].translation;
      if (options.huber_px > 0) {
        for (size_t k = 0; k < points.size(); ++k) {
          problem.AddResidualBlock(
              new BoardViewReprojectionError({views[v].corners_px[k]}, {points[k]}),
              new ceres::HuberLoss(options.huber_px), intrinsics.data(), poses[v].data());
        }
      } else {
        problem.AddResidualBlock(new BoardViewReprojectionError(views[v].corners_px, points),
                                 nullptr, intrinsics.data(), poses[v].data());
      }
      problem.SetManifold(poses[v].data(), new PoseManifold);
    }
    const std::vector<int> fixed = fixed_indices(options.fixed);
    if (fixed.size() == static_cast<size_t>(Camera::N)) {
      problem.SetParameterBlockConstant(intrinsics.data());
    } else if (!fixed.empty()) {
      problem.SetManifold(intrinsics.data(), new ceres::SubsetManifold(Camera::N, fixed));
    }
  }
};

}  // namespace

CalibrationReport refine_calibration(const UnifiedCamera<double>& initial,
                                     const std::vector<Rigid3d>& initial_poses,
                                     const std::vector<CalibrationView>& views,
                                     const BoardSpec& board, const CalibrationOptions& options) {
  if (const std::string reason = options.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("calibration options: " + reason);
  }
  if (const std::string reason = initial.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("calibration start: " + reason);
  }
  if (initial_poses.size() != views.size()) {
    throw EstimationError("calibration: one start pose per view is needed");
  }
  const std::vector<Eigen::Vector3d> points = board.points();
  Eq7Problem eq7(initial, initial_poses, views, points, options);
  ceres::Problem& problem = eq7.problem;

  CalibrationReport report;
  ceres::Solver::Summary summary;
  const auto start = std::chrono::steady_clock::now();
  ceres::Solve(calibration_solver_options(options), &problem, &summary);
  report.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!summary.IsSolutionUsable()) {
    throw EstimationError("calibration: Ceres failed: " + summary.message);
  }
  report.camera = Camera(eq7.intrinsics);
  report.fixed = options.fixed;
  if (const std::string reason = report.camera.invalid_reason(); !reason.empty()) {
    throw EstimationError("calibration converged to unusable intrinsics: " + reason);
  }
  report.iterations = static_cast<int>(summary.iterations.size()) - 1;
  report.termination = summary.message;
  const double corner_count = static_cast<double>(views.size() * points.size());
  report.initial_rms_px = std::sqrt(2.0 * summary.initial_cost / corner_count);
  double sum_squares = 0.0;
  for (size_t v = 0; v < views.size(); ++v) {
    ViewResult view{views[v].name, pose_of(eq7.poses[v]), 0.0};
    view.rms_px =
        board_reprojection_rms(report.camera, view.sensor_from_board, views[v].corners_px, points);
    sum_squares += view.rms_px * view.rms_px * static_cast<double>(points.size());
    report.views.push_back(view);
  }
  report.rms_px = std::sqrt(sum_squares / corner_count);
  if (options.compute_covariance) {
    compute_std_dev(&problem, eq7.intrinsics.data(), eq7.poses, options, &report);
  } else {
    report.std_dev.fill(std::numeric_limits<double>::quiet_NaN());
    report.covariance_message = "not computed (compute_covariance: false)";
  }
  return report;
}

}  // namespace omni3d
