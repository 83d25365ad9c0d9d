// Eq 7's corner residual with analytic Jacobians (reprojection_cost.h).
#include "omni3d/costs/reprojection_cost.h"

#include <utility>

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

bool board_corner_residual(const double* intrinsics, const double* rotation_xyzw,
                           const double* translation, const Eigen::Vector2d& observed_px,
                           const Eigen::Vector3d& point_in_board, double* residual,
                           UnifiedCamera<double>::Mat2N* d_intrinsics,
                           Eigen::Matrix<double, 2, 4>* d_rotation,
                           Eigen::Matrix<double, 2, 3>* d_translation) {
  using Camera = UnifiedCamera<double>;
  const Camera camera{Eigen::Map<const Camera::VecN>(intrinsics)};
  const Eigen::Map<const Eigen::Quaterniond> sensor_from_board_rotation(rotation_xyzw);
  const Eigen::Map<const Eigen::Vector3d> sensor_from_board_translation(translation);
  const Eigen::Vector3d point_in_sensor =
      sensor_from_board_rotation * point_in_board + sensor_from_board_translation;
  Eigen::Vector2d pixel;
  Camera::Mat23 d_pixel_d_point;
  const bool want_point = d_rotation || d_translation;
  if (!camera.project(point_in_sensor, &pixel, want_point ? &d_pixel_d_point : nullptr,
                      d_intrinsics)) {
    return false;
  }
  Eigen::Map<Eigen::Vector2d>{residual} = pixel - observed_px;
  if (d_rotation) {
    *d_rotation =
        d_pixel_d_point *
        rotated_point_d_quaternion(Eigen::Quaterniond(sensor_from_board_rotation), point_in_board);
  }
  if (d_translation) *d_translation = d_pixel_d_point;
  return true;
}

bool BoardReprojectionError::Evaluate(double const* const* parameters, double* residuals,
                                      double** jacobians) const {
  UnifiedCamera<double>::Mat2N d_intrinsics;
  Eigen::Matrix<double, 2, 4> d_rotation;
  Eigen::Matrix<double, 2, 3> d_translation;
  const bool want = jacobians != nullptr;
  if (!board_corner_residual(parameters[0], parameters[1], parameters[2], observed_px_,
                             point_in_board_, residuals,
                             want && jacobians[0] ? &d_intrinsics : nullptr,
                             want && jacobians[1] ? &d_rotation : nullptr,
                             want && jacobians[2] ? &d_translation : nullptr)) {
    return false;
  }
  if (!want) return true;
  using RowMajor2x11 = Eigen::Matrix<double, 2, 11, Eigen::RowMajor>;
  if (jacobians[0]) Eigen::Map<RowMajor2x11>{jacobians[0]} = d_intrinsics;
  if (jacobians[1])
    Eigen::Map<Eigen::Matrix<double, 2, 4, Eigen::RowMajor>>{jacobians[1]} = d_rotation;
  if (jacobians[2]) {
    Eigen::Map<Eigen::Matrix<double, 2, 3, Eigen::RowMajor>>{jacobians[2]} = d_translation;
  }
  return true;
}

BoardViewReprojectionError::BoardViewReprojectionError(std::vector<Eigen::Vector2d> observed_px,
                                                       std::vector<Eigen::Vector3d> points_in_board)
    : observed_px_(std::move(observed_px)), points_in_board_(std::move(points_in_board)) {
  set_num_residuals(2 * static_cast<int>(observed_px_.size()));
  mutable_parameter_block_sizes()->assign({UnifiedCamera<double>::N, 7});
}

bool BoardViewReprojectionError::Evaluate(double const* const* parameters, double* residuals,
                                          double** jacobians) const {
  UnifiedCamera<double>::Mat2N d_intrinsics;
  Eigen::Matrix<double, 2, 4> d_rotation;
  Eigen::Matrix<double, 2, 3> d_translation;
  const bool want_intrinsics = jacobians && jacobians[0];
  const bool want_pose = jacobians && jacobians[1];
  for (size_t k = 0; k < observed_px_.size(); ++k) {
    if (!board_corner_residual(
            parameters[0], parameters[1], parameters[1] + 4, observed_px_[k], points_in_board_[k],
            residuals + 2 * k, want_intrinsics ? &d_intrinsics : nullptr,
            want_pose ? &d_rotation : nullptr, want_pose ? &d_translation : nullptr)) {
      return false;
    }
    if (want_intrinsics) {
      Eigen::Map<Eigen::Matrix<double, 2, 11, Eigen::RowMajor>>{jacobians[0] + 22 * k} =
          d_intrinsics;
    }
    if (want_pose) {
      Eigen::Map<Eigen::Matrix<double, 2, 7, Eigen::RowMajor>> d_pose(jacobians[1] + 14 * k);
      d_pose.leftCols<4>() = d_rotation;
      d_pose.rightCols<3>() = d_translation;
    }
  }
  return true;
}

}  // namespace omni3d
