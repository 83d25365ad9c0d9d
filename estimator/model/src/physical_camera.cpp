#include "omni3d/model/physical_camera.h"

#include <cmath>

namespace omni3d::physical {

const std::array<const char*, kParams>& names() {
  static const std::array<const char*, kParams> kNames = {
      "a",    "b",        "fx",       "fy",       "cx",     "cy",     "k1",    "k2",
      "skew", "offset_x", "offset_y", "offset_z", "tilt_x", "tilt_y", "tilt_z"};
  return kNames;
}

namespace {

// The 2x2 Jacobian of reflection_condition with respect to (x, y) by central differences (its
// accuracy sets Newton's rate and the derivatives' accuracy, not the solution's).
Eigen::Matrix2d condition_jacobian(const Eigen::Vector3d& centre, const Eigen::Vector3d& point,
                                   double a, double b, const Eigen::Vector2d& xy) {
  const double h = 1e-6 * b;
  Eigen::Matrix2d jacobian;
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector2d plus = xy, minus = xy;
    plus[k] += h;
    minus[k] -= h;
    jacobian.col(k) = (reflection_condition<double>(centre, point, a, b, plus.x(), plus.y()) -
                       reflection_condition<double>(centre, point, a, b, minus.x(), minus.y())) /
                      (2.0 * h);
  }
  return jacobian;
}

// Both the camera centre and the point must lie on the mirror's reflecting side of its tangent
// plane at the solution, inside the rim.
bool seen_at(const Eigen::Vector3d& centre, const Eigen::Vector3d& point, double a, double b,
             double rim, const Eigen::Vector2d& xy) {
  if (xy.squaredNorm() > rim * rim) return false;
  double zx, zy;
  const Eigen::Vector3d m(xy.x(), xy.y(), surface_z(a, b, xy.x(), xy.y(), &zx, &zy));
  const Eigen::Vector3d normal(-zx, -zy, 1.0);
  return (centre - m).dot(normal) > 0.0 && (point - m).dot(normal) > 0.0;
}

}  // namespace

bool solve_reflection_point(const Eigen::Vector3d& centre, const Eigen::Vector3d& point, double a,
                            double b, double rim, Eigen::Vector2d* xy, Eigen::Matrix2d* jacobian) {
  if (!centre.allFinite() || !point.allFinite() || !(point.norm() > 0.0)) return false;
  // The central solution: the mirror point on the ray from F toward the point (any radius: the
  // rim is checked at the solution).
  const CatadioptricSensor unbounded(HyperbolicMirror{a, b, 1e3 * rim}, PinholeCamera{}, Rigid3d());
  const std::optional<MirrorHit> central =
      unbounded.intersect(Eigen::Vector3d::Zero(), point.normalized());
  if (!central) return false;
  Eigen::Vector2d estimate = central->point.head<2>();
  Eigen::Matrix2d jac;
  bool converged = false;
  for (int iteration = 0; iteration < 50 && !converged; ++iteration) {
    const Eigen::Vector2d f =
        reflection_condition<double>(centre, point, a, b, estimate.x(), estimate.y());
    jac = condition_jacobian(centre, point, a, b, estimate);
    if (!(std::abs(jac.determinant()) > 1e-300)) return false;
    const Eigen::Vector2d step = jac.inverse() * f;
    estimate -= step;
    if (!estimate.allFinite() || estimate.norm() > 10.0 * rim) return false;
    converged = step.norm() <= 1e-14 * b;
  }
  const Eigen::Vector2d f =
      reflection_condition<double>(centre, point, a, b, estimate.x(), estimate.y());
  if (!converged || !(f.norm() < 1e-12) || !seen_at(centre, point, a, b, rim, estimate)) {
    return false;
  }
  *xy = estimate;
  *jacobian = condition_jacobian(centre, point, a, b, estimate);
  return true;
}

}  // namespace omni3d::physical
