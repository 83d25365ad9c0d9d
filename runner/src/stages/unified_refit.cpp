// The best unified model fitted to an exact reflection map (unified_refit.h).
#include "unified_refit.h"

#include <ceres/ceres.h>

#include <cmath>
#include <limits>

#include "omni3d/costs/solver_options.h"
#include "omni3d/model/rigid3.h"

namespace omni3d::stages {
namespace {

using Camera = UnifiedCamera<double>;

// Residual of one point for a fit of all 11 parameters [xi, k1..k5, alpha, gamma_u, gamma_v, u0,
// v0] (one block), with UnifiedCamera's analytic Jacobian.
class UnifiedReprojection : public ceres::SizedCostFunction<2, Camera::N> {
 public:
  UnifiedReprojection(Eigen::Vector3d point, Eigen::Vector2d observed)
      : point_(std::move(point)), observed_(std::move(observed)) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Camera camera{Eigen::Map<const Camera::VecN>(parameters[0])};
    Eigen::Vector2d pixel;
    Camera::Mat2N d_pixel_d_params;
    const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    if (!camera.project(point_, &pixel, nullptr, want_jacobian ? &d_pixel_d_params : nullptr)) {
      return false;  // outside the model's domain: Ceres rejects the step
    }
    Eigen::Map<Eigen::Vector2d> residual(residuals);
    residual = pixel - observed_;
    if (want_jacobian) {
      Eigen::Map<Eigen::Matrix<double, 2, Camera::N, Eigen::RowMajor>> jacobian(jacobians[0]);
      jacobian = d_pixel_d_params;
    }
    return true;
  }

 private:
  Eigen::Vector3d point_;
  Eigen::Vector2d observed_;
};

// The same residual with the model's own frame free: pixel = P(model_from_sensor * point), the
// rigid motion a calibration also estimates (its board poses place the viewpoint).
struct FramedReprojection {
  Eigen::Vector3d point;
  Eigen::Vector2d observed;

  template <typename T>
  bool operator()(const T* intrinsics, const T* rotation, const T* translation,
                  T* residuals) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q(rotation);
    const Eigen::Matrix<T, 3, 1> p = q * Eigen::Matrix<T, 3, 1>(point.cast<T>()) +
                                     Eigen::Map<const Eigen::Matrix<T, 3, 1>>(translation);
    const UnifiedCamera<T> camera{Eigen::Map<const Eigen::Matrix<T, Camera::N, 1>>(intrinsics)};
    Eigen::Matrix<T, 2, 1> px;
    if (!camera.project(p, &px)) return false;
    residuals[0] = px[0] - T(observed[0]);
    residuals[1] = px[1] - T(observed[1]);
    return true;
  }
};

ceres::Solver::Options refit_options(double function_tolerance = 1e-12) {
  // One thread (solver_options' default): the per-thread cost sums would make the bytes depend
  // on threads.
  return solver_options({.linear_solver = ceres::DENSE_NORMAL_CHOLESKY,
                         .max_iterations = 2000,
                         .function_tolerance = function_tolerance,  // relative change of the cost
                         .gradient_tolerance = 1e-16,
                         .parameter_tolerance = 1e-16});
}
}  // namespace

Residuals residuals_of(const Camera& camera, const Correspondences& data) {
  Residuals out;
  double sum2 = 0.0;
  for (size_t i = 0; i < data.points.size(); ++i) {
    Eigen::Vector2d px;
    const double error = camera.project(data.points[i], &px)
                             ? (px - data.pixels[i]).norm()
                             : std::numeric_limits<double>::infinity();
    sum2 += error * error;
    out.max_px = std::max(out.max_px, error);
  }
  out.rms_px = data.points.empty() ? 0.0 : std::sqrt(sum2 / data.points.size());
  return out;
}

UnifiedFit fit_unified(const Camera& start, const Correspondences& data) {
  Camera::VecN params = start.params();
  ceres::Problem problem;
  for (size_t i = 0; i < data.points.size(); ++i) {
    problem.AddResidualBlock(new UnifiedReprojection(data.points[i], data.pixels[i]), nullptr,
                             params.data());
  }
  ceres::Solver::Summary summary;
  ceres::Solve(refit_options(), &problem, &summary);
  UnifiedFit fit{Camera(params),
                 {},
                 static_cast<int>(summary.iterations.size()),
                 summary.termination_type == ceres::CONVERGENCE};
  fit.residuals = residuals_of(fit.camera, data);
  return fit;
}

UnifiedFit fit_unified_free_frame(const Camera& start, const Correspondences& data,
                                  Rigid3d* model_from_sensor) {
  Camera::VecN params = start.params();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  ceres::Problem problem;
  problem.AddParameterBlock(rotation.coeffs().data(), 4, new ceres::EigenQuaternionManifold);
  for (size_t i = 0; i < data.points.size(); ++i) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<FramedReprojection, 2, Camera::N, 4, 3>(
            new FramedReprojection{data.points[i], data.pixels[i]}),
        nullptr, params.data(), rotation.coeffs().data(), translation.data());
  }
  ceres::Solver::Summary summary;
  // The floor to 1e-4 of itself: the cost's relative change to 1e-8 (the fit with the frame free
  // is 18 parameters by automatic differentiation, about 20 times the cost of the fixed one).
  ceres::Solve(refit_options(1e-8), &problem, &summary);
  *model_from_sensor = Rigid3d(rotation.normalized(), translation);
  UnifiedFit fit{Camera(params),
                 {},
                 static_cast<int>(summary.iterations.size()),
                 summary.termination_type == ceres::CONVERGENCE};
  Correspondences moved = data;
  for (Eigen::Vector3d& p : moved.points) p = *model_from_sensor * p;
  fit.residuals = residuals_of(fit.camera, moved);
  return fit;
}

}  // namespace omni3d::stages
