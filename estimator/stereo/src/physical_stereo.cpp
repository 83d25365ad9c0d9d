#include "omni3d/stereo/physical_stereo.h"

#include <ceres/ceres.h>

#include <opengv/absolute_pose/NoncentralAbsoluteAdapter.hpp>
#include <opengv/absolute_pose/methods.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include "omni3d/board/board_pose.h"
#include "omni3d/costs/physical_cost.h"
#include "omni3d/costs/solver_options.h"
#include "omni3d/geometry/ray_triangulation.h"
#include "omni3d/io/error.h"
#include "omni3d/stereo/absolute_orientation.h"

namespace omni3d {
namespace {

using Model = PhysicalCamera<double>;

// A rotation and a translation as Ceres blocks (Eigen quaternion storage x, y, z, w).
struct PoseBlocks {
  Eigen::Quaterniond rotation;
  Eigen::Vector3d translation;
  explicit PoseBlocks(const Rigid3d& pose)
      : rotation(pose.rotation.normalized()), translation(pose.translation) {}
  Rigid3d pose() const { return Rigid3d(rotation.normalized(), translation); }
  void add_to(ceres::Problem* problem) {
    problem->AddParameterBlock(rotation.coeffs().data(), 4, new ceres::EigenQuaternionManifold);
    problem->AddParameterBlock(translation.data(), 3);
  }
};

template <typename T>
Eigen::Matrix<T, 3, 1> apply(const T* q, const T* t, const Eigen::Matrix<T, 3, 1>& point) {
  const Eigen::Map<const Eigen::Quaternion<T>> rotation(q);
  return rotation * point + Eigen::Map<const Eigen::Matrix<T, 3, 1>>(t);
}

// A board corner in the low sensor (through low_from_board) or in the high one (through
// high_from_low * low_from_board), the physical model held.
struct HeldModelCornerError {
  Model camera;
  Eigen::Vector3d point_in_board;
  Eigen::Vector2d observed_px;

  template <typename T>
  bool operator()(const T* board_q, const T* board_t, T* residuals) const {
    return physical_pixel_residual(
        camera.cast<T>(), apply(board_q, board_t, Eigen::Matrix<T, 3, 1>(point_in_board.cast<T>())),
        observed_px, residuals);
  }
  template <typename T>
  bool operator()(const T* board_q, const T* board_t, const T* rig_q, const T* rig_t,
                  T* residuals) const {
    const Eigen::Matrix<T, 3, 1> in_low =
        apply(board_q, board_t, Eigen::Matrix<T, 3, 1>(point_in_board.cast<T>()));
    return physical_pixel_residual(camera.cast<T>(), apply(rig_q, rig_t, in_low), observed_px,
                                   residuals);
  }
};

ceres::CostFunction* low_corner_cost(const Model& camera, const Eigen::Vector3d& point,
                                     const Eigen::Vector2d& px) {
  return new ceres::AutoDiffCostFunction<HeldModelCornerError, 2, 4, 3>(
      new HeldModelCornerError{camera, point, px});
}
ceres::CostFunction* high_corner_cost(const Model& camera, const Eigen::Vector3d& point,
                                      const Eigen::Vector2d& px) {
  return new ceres::AutoDiffCostFunction<HeldModelCornerError, 2, 4, 3, 4, 3>(
      new HeldModelCornerError{camera, point, px});
}

// A 3-D point (low sensor's frame) seen in the low image or, through high_from_low, the high one.
struct HeldModelPointError {
  Model camera;
  Rigid3d sensor_from_low;
  Eigen::Vector2d observed_px;

  template <typename T>
  bool operator()(const T* point, T* residuals) const {
    const Eigen::Matrix<T, 3, 1> p(point[0], point[1], point[2]);
    const Eigen::Matrix<T, 3, 1> in_sensor =
        sensor_from_low.rotation.cast<T>() * p + sensor_from_low.translation.cast<T>();
    return physical_pixel_residual(camera.cast<T>(), in_sensor, observed_px, residuals);
  }
};

ceres::Solver::Options physical_solver_options(
    int max_iterations, ceres::LinearSolverType linear_solver = ceres::DENSE_SCHUR) {
  // One thread (solver_options' default): the bytes must not depend on threads.
  return solver_options({.linear_solver = linear_solver,
                         .max_iterations = max_iterations,
                         .function_tolerance = 1e-12,
                         .gradient_tolerance = 1e-14,
                         .parameter_tolerance = 1e-12});
}

// Of the UPnP solutions (board_from_sensor) and the board's linear pose from the rays' directions
// alone (board_pose.h, the central approximation: UPnP on rays whose origins lie within
// millimetres of each other is ill-conditioned, at 0.1 px of noise every one of its solutions is
// off by about a metre), the one with the smallest reprojection error, as sensor_from_board.
Rigid3d closed_form_board_pose(const Model& camera, const std::vector<Eigen::Vector2d>& corners,
                               const std::vector<Eigen::Vector3d>& board_points) {
  opengv::bearingVectors_t bearings;
  opengv::points_t points;
  std::vector<int> cameras;
  opengv::translations_t offsets;
  opengv::rotations_t rotations;
  std::vector<Eigen::Vector2d> used_px;
  std::vector<Eigen::Vector3d> used_points;
  for (size_t k = 0; k < corners.size(); ++k) {
    const std::optional<MirrorHit> ray = camera.lift(corners[k]);
    if (!ray) continue;
    bearings.push_back(ray->reflected);
    points.push_back(board_points[k]);
    cameras.push_back(static_cast<int>(cameras.size()));
    offsets.push_back(ray->point);
    rotations.push_back(Eigen::Matrix3d::Identity());
    used_px.push_back(corners[k]);
    used_points.push_back(board_points[k]);
  }
  if (bearings.size() < 6) {
    throw EstimationError("fewer than 6 corners lift to rays through the physical model");
  }
  const opengv::absolute_pose::NoncentralAbsoluteAdapter adapter(bearings, cameras, points, offsets,
                                                                 rotations);
  const Model whole = without_rim(camera);
  std::vector<Rigid3d> candidates;
  for (const opengv::transformation_t& t : opengv::absolute_pose::upnp(adapter)) {
    if (!t.allFinite()) continue;
    candidates.push_back(
        Rigid3d(Eigen::Matrix3d(t.leftCols<3>()), Eigen::Vector3d(t.col(3))).inverse());
  }
  try {
    const std::vector<Eigen::Vector3d> directions(bearings.begin(), bearings.end());
    candidates.push_back(board_pose_from_bearings(directions, used_points));
  } catch (const EstimationError&) {
    // degenerate for the linear start: UPnP's candidates only
  }
  double best = std::numeric_limits<double>::infinity();
  Rigid3d out;
  for (const Rigid3d& sensor_from_board : candidates) {
    const double rms = board_reprojection_rms(whole, sensor_from_board, used_px, used_points);
    if (rms < best) best = rms, out = sensor_from_board;
  }
  if (!std::isfinite(best)) {
    throw EstimationError("neither UPnP nor the linear start gives a pose that projects the board");
  }
  return out;
}

// The shared checks (stereo_calibration.h), and a board order that must be resolved first.
void check_physical_views(const std::vector<StereoView>& views) {
  check_stereo_views(views, "physical stereo calibration");
  for (const StereoView& v : views) {
    if (v.order_ambiguous) {
      throw EstimationError("physical stereo calibration: view '" + v.name +
                            "': the board's order is ambiguous (resolve it first)");
    }
  }
}

void closed_form(const Model& low, const Model& high, const std::vector<StereoView>& views,
                 PhysicalStereoReport* report) {
  std::vector<Eigen::Vector3d> in_low, in_high;
  for (const StereoView& v : views) {
    Rigid3d low_from_board, high_from_board;
    try {
      low_from_board = estimate_board_pose_physical(low, v.corners_low, v.board_points);
      high_from_board = estimate_board_pose_physical(high, v.corners_high, v.board_points);
    } catch (const EstimationError& e) {
      throw EstimationError("physical stereo calibration: view '" + v.name + "': " + e.what());
    }
    report->low_from_board.push_back(low_from_board);
    for (const Eigen::Vector3d& p : v.board_points) {
      in_low.push_back(low_from_board * p);
      in_high.push_back(high_from_board * p);
    }
  }
  const AbsoluteOrientation fit = absolute_orientation(in_low, in_high);
  report->closed_form_high_from_low = fit.b_from_a;
  report->closed_form_rms_m = fit.rms_m;
}

void rig_covariance(ceres::Problem* problem, PoseBlocks* rig, double rms_px, int residuals,
                    int parameters, PhysicalStereoReport* report) {
  ceres::Covariance::Options options;
  options.num_threads = 1;
  ceres::Covariance covariance(options);
  const std::vector<std::pair<const double*, const double*>> blocks = {
      {rig->translation.data(), rig->translation.data()}};
  if (!covariance.Compute(blocks, problem)) return;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> c;
  covariance.GetCovarianceBlock(rig->translation.data(), rig->translation.data(), c.data());
  // rms_px is per corner in 2-D: the sum of squares is rms^2 times the corners (residuals / 2).
  const int dof = residuals - parameters;
  const double variance = dof > 0 ? 0.5 * rms_px * rms_px * residuals / dof : NAN;
  report->covariance_ok = true;
  report->translation_std_m = (c.diagonal() * variance).cwiseMax(0.0).cwiseSqrt();
  // std of |t| at t: sqrt(u^T C u) with u the unit translation (high_from_low's inverse has the
  // same norm).
  const Eigen::Vector3d u = rig->translation.normalized();
  report->baseline_std_m = std::sqrt(std::max(0.0, u.dot(c * u) * variance));
}

void set_rms(const std::vector<StereoView>& views, PhysicalStereoReport* r) {
  double low = 0.0, high = 0.0;
  int n = 0;
  const Model whole_low = without_rim(r->rig.low), whole_high = without_rim(r->rig.high);
  for (size_t i = 0; i < views.size(); ++i) {
    const double k = static_cast<double>(views[i].board_points.size());
    low += k * std::pow(board_reprojection_rms(whole_low, r->low_from_board[i],
                                               views[i].corners_low, views[i].board_points),
                        2);
    high +=
        k * std::pow(board_reprojection_rms(whole_high, r->rig.high_from_low * r->low_from_board[i],
                                            views[i].corners_high, views[i].board_points),
                     2);
    n += static_cast<int>(k);
  }
  r->rms_px_low = std::sqrt(low / n);
  r->rms_px_high = std::sqrt(high / n);
  r->rms_px = std::sqrt(0.5 * (low + high) / n);
}

}  // namespace

Rigid3d estimate_board_pose_physical(const PhysicalCamera<double>& camera,
                                     const std::vector<Eigen::Vector2d>& corners_px,
                                     const std::vector<Eigen::Vector3d>& board_points) {
  if (corners_px.size() != board_points.size()) {
    throw EstimationError("board pose: corner and board point counts differ");
  }
  PoseBlocks pose(closed_form_board_pose(camera, corners_px, board_points));
  ceres::Problem problem;
  pose.add_to(&problem);
  const Model whole = without_rim(camera);
  for (size_t k = 0; k < board_points.size(); ++k) {
    problem.AddResidualBlock(low_corner_cost(whole, board_points[k], corners_px[k]), nullptr,
                             pose.rotation.coeffs().data(), pose.translation.data());
  }
  ceres::Solver::Summary summary;
  ceres::Solve(physical_solver_options(50), &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    throw EstimationError("board pose refinement failed: " + summary.message);
  }
  return pose.pose();
}

std::string PhysicalStereoReport::brief() const {
  std::ostringstream out;
  out << "physical rig: baseline " << rig.high_from_low.translation.norm() << " m";
  if (covariance_ok) out << " (std " << baseline_std_m << " m)";
  out << ", rms " << rms_px << " px (low " << rms_px_low << ", high " << rms_px_high << "), "
      << iterations << " iterations";
  return out.str();
}

PhysicalStereoReport calibrate_stereo_physical(const PhysicalCamera<double>& low,
                                               const PhysicalCamera<double>& high,
                                               const std::vector<StereoView>& views) {
  check_physical_views(views);
  PhysicalStereoReport report;
  report.rig = {low, high, Rigid3d()};
  closed_form(low, high, views, &report);

  ceres::Problem problem;
  PoseBlocks rig(report.closed_form_high_from_low);
  rig.add_to(&problem);
  std::vector<PoseBlocks> boards;
  boards.reserve(views.size());
  for (const Rigid3d& pose : report.low_from_board) boards.emplace_back(pose);
  const Model whole_low = without_rim(low), whole_high = without_rim(high);
  int residuals = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    boards[i].add_to(&problem);
    double* q = boards[i].rotation.coeffs().data();
    double* t = boards[i].translation.data();
    for (size_t k = 0; k < views[i].board_points.size(); ++k) {
      const Eigen::Vector3d& p = views[i].board_points[k];
      problem.AddResidualBlock(low_corner_cost(whole_low, p, views[i].corners_low[k]), nullptr, q,
                               t);
      problem.AddResidualBlock(high_corner_cost(whole_high, p, views[i].corners_high[k]), nullptr,
                               q, t, rig.rotation.coeffs().data(), rig.translation.data());
      residuals += 4;
    }
  }
  ceres::Solver::Summary summary;
  ceres::Solve(physical_solver_options(100), &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    throw EstimationError("physical stereo calibration: the refinement failed: " + summary.message);
  }
  report.iterations = static_cast<int>(summary.iterations.size());
  report.rig.high_from_low = rig.pose();
  for (size_t i = 0; i < views.size(); ++i) report.low_from_board[i] = boards[i].pose();
  set_rms(views, &report);
  rig_covariance(&problem, &rig, report.rms_px, residuals, 6 + 6 * static_cast<int>(views.size()),
                 &report);
  return report;
}

PhysicalPoint triangulate_physical(const PhysicalRig& rig, const Eigen::Vector2d& px_low,
                                   const Eigen::Vector2d& px_high) {
  PhysicalPoint out;
  const std::optional<MirrorHit> low = rig.low.lift(px_low);
  const std::optional<MirrorHit> high = rig.high.lift(px_high);
  if (!low || !high) return out;
  const Rigid3d low_from_high = rig.high_from_low.inverse();
  const RayTriangulation mid = triangulate_rays_midpoint(
      {low->point, low->reflected}, transformed(low_from_high, {high->point, high->reflected}));
  if (!mid.in_front()) return out;
  out.midpoint_in_low = mid.point;
  Eigen::Vector3d point = mid.point;
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<HeldModelPointError, 2, 3>(
                               new HeldModelPointError{without_rim(rig.low), Rigid3d(), px_low}),
                           nullptr, point.data());
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<HeldModelPointError, 2, 3>(
          new HeldModelPointError{without_rim(rig.high), rig.high_from_low, px_high}),
      nullptr, point.data());
  ceres::Solver::Summary summary;
  ceres::Solve(physical_solver_options(50, ceres::DENSE_QR), &problem, &summary);
  if (!summary.IsSolutionUsable() || !point.allFinite()) return out;
  out.ok = true;
  out.refined_in_low = point;
  out.rms_px = std::sqrt(summary.final_cost);  // cost = half the sum of 4 squares: rms over 2 px
  return out;
}

}  // namespace omni3d
