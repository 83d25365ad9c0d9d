#pragma once
// The residual of paper eq 7: observed corner pixel minus the projection of the board point
// through the unified model, for one corner of one view.
//
// Parameter blocks:
//   [0] intrinsics, 11 values in the paper's order [xi, k1..k5, alpha, gamma_u, gamma_v, u0, v0]
//   [1] sensor_from_board rotation, Eigen quaternion storage (x, y, z, w), on
//       ceres::EigenQuaternionManifold
//   [2] sensor_from_board translation (x, y, z), metres
// Residuals: 2, pixels (u, v).
//
// BoardReprojectionError has analytic Jacobians (UnifiedCamera::project's, chained through the
// rotation): calibration evaluates it for every corner of every view at every iteration, where
// automatic differentiation over 18 parameters was the largest cost (issue 12's calib_bench).
// tests/costs/reprojection_cost_test.cpp checks them against numeric differentiation.
#include <ceres/cost_function.h>
#include <ceres/sized_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "omni3d/model/unified_camera.h"

namespace omni3d {

// Observed pixel minus the unified projection (eqs 2-6) of a point in the sensor frame; false
// when the point does not project. Shared by the automatically differentiated corner residuals
// (stereo, bundle adjustment).
template <typename T>
bool unified_pixel_residual(const T* intrinsics, const Eigen::Matrix<T, 3, 1>& point_in_sensor,
                            const Eigen::Vector2d& observed_px, T* residuals) {
  const UnifiedCamera<T> camera{Eigen::Matrix<T, 11, 1>(intrinsics)};
  Eigen::Matrix<T, 2, 1> pixel;
  if (!camera.project(point_in_sensor, &pixel)) return false;
  residuals[0] = pixel[0] - T(observed_px[0]);
  residuals[1] = pixel[1] - T(observed_px[1]);
  return true;
}

// Parameter blocks [1] and [2] of one board pose. Keep a problem's poses in ONE vector of these:
// ceres::Covariance orders parameter blocks by their addresses, so blocks spread over separately
// allocated buffers would order by the heap's history and change the last digits of standard
// deviations from run to run.
struct PoseBlock {
  Eigen::Quaterniond rotation;  // coeffs() storage x, y, z, w
  Eigen::Vector3d translation;
};

// d (q * p) / d (x, y, z, w) for a unit quaternion q in Eigen's storage order, of Eigen's
// rotation formula q * p = p + 2 w (u x p) + 2 u x (u x p), u = (x, y, z).
Eigen::Matrix<double, 3, 4> rotated_point_d_quaternion(const Eigen::Quaterniond& q,
                                                       const Eigen::Vector3d& p);

// One corner's residual (observed_px minus the projection of point_in_board through the
// intrinsics and the pose) and, for the non-null ones, its Jacobians with respect to the
// intrinsics, the rotation's (x, y, z, w) and the translation; false when the point does not
// project. The two cost functions below lay these out in their parameter blocks.
bool board_corner_residual(const double* intrinsics, const double* rotation_xyzw,
                           const double* translation, const Eigen::Vector2d& observed_px,
                           const Eigen::Vector3d& point_in_board, double* residual,
                           UnifiedCamera<double>::Mat2N* d_intrinsics,
                           Eigen::Matrix<double, 2, 4>* d_rotation,
                           Eigen::Matrix<double, 2, 3>* d_translation);

class BoardReprojectionError : public ceres::SizedCostFunction<2, 11, 4, 3> {
 public:
  BoardReprojectionError(const Eigen::Vector2d& observed_px, const Eigen::Vector3d& point_in_board)
      : observed_px_(observed_px), point_in_board_(point_in_board) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  static ceres::CostFunction* Create(const Eigen::Vector2d& observed_px,
                                     const Eigen::Vector3d& point_in_board) {
    return new BoardReprojectionError(observed_px, point_in_board);
  }

 private:
  Eigen::Vector2d observed_px_;
  Eigen::Vector3d point_in_board_;
};

// The residuals of several corners of one view (2 per corner, in order) with the pose in ONE
// parameter block [qx qy qz qw tx ty tz] (on ceres::ProductManifold<EigenQuaternionManifold,
// EuclideanManifold<3>>): calibration's residual blocks. With the rotation and the translation
// of a view in two blocks, both sit in the same residuals, so a Schur solver can eliminate only
// one of them per view and keeps the other (3 per view) in its reduced system; as one block,
// every pose is eliminated and only the intrinsics remain. A whole view per residual block also
// spares Ceres its per-block work (a Huber loss needs one corner per block: it applies to a
// block's squared norm).
class BoardViewReprojectionError : public ceres::CostFunction {
 public:
  BoardViewReprojectionError(std::vector<Eigen::Vector2d> observed_px,
                             std::vector<Eigen::Vector3d> points_in_board);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::vector<Eigen::Vector2d> observed_px_;
  std::vector<Eigen::Vector3d> points_in_board_;
};

}  // namespace omni3d
