#pragma once
// Wheel odometry as the SLAM's motion prior (issue 23): the poses of the odometry's body by time,
// the pose of the low sensor in that body, and the noise of its frame-to-frame steps. StereoSlam
// predicts each frame's pose from it, follows it where vision fails, and ties consecutive
// keyframes by its relative motions in the bundle adjustments (RelativeMotion). Data only: the
// file is read by the pipelines layer (pipelines/odometry_file.h, read_odometry).
//
//   Odometry odo{poses, body_from_low, OdometryNoise{}};   // poses: an eval::Trajectory
//   RelativeMotion m;
//   if (odo.motion(t_a, t_b, &m)) { m.from = ka; m.to = kb; ... }
#include <Eigen/Core>
#include <string>

#include "omni3d/eval/trajectory.h"
#include "omni3d/model/rigid3.h"
#include "omni3d/slam/bundle_adjustment.h"

namespace omni3d {

// The error of a motion of distance d (metres, in the ground plane) turning by theta (radians),
// as the simulated wheel odometry of sim/trajectory.h draws it: distance std sigma_d sqrt(d),
// heading std sqrt(sigma_h,m^2 d + sigma_h,rad^2 |theta|), the lateral error the heading error
// makes over d (d sigma_heading / sqrt 3); height, roll and pitch out_of_plane_sigma_per_m sqrt(d)
// (metres, radians). Every std at least the floor (standing still is measured too).
struct OdometryNoise {
  double distance_sigma_per_m = 0.02;
  double heading_sigma_per_m = 0.01;
  double heading_sigma_per_rad = 0.02;
  double out_of_plane_sigma_per_m = 0.01;
  double floor_m = 0.001, floor_rad = 0.001;
  std::string invalid_reason() const;  // "" when every sigma is finite and >= 0, floors > 0
};

// The standard deviations of RelativeMotion::sigma for a motion of the body (from_body_to_body):
// forward (x), lateral (y), height (z) in metres, then roll, pitch, heading in radians.
Eigen::Matrix<double, 6, 1> odometry_sigma(const Rigid3d& body_motion, const OdometryNoise& noise);

struct Odometry {
  eval::Trajectory poses;  // world_from_body, time order
  Rigid3d body_from_low;
  OdometryNoise noise;

  bool empty() const { return poses.empty(); }
  // The body's pose at t, interpolated between the two poses around it (linear, slerp); false
  // outside the poses' times (1 us of slack at either end).
  bool world_from_body(double t, Rigid3d* out) const;
  // The motion from time a to time b as a factor (from, to left at -1); false when a or b is not
  // covered.
  bool motion(double a, double b, RelativeMotion* out) const;
};

// The low sensor's motion of `m` (low_a_from_low_b).
Rigid3d low_motion(const RelativeMotion& m);

}  // namespace omni3d
