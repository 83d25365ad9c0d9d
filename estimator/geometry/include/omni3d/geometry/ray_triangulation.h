#pragma once
// Triangulation of two rays that have their own origins (a non-central sensor: each pixel's ray
// starts on the mirror, PhysicalCamera::lift), in one frame.
//
//   const RayTriangulation t = triangulate_rays_midpoint(ray_low, transformed(low_from_high,
//   ray_high)); if (t.in_front()) use(t.point);
//
// The midpoint of the common perpendicular is the point that minimises the sum of squared
// distances to the two lines (least squares); depths are signed distances from each origin along
// its direction, as in triangulation.h.
#include <Eigen/Core>

#include "omni3d/model/rigid3.h"

namespace omni3d {

struct Ray3 {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit
};

// The ray in the frame `to_from_from` maps into.
Ray3 transformed(const Rigid3d& to_from_from, const Ray3& ray);

struct RayTriangulation {
  bool valid = false;  // false when the rays are (nearly) parallel
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double depth_a = 0.0, depth_b = 0.0;
  double gap_m = 0.0;  // the length of the common perpendicular (0 when the rays meet)

  bool in_front() const { return valid && depth_a > 0.0 && depth_b > 0.0; }
};

RayTriangulation triangulate_rays_midpoint(const Ray3& a, const Ray3& b);

}  // namespace omni3d
