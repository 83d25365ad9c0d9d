// Eq 7's corner residual with analytic Jacobians (reprojection_cost.h).
#include "omni3d/calib/reprojection_cost.h"

namespace omni3d {
namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

Eigen::Matrix<double, 3, 4> rotated_point_d_quaternion(const Eigen::Quaterniond& q,
                                                       const Eigen::Vector3d& p) {
  const Eigen::Vector3d u = q.vec();
  Eigen::Matrix<double, 3, 4> d;
  // d/du of 2 w (u x p) = -2 w [p]x; of 2 u x (u x p) = 2 (u (u.p) - p (u.u)): 2 (u p^T +
  // (u.p) I - 2 p u^T).
  d.leftCols<3>() =
      -2.0 * q.w() * cross_matrix(p) +
      2.0 * (u * p.transpose() + u.dot(p) * Eigen::Matrix3d::Identity() - 2.0 * p * u.transpose());
  d.col(3) = 2.0 * u.cross(p);
  return d;
}

bool BoardReprojectionError::Evaluate(double const* const* parameters, double* residuals,
                                      double** jacobians) const {
  using Camera = UnifiedCamera<double>;
  const Camera camera{Eigen::Map<const Camera::VecN>(parameters[0])};
  const Eigen::Map<const Eigen::Quaterniond> sensor_from_board_rotation(parameters[1]);
  const Eigen::Map<const Eigen::Vector3d> sensor_from_board_translation(parameters[2]);
  const Eigen::Vector3d point_in_sensor =
      sensor_from_board_rotation * point_in_board_ + sensor_from_board_translation;
  Eigen::Vector2d pixel;
  Camera::Mat23 d_pixel_d_point;
  Camera::Mat2N d_pixel_d_params;
  const bool want_point = jacobians && (jacobians[1] || jacobians[2]);
  const bool want_params = jacobians && jacobians[0];
  if (!camera.project(point_in_sensor, &pixel, want_point ? &d_pixel_d_point : nullptr,
                      want_params ? &d_pixel_d_params : nullptr)) {
    return false;
  }
  Eigen::Map<Eigen::Vector2d> residual(residuals);
  residual = pixel - observed_px_;
  if (!jacobians) return true;
  if (jacobians[0]) {
    Eigen::Map<Eigen::Matrix<double, 2, 11, Eigen::RowMajor>> d_params(jacobians[0]);
    d_params = d_pixel_d_params;
  }
  if (jacobians[1]) {
    Eigen::Map<Eigen::Matrix<double, 2, 4, Eigen::RowMajor>> d_rotation(jacobians[1]);
    d_rotation =
        d_pixel_d_point *
        rotated_point_d_quaternion(Eigen::Quaterniond(sensor_from_board_rotation), point_in_board_);
  }
  if (jacobians[2]) {
    Eigen::Map<Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> d_translation(jacobians[2]);
    d_translation = d_pixel_d_point;
  }
  return true;
}

}  // namespace omni3d
