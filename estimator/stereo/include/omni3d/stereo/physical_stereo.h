#pragma once
// The two sensors of a rig with the physical (non-central) model (issue 25 part 3): every pixel's
// ray has its own origin on the mirror (PhysicalCamera::lift).
//
//   - estimate_board_pose_physical: a board's pose in one sensor from its corners, OpenGV's UPnP
//     for non-central cameras on the lifted rays (each ray its own camera), then Ceres on the
//     corners' reprojection error through the physical model;
//   - calibrate_stereo_physical: the relative pose of the sensors from boards seen by both, the
//     two physical models held as their mono calibrations gave them: board poses in each sensor,
//     absolute orientation over every corner (eqs 8-9), then the joint Ceres refinement of every
//     board pose and high_from_low on the pixel reprojection error in both images, with the
//     standard deviation of high_from_low's translation (given the two models: their own
//     calibrations' uncertainty is not propagated, so it understates the error: on
//     scenarios/model/physical_triangulation.yaml 0.005 mm against errors of 0.016-0.076 mm);
//   - triangulate_physical: a pair of pixels to the 3-D point: the midpoint of the two lifted rays
//     (geometry/ray_triangulation.h), then Ceres on the point's reprojection error in both images.
//
//   PhysicalStereoReport r = calibrate_stereo_physical(low_model, high_model, views);
//   PhysicalPoint p = triangulate_physical(r.rig, px_low, px_high);
//   if (p.ok) use(p.refined_in_low);
#include <Eigen/Core>
#include <string>
#include <vector>

#include "omni3d/model/physical_camera.h"
#include "omni3d/model/physical_rig.h"
#include "omni3d/model/rigid3.h"
#include "omni3d/stereo/stereo_calibration.h"

namespace omni3d {

// Throws EstimationError when fewer than 6 corners lift to rays or no pose is found.
Rigid3d estimate_board_pose_physical(const PhysicalCamera<double>& camera,
                                     const std::vector<Eigen::Vector2d>& corners_px,
                                     const std::vector<Eigen::Vector3d>& board_points);

struct PhysicalStereoReport {
  PhysicalRig rig;
  Rigid3d closed_form_high_from_low;
  double closed_form_rms_m = 0.0;       // eq 9's residual over the corners
  std::vector<Rigid3d> low_from_board;  // per view
  double rms_px_low = 0.0, rms_px_high = 0.0, rms_px = 0.0;
  int iterations = 0;
  bool covariance_ok = false;
  Eigen::Vector3d translation_std_m = Eigen::Vector3d::Constant(NAN);
  double baseline_std_m = NAN;

  std::string brief() const;
};

// Views as calibrate_stereo's, in board order in both images (an order_ambiguous view is an
// EstimationError: resolve it first, board_order.h). Throws EstimationError for no views,
// mismatched sizes, a board pose that cannot be estimated or a failed refinement.
PhysicalStereoReport calibrate_stereo_physical(const PhysicalCamera<double>& low,
                                               const PhysicalCamera<double>& high,
                                               const std::vector<StereoView>& views);

struct PhysicalPoint {
  bool ok = false;  // both pixels lift, the rays meet in front of both mirrors, the refinement ran
  Eigen::Vector3d midpoint_in_low = Eigen::Vector3d::Zero();
  Eigen::Vector3d refined_in_low = Eigen::Vector3d::Zero();
  double rms_px = 0.0;  // of the refined point in both images
};

PhysicalPoint triangulate_physical(const PhysicalRig& rig, const Eigen::Vector2d& px_low,
                                   const Eigen::Vector2d& px_high);

}  // namespace omni3d
