#pragma once
// Triangulation of a pair of bearings seen by two central sensors of known relative pose.
//
//   Triangulation t = triangulate_optimal_angular(rig.high_from_low, bearing_low, bearing_high);
//   if (t.valid && t.in_front()) use(t.point_in_a);    // a = the low sensor here
//
// Depths are signed distances along each bearing: on the sphere every direction is a bearing,
// so a point "behind" a ray is a wrong (e.g. mirrored) solution, not an invisible one.
#include <Eigen/Core>

#include "omni3d/model/rigid3.h"

namespace omni3d {

struct Triangulation {
  bool valid = false;  // false when the rays are (nearly) parallel
  Eigen::Vector3d point_in_a = Eigen::Vector3d::Zero();
  double depth_a = 0.0;          // signed, along the (corrected) bearing in a
  double depth_b = 0.0;          // signed, along the (corrected) bearing in b
  double angular_error_a = 0.0;  // radians between the point and the measured bearing
  double angular_error_b = 0.0;

  bool in_front() const { return valid && depth_a > 0.0 && depth_b > 0.0; }
};

// The midpoint of the common perpendicular of the two rays. Throws EstimationError for a zero
// baseline.
Triangulation triangulate_midpoint(const Rigid3d& b_from_a, const Eigen::Vector3d& bearing_in_a,
                                   const Eigen::Vector3d& bearing_in_b);

// Optimal in the sum of squared angular errors: the point lies on the epipolar plane (through
// both centres) that minimises asin(|n.f_a|)^2 + asin(|n.f_b|)^2; the bearings corrected onto it
// intersect exactly. The plane is found in closed form for the sum of squared sines (the smallest
// eigenvector of a 2x2 matrix, as in Lee & Civera 2019) and refined by Newton's method on its
// one angle. Throws EstimationError for a zero baseline.
Triangulation triangulate_optimal_angular(const Rigid3d& b_from_a,
                                          const Eigen::Vector3d& bearing_in_a,
                                          const Eigen::Vector3d& bearing_in_b);

}  // namespace omni3d
