#include "omni3d/geometry/ray_triangulation.h"

#include <cmath>

namespace omni3d {

Ray3 transformed(const Rigid3d& to_from_from, const Ray3& ray) {
  return {to_from_from * ray.origin, to_from_from.rotation * ray.direction};
}

RayTriangulation triangulate_rays_midpoint(const Ray3& a, const Ray3& b) {
  // Points a.o + s a.d and b.o + t b.d closest to each other: the normal equations of
  // min |a.o + s a.d - b.o - t b.d|^2 in (s, t).
  RayTriangulation out;
  const Eigen::Vector3d w = a.origin - b.origin;
  const double ab = a.direction.dot(b.direction);
  const double aa = a.direction.squaredNorm(), bb = b.direction.squaredNorm();
  const double det = aa * bb - ab * ab;
  if (!(det > 1e-14 * aa * bb)) return out;
  const double aw = a.direction.dot(w), bw = b.direction.dot(w);
  const double s = (ab * bw - bb * aw) / det;
  const double t = (aa * bw - ab * aw) / det;
  const Eigen::Vector3d on_a = a.origin + s * a.direction;
  const Eigen::Vector3d on_b = b.origin + t * b.direction;
  out.valid = std::isfinite(s) && std::isfinite(t);
  out.point = 0.5 * (on_a + on_b);
  out.depth_a = s * std::sqrt(aa);
  out.depth_b = t * std::sqrt(bb);
  out.gap_m = (on_a - on_b).norm();
  return out;
}

}  // namespace omni3d
