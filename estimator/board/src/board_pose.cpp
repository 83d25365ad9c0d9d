#include "omni3d/board/board_pose.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "omni3d/costs/reprojection_cost.h"
#include "omni3d/costs/solver_options.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

void check_inputs(size_t corner_count, const std::vector<Eigen::Vector3d>& board_points) {
  if (corner_count != board_points.size()) {
    throw EstimationError("board pose: " + std::to_string(corner_count) + " corners but " +
                          std::to_string(board_points.size()) + " board points");
  }
  if (board_points.size() < 4) {
    throw EstimationError("board pose: needs >= 4 corners, got " +
                          std::to_string(board_points.size()));
  }
  for (const Eigen::Vector3d& p : board_points) {
    if (std::abs(p.z()) > 1e-9) throw EstimationError("board pose: board points must have z = 0");
  }
}

// Similarity that moves the board points' centroid to 0 and their mean distance to sqrt(2).
Eigen::Matrix3d normalising_transform(const std::vector<Eigen::Vector3d>& board_points) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : board_points) centroid += p.head<2>();
  centroid /= static_cast<double>(board_points.size());
  double mean_distance = 0.0;
  for (const Eigen::Vector3d& p : board_points) mean_distance += (p.head<2>() - centroid).norm();
  mean_distance /= static_cast<double>(board_points.size());
  if (!(mean_distance > 0)) throw EstimationError("board pose: all board points coincide");
  const double s = std::sqrt(2.0) / mean_distance;
  Eigen::Matrix3d t;
  t << s, 0, -s * centroid.x(), 0, s, -s * centroid.y(), 0, 0, 1;
  return t;
}

// The homography of the normalised points' vec(H') (row-major) taken back to the board's (X, Y, 1)
// (H' N), its sign chosen to put the points in front of their bearings.
Eigen::Matrix3d oriented_homography(const Eigen::Matrix<double, 9, 1>& h,
                                    const Eigen::Matrix3d& normaliser,
                                    const std::vector<Eigen::Vector3d>& bearings,
                                    const std::vector<Eigen::Vector3d>& board_points) {
  Eigen::Matrix3d homography;
  homography << h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7], h[8];
  homography = homography * normaliser;  // now maps (X, Y, 1) of the board to the sphere
  double facing = 0.0;
  for (size_t k = 0; k < bearings.size(); ++k) {
    facing +=
        bearings[k].dot(homography * Eigen::Vector3d(board_points[k].x(), board_points[k].y(), 1));
  }
  if (facing < 0) homography = -homography;
  return homography;
}

// local_sphere_homography's inverse iteration: its steps at most, and the change of the unit
// vector below which a step ends it.
constexpr int kInverseSteps = 12;
constexpr double kInverseTolerance = 1e-13;

}  // namespace

std::string BoardPoseOptions::invalid_reason() const {
  if (max_iterations < 0) return "max_iterations must be >= 0";
  if (!(huber_px >= 0)) return "huber_px must be >= 0";
  if (!(function_tolerance > 0)) return "function_tolerance must be > 0";
  return "";
}

std::string BoardPoseReport::brief() const {
  std::ostringstream out;
  out << "board pose: rms " << initial_rms_px << " px -> " << rms_px << " px in " << iterations
      << " iterations";
  return out.str();
}

Eigen::Matrix3d sphere_homography(const std::vector<Eigen::Vector3d>& bearings,
                                  const std::vector<Eigen::Vector3d>& board_points) {
  check_inputs(bearings.size(), board_points);
  const Eigen::Matrix3d normaliser = normalising_transform(board_points);
  // Rows of b x (H' p') = 0 in the unknowns vec(H') (row-major), three per point, accumulated
  // as the 9 x 9 normal matrix A^T A: its eigenvector of the smallest eigenvalue is A's right
  // singular vector of the smallest singular value (eigenvalues = squared singular values), at a
  // fraction of the cost of an SVD of A (the calibration's initial search calls this often).
  Eigen::Matrix<double, 9, 9> normal = Eigen::Matrix<double, 9, 9>::Zero();
  for (size_t k = 0; k < bearings.size(); ++k) {
    const Eigen::Vector3d p =
        normaliser * Eigen::Vector3d(board_points[k].x(), board_points[k].y(), 1);
    const Eigen::Vector3d b = bearings[k].normalized();
    Eigen::Matrix3d skew;
    skew << 0, -b.z(), b.y(), b.z(), 0, -b.x(), -b.y(), b.x(), 0;
    Eigen::Matrix<double, 3, 9> rows;
    for (int r = 0; r < 3; ++r) {
      for (int j = 0; j < 3; ++j) rows.block<1, 3>(r, 3 * j) = skew(r, j) * p.transpose();
    }
    // Coefficient by coefficient (lazyProduct): the same sums in the same order as the general
    // product's kernel (the same bits on 20000 random sets of 24 points), without its set-up per
    // point: 3.2 -> 2.2 us for 24 points, the normal matrix of repaired_grid_consistent's
    // prediction of each corner from its neighbours (issue 26).
    normal += rows.transpose().lazyProduct(rows);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eigen(normal);
  const Eigen::Matrix<double, 9, 1> squared = eigen.eigenvalues();  // ascending
  // A second null direction (collinear corners): s[7] < 1e-6 s[0], squared (above the normal
  // matrix's rounding floor of ~1e-16 of its largest eigenvalue).
  if (!(squared[1] > 1e-12 * squared[8])) {
    throw EstimationError("board pose: degenerate corners (collinear?)");
  }
  return oriented_homography(eigen.eigenvectors().col(0), normaliser, bearings, board_points);
}

Eigen::Matrix3d local_sphere_homography(const std::vector<Eigen::Vector3d>& bearings,
                                        const std::vector<Eigen::Vector3d>& board_points) {
  check_inputs(bearings.size(), board_points);
  const Eigen::Matrix3d normaliser = normalising_transform(board_points);
  // A^T A = sum_k (skew_k^T skew_k) kron (p_k p_k^T), skew_k^T skew_k = I - b_k b_k^T (b_k unit):
  // its 3 x 3 block (i, j) is sum_k (I - b_k b_k^T)(i, j) p_k p_k^T, 36 products a point where
  // the 3 x 9 rows' product takes 243.
  Eigen::Matrix<double, 9, 9> normal = Eigen::Matrix<double, 9, 9>::Zero();
  for (size_t k = 0; k < bearings.size(); ++k) {
    const Eigen::Vector3d p =
        normaliser * Eigen::Vector3d(board_points[k].x(), board_points[k].y(), 1);
    const Eigen::Vector3d b = bearings[k].normalized();
    const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - b * b.transpose();
    const Eigen::Matrix3d pp = p * p.transpose();
    for (int i = 0; i < 3; ++i) {
      for (int j = i; j < 3; ++j) normal.block<3, 3>(3 * i, 3 * j) += m(i, j) * pp;
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < i; ++j) normal.block<3, 3>(3 * i, 3 * j) = normal.block<3, 3>(3 * j, 3 * i);
  }
  // Inverse iteration: x <- normal^-1 x converges on the smallest eigenvalue's eigenvector by
  // the ratio of the two smallest eigenvalues each step (a neighbourhood's noise against its
  // spread: the change below kInverseTolerance after 4-6 solves on most of tests/data/realdata's
  // and realdata_detect's renders' neighbourhoods, 11 at most, none falling back). The
  // shift (1e-14 of the trace) keeps the factorisation's last pivot off zero where the points
  // fit exactly; it moves no eigenvector.
  const double shift = 1e-14 * normal.trace();
  const Eigen::LDLT<Eigen::Matrix<double, 9, 9>> ldlt(
      normal + shift * Eigen::Matrix<double, 9, 9>::Identity());
  Eigen::Matrix<double, 9, 1> h = Eigen::Matrix<double, 9, 1>::Constant(1.0 / 3);
  for (int step = 0; ldlt.info() == Eigen::Success && step < kInverseSteps; ++step) {
    Eigen::Matrix<double, 9, 1> next = ldlt.solve(h);
    next.normalize();
    if (next.dot(h) < 0) next = -next;
    const double change = (next - h).norm();
    h = next;
    if (change < kInverseTolerance) {
      return oriented_homography(h, normaliser, bearings, board_points);
    }
  }
  return sphere_homography(bearings, board_points);  // not converged (or degenerate): as it says
}

Rigid3d board_pose_from_bearings(const std::vector<Eigen::Vector3d>& bearings,
                                 const std::vector<Eigen::Vector3d>& board_points) {
  Eigen::Matrix3d homography = sphere_homography(bearings, board_points);
  const double scale = 0.5 * (homography.col(0).norm() + homography.col(1).norm());
  if (!(scale > 0)) throw EstimationError("board pose: degenerate homography");
  homography /= scale;
  Eigen::Matrix3d approx;
  approx << homography.col(0), homography.col(1), homography.col(0).cross(homography.col(1));
  const Eigen::JacobiSVD<Eigen::Matrix3d> rot_svd(approx,
                                                  Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d rotation = rot_svd.matrixU() * rot_svd.matrixV().transpose();
  if (rotation.determinant() < 0) {
    Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
    flip(2, 2) = -1;
    rotation = rot_svd.matrixU() * flip * rot_svd.matrixV().transpose();
  }
  return Rigid3d(rotation, homography.col(2));
}

Rigid3d estimate_board_pose(const UnifiedCamera<double>& camera,
                            const std::vector<Eigen::Vector2d>& corners_px,
                            const std::vector<Eigen::Vector3d>& board_points,
                            const BoardPoseOptions& options, BoardPoseReport* report) {
  if (const std::string reason = options.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("board pose options: " + reason);
  }
  if (const std::string reason = camera.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("board pose: camera: " + reason);
  }
  check_inputs(corners_px.size(), board_points);
  std::vector<Eigen::Vector3d> bearings(corners_px.size());
  for (size_t k = 0; k < corners_px.size(); ++k) {
    if (!camera.lift(corners_px[k], &bearings[k])) {
      throw EstimationError("board pose: corner " + std::to_string(k) + " does not lift to a ray");
    }
  }
  Rigid3d sensor_from_board = board_pose_from_bearings(bearings, board_points);
  BoardPoseReport local;
  local.initial_rms_px =
      board_reprojection_rms(camera, sensor_from_board, corners_px, board_points);
  local.rms_px = local.initial_rms_px;
  if (options.refine && std::isfinite(local.initial_rms_px)) {
    Eigen::Matrix<double, 11, 1> intrinsics = camera.params();
    Eigen::Quaterniond rotation = sensor_from_board.rotation;
    Eigen::Vector3d translation = sensor_from_board.translation;
    ceres::Problem problem;
    for (size_t k = 0; k < corners_px.size(); ++k) {
      problem.AddResidualBlock(
          BoardReprojectionError::Create(corners_px[k], board_points[k]),
          options.huber_px > 0 ? new ceres::HuberLoss(options.huber_px) : nullptr,
          intrinsics.data(), rotation.coeffs().data(), translation.data());
    }
    problem.SetParameterBlockConstant(intrinsics.data());
    problem.SetManifold(rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
    const ceres::Solver::Options solver =
        solver_options({.linear_solver = ceres::DENSE_QR,
                        .max_iterations = options.max_iterations,
                        .function_tolerance = options.function_tolerance,
                        .gradient_tolerance = 1e-14,
                        .parameter_tolerance = 1e-14});
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    if (!summary.IsSolutionUsable()) {
      throw EstimationError("board pose: refinement failed: " + summary.message);
    }
    sensor_from_board = Rigid3d(rotation, translation);
    local.iterations = static_cast<int>(summary.iterations.size()) - 1;
    local.rms_px = board_reprojection_rms(camera, sensor_from_board, corners_px, board_points);
  }
  if (!std::isfinite(local.rms_px)) {
    throw EstimationError("board pose: some corners do not project with the estimated pose");
  }
  if (report) *report = local;
  return sensor_from_board;
}

}  // namespace omni3d
