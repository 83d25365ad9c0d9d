#include "omni3d/geometry/triangulation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "omni3d/io/error.h"

namespace omni3d {
namespace {

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The centre of b expressed in a; throws for a zero baseline.
Eigen::Vector3d centre_b_in_a(const Rigid3d& b_from_a) {
  Eigen::Vector3d centre = -(b_from_a.rotation.conjugate() * b_from_a.translation);
  if (!(centre.norm() > 1e-12)) {
    throw EstimationError("triangulation: zero baseline between the two sensors");
  }
  return centre;
}

// Closest points of the rays lambda_a f_a (from the origin) and c + lambda_b f_b (unit f):
// the 2x2 normal equations of min |lambda_a f_a - c - lambda_b f_b|^2.
Triangulation intersect_rays(const Eigen::Vector3d& c, const Eigen::Vector3d& f_a,
                             const Eigen::Vector3d& f_b) {
  Triangulation result;
  const double cos_ab = f_a.dot(f_b);
  const double det = 1.0 - cos_ab * cos_ab;
  if (!(det > 1e-14)) return result;
  const double ca = f_a.dot(c), cb = f_b.dot(c);
  result.depth_a = (ca - cos_ab * cb) / det;
  result.depth_b = (cos_ab * ca - cb) / det;
  result.point_in_a = 0.5 * (result.depth_a * f_a + c + result.depth_b * f_b);
  result.valid = std::isfinite(result.point_in_a.squaredNorm());
  return result;
}

void set_angular_errors(const Eigen::Vector3d& c, const Eigen::Vector3d& f_a,
                        const Eigen::Vector3d& f_b, Triangulation* t) {
  if (!t->valid) return;
  t->angular_error_a = angle_between(t->point_in_a, f_a);
  t->angular_error_b = angle_between(t->point_in_a - c, f_b);
}

// asin(x)^2 and its first two derivatives in x.
struct AsinSquared {
  double value, d1, d2;
  explicit AsinSquared(double x) {
    const double s = std::asin(std::clamp(x, -1.0, 1.0));
    const double one_minus = std::max(1.0 - x * x, 1e-300);
    value = s * s;
    d1 = 2.0 * s / std::sqrt(one_minus);
    d2 = 2.0 / one_minus + 2.0 * x * s / (one_minus * std::sqrt(one_minus));
  }
};

}  // namespace

Triangulation triangulate_midpoint(const Rigid3d& b_from_a, const Eigen::Vector3d& bearing_in_a,
                                   const Eigen::Vector3d& bearing_in_b) {
  const Eigen::Vector3d c = centre_b_in_a(b_from_a);
  const Eigen::Vector3d f_a = bearing_in_a.normalized();
  const Eigen::Vector3d f_b = b_from_a.rotation.conjugate() * bearing_in_b.normalized();
  Triangulation t = intersect_rays(c, f_a, f_b);
  set_angular_errors(c, f_a, f_b, &t);
  return t;
}

Triangulation triangulate_optimal_angular(const Rigid3d& b_from_a,
                                          const Eigen::Vector3d& bearing_in_a,
                                          const Eigen::Vector3d& bearing_in_b) {
  const Eigen::Vector3d c = centre_b_in_a(b_from_a);
  const Eigen::Vector3d f_a = bearing_in_a.normalized();
  const Eigen::Vector3d f_b = b_from_a.rotation.conjugate() * bearing_in_b.normalized();
  // The pencil of epipolar planes: normals n(theta) = cos(theta) b1 + sin(theta) b2, both
  // perpendicular to the baseline.
  const Eigen::Vector3d u = c.normalized();
  const Eigen::Vector3d b1 = u.unitOrthogonal();
  const Eigen::Vector3d b2 = u.cross(b1);
  const Eigen::Vector2d pa(b1.dot(f_a), b2.dot(f_a)), pb(b1.dot(f_b), b2.dot(f_b));
  // Sum of squared sines = n2^T M n2: its minimiser is M's smallest eigenvector (closed form).
  const Eigen::Matrix2d m = pa * pa.transpose() + pb * pb.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(m);
  const Eigen::Vector2d n2 = eig.eigenvectors().col(0);
  double theta = std::atan2(n2.y(), n2.x());
  // Newton on the true angular cost asin(a)^2 + asin(b)^2, a = n.f_a, b = n.f_b (a'' = -a).
  auto cost = [&](double th, double* d1, double* d2) {
    const Eigen::Vector2d n(std::cos(th), std::sin(th)), dn(-std::sin(th), std::cos(th));
    double value = 0.0;
    *d1 = *d2 = 0.0;
    for (const Eigen::Vector2d* p : {&pa, &pb}) {
      const double a = n.dot(*p), da = dn.dot(*p);
      const AsinSquared h(a);
      value += h.value;
      *d1 += h.d1 * da;
      *d2 += h.d2 * da * da - h.d1 * a;
    }
    return value;
  };
  double d1, d2;
  double current = cost(theta, &d1, &d2);
  for (int iteration = 0; iteration < 10 && d2 > 0.0; ++iteration) {
    const double next_theta = theta - d1 / d2;
    double nd1, nd2;
    const double next = cost(next_theta, &nd1, &nd2);
    if (!(next < current)) break;
    theta = next_theta;
    current = next;
    d1 = nd1;
    d2 = nd2;
  }
  const Eigen::Vector3d n = std::cos(theta) * b1 + std::sin(theta) * b2;
  const Eigen::Vector3d corrected_a = (f_a - n.dot(f_a) * n).normalized();
  const Eigen::Vector3d corrected_b = (f_b - n.dot(f_b) * n).normalized();
  Triangulation t = intersect_rays(c, corrected_a, corrected_b);
  set_angular_errors(c, f_a, f_b, &t);
  return t;
}

}  // namespace omni3d
