#pragma once
// The residual of a board corner seen by the high sensor of a rig, through the low sensor's
// board pose and the rig: pixel = P_high(high_from_low * low_from_board * point_in_board).
// (The low sensor's residual is calib's BoardReprojectionError.)
//
// Parameter blocks:
//   [0] high intrinsics, 11 values in the paper's order
//   [1] low_from_board rotation, Eigen quaternion storage (x, y, z, w)
//   [2] low_from_board translation, metres
//   [3] high_from_low rotation, Eigen quaternion storage (x, y, z, w)
//   [4] high_from_low translation, metres
// Residuals: 2, pixels (u, v).
#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "omni3d/costs/reprojection_cost.h"

namespace omni3d {

struct StereoBoardReprojectionError {
  StereoBoardReprojectionError(const Eigen::Vector2d& observed_px,
                               const Eigen::Vector3d& point_in_board)
      : observed_px_(observed_px), point_in_board_(point_in_board) {}

  template <typename T>
  bool operator()(const T* intrinsics, const T* board_rotation, const T* board_translation,
                  const T* rig_rotation, const T* rig_translation, T* residuals) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Eigen::Quaternion<T>> low_from_board_q(board_rotation);
    const Eigen::Map<const Vec3> low_from_board_t(board_translation);
    const Eigen::Map<const Eigen::Quaternion<T>> high_from_low_q(rig_rotation);
    const Eigen::Map<const Vec3> high_from_low_t(rig_translation);
    const Vec3 point_in_low = low_from_board_q * point_in_board_.cast<T>() + low_from_board_t;
    const Vec3 point_in_high = high_from_low_q * point_in_low + high_from_low_t;
    return unified_pixel_residual(intrinsics, point_in_high, observed_px_, residuals);
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& observed_px,
                                     const Eigen::Vector3d& point_in_board) {
    return new ceres::AutoDiffCostFunction<StereoBoardReprojectionError, 2, 11, 4, 3, 4, 3>(
        new StereoBoardReprojectionError(observed_px, point_in_board));
  }

 private:
  Eigen::Vector2d observed_px_;
  Eigen::Vector3d point_in_board_;
};

}  // namespace omni3d
