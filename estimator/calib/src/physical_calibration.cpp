// The physical (non-central) model refined from a unified calibration (issue 25).
#include "omni3d/calib/physical_calibration.h"

#include <ceres/ceres.h>
#include <ceres/product_manifold.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "intrinsics_covariance.h"
#include "omni3d/board/board_pose.h"
#include "omni3d/costs/physical_cost.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

using namespace physical;
using Model = PhysicalCamera<double>;
using Pose = Eigen::Matrix<double, 7, 1>;  // [qx qy qz qw tx ty tz]
using PoseManifold =
    ceres::ProductManifold<ceres::EigenQuaternionManifold, ceres::EuclideanManifold<3>>;

// The rim's image against the border circle, in corner units (weight = corner noise / sigma).
struct RimCircleError {
  RimObservation observed;
  double weight;
  double rim_radius;

  template <typename T>
  bool operator()(const T* model, T* residuals) const {
    const PhysicalCamera<T> camera(Eigen::Matrix<T, kParams, 1>(model), rim_radius);
    Eigen::Matrix<T, 2, 1> centre;
    T radius;
    if (!camera.rim_image(&centre, &radius)) return false;
    residuals[0] = T(weight) * (centre[0] - T(observed.centre[0]));
    residuals[1] = T(weight) * (centre[1] - T(observed.centre[1]));
    residuals[2] = T(weight) * (radius - T(observed.radius_px));
    return true;
  }
};

// The rim bounds what is seen, not the geometry: the fit projects through the whole hyperboloid
// so that a start whose rim falls short of a corner does not stop the solver.
constexpr double kUnboundedRim = 1e3;

Rigid3d pose_of(const Pose& pose) {
  return Rigid3d(Eigen::Quaterniond(pose[3], pose[0], pose[1], pose[2]), pose.tail<3>());
}

// n ln(RSS / n) + p ln n and n ln(RSS / n) + 2p (the rms floored as calibrate()'s criterion does
// so that noise-free fits compare by their penalties).
ModelFit model_fit(const std::string& name, double rms_px, int corners, int parameters) {
  ModelFit fit{name, rms_px, 2 * corners, parameters, 0.0, 0.0};
  const double n = fit.residuals;
  const double rms = std::max(rms_px, 1e-12);
  const double log_likelihood_term = n * std::log(rms * rms / 2.0);
  fit.bic = log_likelihood_term + parameters * std::log(n);
  fit.aic = log_likelihood_term + 2.0 * parameters;
  return fit;
}

std::string verdict_of(const ModelFit& unified, const ModelFit& physical) {
  const double delta = unified.bic - physical.bic;
  char text[400];
  if (delta > 10.0) {
    std::snprintf(text, sizeof(text),
                  "the data support the physical (non-central) model: its BIC is %.1f lower than "
                  "the unified model's (strong evidence above 10)",
                  delta);
  } else if (delta < -10.0) {
    std::snprintf(text, sizeof(text),
                  "the data do not support the physical model: the unified (central) model "
                  "explains them as well with fewer parameters (its BIC is %.1f lower)",
                  -delta);
  } else {
    std::snprintf(text, sizeof(text),
                  "the data cannot tell the physical model from the unified one (BIC difference "
                  "%.1f, under 10): the unified model suffices",
                  delta);
  }
  return text;
}

int free_count(const std::array<bool, kParams>& fixed) {
  int count = 0;
  for (bool held : fixed) count += held ? 0 : 1;
  return count;
}

void compute_std_dev(ceres::Problem* problem, Model::VecN* params, std::vector<Pose>& poses,
                     double rms_px, int corners, PhysicalCalibrationReport* report) {
  const int free = free_count(report->fixed);
  report->std_dev.fill(0.0);
  Eigen::MatrixXd covariance;
  if (!free_intrinsics_covariance(problem, params->data(), poses, free, &covariance)) {
    report->std_dev.fill(std::numeric_limits<double>::quiet_NaN());
    report->covariance_message = "the Jacobian is rank-deficient (parameters not observable)";
    return;
  }
  report->covariance_ok = true;
  const int dof = 2 * corners - (free + 6 * static_cast<int>(poses.size()));
  const double variance = dof > 0 ? rms_px * rms_px * corners / dof : NAN;
  for (int i = 0, k = 0; i < kParams; ++i) {
    if (report->fixed[i]) continue;
    report->std_dev[i] = std::sqrt(std::max(0.0, covariance(k, k)) * variance);
    ++k;
  }
}

// The views of the unified calibration (matched by name), their corners' residuals on the model
// block and one pose block per view, the rim's image on the model block, the held parameters on
// a SubsetManifold.
struct PhysicalProblem {
  Model::VecN params;
  std::vector<Pose> poses;
  std::vector<const CalibrationView*> used;
  ceres::Problem problem;

  PhysicalProblem(const CalibrationReport& unified, const std::vector<CalibrationView>& views,
                  const std::vector<Eigen::Vector3d>& points,
                  const PhysicalCalibrationOptions& options)
      : params(initial_physical_camera(unified.camera, options.mirror).params()),
        poses(unified.views.size()) {
    std::map<std::string, const CalibrationView*> by_name;
    for (const CalibrationView& view : views) by_name[view.name] = &view;
    for (size_t v = 0; v < unified.views.size(); ++v) {
      const auto found = by_name.find(unified.views[v].name);
      if (found == by_name.end() || found->second->corners_px.size() != points.size()) {
        throw EstimationError("physical calibration: the view '" + unified.views[v].name +
                              "' of the unified calibration has no corners here");
      }
      used.push_back(found->second);
      const Rigid3d& start = unified.views[v].sensor_from_board;
      poses[v] << start.rotation.coeffs(), start.translation;
      for (size_t k = 0; k < points.size(); ++k) {
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<PhysicalCornerError, 2, kParams, 7>(
                new PhysicalCornerError{points[k], found->second->corners_px[k],
                                        kUnboundedRim * options.mirror.rim_radius}),
            nullptr, params.data(), poses[v].data());
      }
      problem.SetManifold(poses[v].data(), new PoseManifold);
    }
    if (options.rim) add_rim(unified, options);
    hold(options.fixed);
  }

  void add_rim(const CalibrationReport& unified, const PhysicalCalibrationOptions& options) {
    const double corner_sigma = std::max(unified.rms_px / std::sqrt(2.0), 1e-6);
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<RimCircleError, 3, kParams>(new RimCircleError{
            *options.rim, corner_sigma / options.rim->sigma_px, options.mirror.rim_radius}),
        nullptr, params.data());
  }

  void hold(const std::array<bool, kParams>& fixed) {
    std::vector<int> held;
    for (int i = 0; i < kParams; ++i) {
      if (fixed[i]) held.push_back(i);
    }
    if (held.size() == static_cast<size_t>(kParams)) {
      problem.SetParameterBlockConstant(params.data());
    } else if (!held.empty()) {
      problem.SetManifold(params.data(), new ceres::SubsetManifold(kParams, held));
    }
  }
};

// Each view's pose and rms, and the rms over every corner.
void set_views(const PhysicalProblem& fit, const std::vector<Eigen::Vector3d>& points,
               double rim_radius, PhysicalCalibrationReport* report) {
  double sum_squares = 0.0;
  for (size_t v = 0; v < fit.used.size(); ++v) {
    ViewResult view{fit.used[v]->name, pose_of(fit.poses[v]), 0.0};
    view.rms_px = board_reprojection_rms(Model(fit.params, kUnboundedRim * rim_radius),
                                         view.sensor_from_board, fit.used[v]->corners_px, points);
    if (!std::isfinite(view.rms_px)) {
      std::ostringstream why;
      why << "physical calibration: the fitted model (a " << 1e3 * fit.params[kA] << " mm, b "
          << 1e3 * fit.params[kB] << " mm) does not see every corner of the view '" << view.name
          << "' (a corner lies on or behind the mirror): the fit is unusable";
      throw EstimationError(why.str());
    }
    sum_squares += view.rms_px * view.rms_px * static_cast<double>(points.size());
    report->views.push_back(view);
  }
  report->rms_px = std::sqrt(sum_squares / static_cast<double>(fit.used.size() * points.size()));
}

}  // namespace

void PhysicalCalibrationOptions::fix(const std::string& name) {
  for (int i = 0; i < kParams; ++i) {
    if (name == names()[i]) {
      fixed[i] = true;
      return;
    }
  }
  std::string known;
  for (const char* n : names()) known += std::string(known.empty() ? "" : ", ") + n;
  // Its reader checks the name first (`calibrate --physical-fix`: apps/calibrate_physical.cpp).
  throw std::invalid_argument("PhysicalCalibrationOptions::fix: unknown parameter '" + name +
                              "' (known: " + known + ")");
}

std::string PhysicalCalibrationOptions::invalid_reason() const {
  if (auto reason = mirror.invalid_reason(); !reason.empty()) return reason;
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (rim && !(rim->radius_px > 0 && rim->sigma_px > 0 && rim->centre.allFinite())) {
    return "the rim's image needs a finite centre, a radius > 0 and sigma_px > 0";
  }
  if (threads < 1) return "threads must be >= 1";
  return "";
}

PhysicalCamera<double> initial_physical_camera(const UnifiedCamera<double>& unified,
                                               const HyperbolicMirror& mirror) {
  // gamma = 2 p f / sqrt(d^2 + 4 p^2) (hyperbolic_mirror.h), gamma_v = -gamma fy / fx.
  const double scale =
      std::sqrt(mirror.d() * mirror.d() + 4.0 * mirror.p() * mirror.p()) / (2.0 * mirror.p());
  Model::VecN p = Model::VecN::Zero();
  p[kA] = mirror.a;
  p[kB] = mirror.b;
  p[kFx] = unified.gamma_u() * scale;
  p[kFy] = -unified.gamma_v() * scale;
  p[kCx] = unified.u0();
  p[kCy] = unified.v0();
  return Model(p, mirror.rim_radius);
}

// Without the rim's image the corners hardly tell the mirror's scale (a, b and the camera's
// distance scaled together), so a free a and b would wander along that direction (on the real
// KaidanOmni set to a mirror 3 times too large that reached the board): a is then held at its
// nominal value and only the mirror's shape b / a is fitted.
PhysicalCalibrationOptions scale_gauge(const PhysicalCalibrationOptions& options, bool* held) {
  PhysicalCalibrationOptions out = options;
  *held = !options.rim && !options.fixed[kA] && !options.fixed[kB];
  if (*held) out.fixed[kA] = true;
  return out;
}

PhysicalCalibrationReport calibrate_physical(const CalibrationReport& unified,
                                             const std::vector<CalibrationView>& views,
                                             const BoardSpec& board,
                                             const PhysicalCalibrationOptions& requested) {
  if (const std::string reason = requested.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("physical calibration options: " + reason);
  }
  bool scale_held = false;
  const PhysicalCalibrationOptions options = scale_gauge(requested, &scale_held);
  const std::vector<Eigen::Vector3d> points = board.points();
  PhysicalProblem fit(unified, views, points, options);
  CalibrationOptions solve_options;
  solve_options.max_iterations = options.max_iterations;
  solve_options.threads = options.threads;
  ceres::Solver::Summary summary;
  ceres::Solve(calibration_solver_options(solve_options), &fit.problem, &summary);
  if (!summary.IsSolutionUsable()) {
    throw EstimationError("physical calibration: Ceres failed: " + summary.message);
  }
  PhysicalCalibrationReport report;
  report.fixed = options.fixed;
  report.scale_held = scale_held;
  report.camera = Model(fit.params, options.mirror.rim_radius);
  if (const std::string reason = report.camera.invalid_reason(); !reason.empty()) {
    throw EstimationError("physical calibration converged to an unusable model: " + reason);
  }
  report.iterations = static_cast<int>(summary.iterations.size()) - 1;
  report.termination = summary.message;
  const int corners = static_cast<int>(fit.used.size() * points.size());
  report.initial_rms_px = std::sqrt(2.0 * summary.initial_cost / corners);
  set_views(fit, points, options.mirror.rim_radius, &report);
  compute_std_dev(&fit.problem, &fit.params, fit.poses, report.rms_px, corners, &report);
  const int view_parameters = 6 * static_cast<int>(fit.used.size());
  int unified_free = view_parameters;
  for (bool held : unified.fixed) unified_free += held ? 0 : 1;
  report.unified = model_fit("unified", unified.rms_px, corners, unified_free);
  report.physical =
      model_fit("physical", report.rms_px, corners, view_parameters + free_count(options.fixed));
  report.verdict = verdict_of(report.unified, report.physical);
  return report;
}

}  // namespace omni3d
