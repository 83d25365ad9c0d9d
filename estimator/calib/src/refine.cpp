// Eq 7 in Ceres: intrinsics + every board pose, Levenberg-Marquardt, covariance.
#include <ceres/ceres.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

#include "omni3d/calib/board_pose.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/calib/reprojection_cost.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;

std::vector<int> fixed_indices(const std::array<bool, 11>& fixed) {
  std::vector<int> indices;
  for (int i = 0; i < Camera::N; ++i) {
    if (fixed[i]) indices.push_back(i);
  }
  return indices;
}

ceres::Solver::Options solver_options(const CalibrationOptions& options) {
  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::DENSE_SCHUR;  // poses eliminated, intrinsics kept
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.parameter_tolerance = options.parameter_tolerance;
  solver.gradient_tolerance = 1e-16;
  solver.num_threads = options.threads;
  solver.logging_type = ceres::SILENT;
  return solver;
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

// Standard deviations of the intrinsics: Ceres' covariance assumes unit-variance residuals, so
// it is scaled by the residual variance estimate  sum r^2 / (residuals - free parameters).
void compute_std_dev(ceres::Problem* problem, double* intrinsics, int free_parameters,
                     const CalibrationOptions& options, CalibrationReport* report) {
  report->std_dev.fill(std::numeric_limits<double>::quiet_NaN());
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type =
      ceres::SPARSE_QR;  // fails (not a wrong answer) when rank-deficient
  covariance_options.num_threads = options.threads;
  covariance_options.apply_loss_function = true;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{intrinsics, intrinsics}};
  if (!covariance.Compute(blocks, problem)) {
    report->covariance_ok = false;
    report->covariance_message = "the Jacobian is rank-deficient (parameters not observable)";
    return;
  }
  Eigen::Matrix<double, 11, 11, Eigen::RowMajor> cov;
  covariance.GetCovarianceBlock(intrinsics, intrinsics, cov.data());
  double cost = 0.0;
  problem->Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  const int residuals = problem->NumResiduals();
  const double variance = residuals > free_parameters ? 2.0 * cost / (residuals - free_parameters)
                                                      : std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < Camera::N; ++i) {
    report->std_dev[i] = options.fixed[i] ? 0.0 : std::sqrt(std::max(0.0, cov(i, i)) * variance);
  }
  report->covariance_ok = true;
  set_correlations(cov, options.fixed, report);
}

}  // namespace

CalibrationReport refine_calibration(const UnifiedCamera<double>& initial,
                                     const std::vector<Rigid3d>& initial_poses,
                                     const std::vector<CalibrationView>& views,
                                     const BoardSpec& board, const CalibrationOptions& options) {
  if (const std::string reason = options.invalid_reason(); !reason.empty()) {
    throw EstimationError("calibration options: " + reason);
  }
  if (const std::string reason = initial.invalid_reason(); !reason.empty()) {
    throw EstimationError("calibration start: " + reason);
  }
  if (initial_poses.size() != views.size()) {
    throw EstimationError("calibration: one start pose per view is needed");
  }
  const std::vector<Eigen::Vector3d> points = board.points();
  Eigen::Matrix<double, 11, 1> intrinsics = initial.params();
  std::vector<PoseBlock> poses(views.size());
  ceres::Problem problem;
  for (size_t v = 0; v < views.size(); ++v) {
    if (views[v].corners_px.size() != points.size()) {
      throw EstimationError("calibration: view '" + views[v].name + "' has " +
                            std::to_string(views[v].corners_px.size()) + " corners, the board " +
                            std::to_string(points.size()));
    }
    poses[v] = {initial_poses[v].rotation, initial_poses[v].translation};
    for (size_t k = 0; k < points.size(); ++k) {
      problem.AddResidualBlock(
          BoardReprojectionError::Create(views[v].corners_px[k], points[k]),
          options.huber_px > 0 ? new ceres::HuberLoss(options.huber_px) : nullptr,
          intrinsics.data(), poses[v].rotation.coeffs().data(), poses[v].translation.data());
    }
    problem.SetManifold(poses[v].rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
  }
  const std::vector<int> fixed = fixed_indices(options.fixed);
  if (fixed.size() == static_cast<size_t>(Camera::N)) {
    problem.SetParameterBlockConstant(intrinsics.data());
  } else if (!fixed.empty()) {
    problem.SetManifold(intrinsics.data(), new ceres::SubsetManifold(Camera::N, fixed));
  }

  CalibrationReport report;
  ceres::Solver::Summary summary;
  const auto start = std::chrono::steady_clock::now();
  ceres::Solve(solver_options(options), &problem, &summary);
  report.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!summary.IsSolutionUsable()) {
    throw EstimationError("calibration: Ceres failed: " + summary.message);
  }
  report.camera = Camera(intrinsics);
  if (const std::string reason = report.camera.invalid_reason(); !reason.empty()) {
    throw EstimationError("calibration converged to unusable intrinsics: " + reason);
  }
  report.iterations = static_cast<int>(summary.iterations.size()) - 1;
  report.termination = summary.message;
  const double corner_count = static_cast<double>(views.size() * points.size());
  report.initial_rms_px = std::sqrt(2.0 * summary.initial_cost / corner_count);
  double sum_squares = 0.0;
  for (size_t v = 0; v < views.size(); ++v) {
    ViewResult view{views[v].name, Rigid3d(poses[v].rotation, poses[v].translation), 0.0};
    view.rms_px =
        board_reprojection_rms(report.camera, view.sensor_from_board, views[v].corners_px, points);
    sum_squares += view.rms_px * view.rms_px * static_cast<double>(points.size());
    report.views.push_back(view);
  }
  report.rms_px = std::sqrt(sum_squares / corner_count);
  if (options.compute_covariance) {
    const int free_parameters =
        Camera::N - static_cast<int>(fixed.size()) + 6 * static_cast<int>(views.size());
    compute_std_dev(&problem, intrinsics.data(), free_parameters, options, &report);
  } else {
    report.std_dev.fill(std::numeric_limits<double>::quiet_NaN());
    report.covariance_message = "not computed (compute_covariance: false)";
  }
  return report;
}

}  // namespace omni3d
