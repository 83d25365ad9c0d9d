#pragma once
// Ceres residuals of the physical (non-central) model (model/physical_camera.h): the observed
// pixel minus the projection of a point, for the physical calibration (the model and a board
// pose free) and for what uses a calibrated model (stereo/physical_stereo.h and the SLAM's
// bundle adjustment, slam/bundle_adjustment.h: the model held).
//
//   PhysicalCornerError{point_in_board, observed_px, rim}(model, pose [qx qy qz qw tx ty tz], r)
//   physical_pixel_residual(camera, point_in_sensor, observed_px, r)
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "omni3d/model/physical_camera.h"

namespace omni3d {

// The model without its rim: the refinements that hold a calibrated model project through the
// whole hyperboloid, so that a step that moves a point past the rim is not rejected (the rim
// bounds what is seen, not the geometry).
inline PhysicalCamera<double> without_rim(const PhysicalCamera<double>& camera) {
  return PhysicalCamera<double>(camera.params(), 1e3 * camera.rim_radius());
}

// residuals = P(point) - observed; false when the point does not project (Ceres rejects the step).
template <typename T>
bool physical_pixel_residual(const PhysicalCamera<T>& camera,
                             const Eigen::Matrix<T, 3, 1>& point_in_sensor,
                             const Eigen::Vector2d& observed_px, T* residuals) {
  Eigen::Matrix<T, 2, 1> pixel;
  if (!camera.project(point_in_sensor, &pixel)) return false;
  residuals[0] = pixel[0] - T(observed_px[0]);
  residuals[1] = pixel[1] - T(observed_px[1]);
  return true;
}

// A pose block [qx qy qz qw tx ty tz] applied to a point.
template <typename T>
Eigen::Matrix<T, 3, 1> apply_pose_block(const T* pose, const Eigen::Matrix<T, 3, 1>& point) {
  const Eigen::Quaternion<T> rotation(pose[3], pose[0], pose[1], pose[2]);
  return rotation * point + Eigen::Matrix<T, 3, 1>(pose[4], pose[5], pose[6]);
}

// Observed corner minus the physical projection of its board point.
struct PhysicalCornerError {
  Eigen::Vector3d point_in_board;
  Eigen::Vector2d observed_px;
  double rim_radius;

  template <typename T>
  bool operator()(const T* model, const T* pose, T* residuals) const {
    const PhysicalCamera<T> camera(Eigen::Matrix<T, physical::kParams, 1>(model), rim_radius);
    return physical_pixel_residual(
        camera, apply_pose_block(pose, Eigen::Matrix<T, 3, 1>(point_in_board.cast<T>())),
        observed_px, residuals);
  }
};

}  // namespace omni3d
