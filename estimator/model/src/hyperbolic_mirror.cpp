#include "omni3d/model/hyperbolic_mirror.h"

#include <cmath>
#include <limits>
#include <utility>

namespace omni3d {

double HyperbolicMirror::e() const { return std::sqrt(a * a + b * b); }

double HyperbolicMirror::xi() const { return d() / std::sqrt(d() * d() + 4.0 * p() * p()); }

double HyperbolicMirror::gamma(double focal_px) const {
  return 2.0 * p() * focal_px / std::sqrt(d() * d() + 4.0 * p() * p());
}

double HyperbolicMirror::surface_z(double r) const {
  return e() - a * std::sqrt(1.0 + r * r / (b * b));
}

std::string HyperbolicMirror::invalid_reason() const {
  if (!(std::isfinite(a) && a > 0)) return "mirror a must be > 0";
  if (!(std::isfinite(b) && b > 0)) return "mirror b must be > 0";
  if (!(std::isfinite(rim_radius) && rim_radius > 0)) return "mirror rim_radius must be > 0";
  return "";
}

bool PinholeCamera::project(const Eigen::Vector3d& point_in_camera, Eigen::Vector2d* pixel) const {
  if (!(point_in_camera.z() > 1e-12)) return false;
  const double x = point_in_camera.x() / point_in_camera.z();
  const double y = point_in_camera.y() / point_in_camera.z();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + k1 * r2 + k2 * r2 * r2;
  *pixel = Eigen::Vector2d(fx * x * radial + cx, fy * y * radial + cy);
  return true;
}

Eigen::Vector3d PinholeCamera::ray(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d md((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);
  Eigen::Vector2d m = md;
  if (k1 != 0.0 || k2 != 0.0) {
    // Newton on the radius: rd = r (1 + k1 r^2 + k2 r^4).
    const double rd = md.norm();
    double r = rd;
    for (int i = 0; i < 30 && rd > 0; ++i) {
      const double f = r * (1.0 + k1 * r * r + k2 * r * r * r * r) - rd;
      const double df = 1.0 + 3.0 * k1 * r * r + 5.0 * k2 * r * r * r * r;
      const double step = f / df;
      r -= step;
      if (std::abs(step) < 1e-15) break;
    }
    if (rd > 0) m = md * (r / rd);
  }
  return Eigen::Vector3d(m.x(), m.y(), 1.0).normalized();
}

std::string PinholeCamera::invalid_reason() const {
  if (!(fx > 0 && fy > 0 && std::isfinite(fx) && std::isfinite(fy))) {
    return "camera focal lengths must be > 0";
  }
  if (width <= 0 || height <= 0) return "camera resolution must be > 0";
  if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(k1) || !std::isfinite(k2)) {
    return "camera parameters must be finite";
  }
  return "";
}

CatadioptricSensor::CatadioptricSensor(HyperbolicMirror mirror, PinholeCamera camera,
                                       Rigid3d sensor_from_camera)
    : mirror_(mirror), camera_(camera), sensor_from_camera_(std::move(sensor_from_camera)) {}

Rigid3d CatadioptricSensor::nominal_placement(const HyperbolicMirror& mirror) {
  // Camera axes in the sensor frame: x_c = x_s, y_c = -y_s, z_c = -z_s (180 degrees about x).
  const Eigen::Quaterniond sensor_from_camera_rotation(0.0, 1.0, 0.0, 0.0);
  return Rigid3d(sensor_from_camera_rotation, Eigen::Vector3d(0.0, 0.0, mirror.d()));
}

UnifiedCamera<double> CatadioptricSensor::unified_camera() const {
  const double gamma_u = mirror_.gamma(camera_.fx);
  return UnifiedCamera<double>::ideal(mirror_.xi(), gamma_u, -gamma_u * camera_.fy / camera_.fx,
                                      camera_.cx, camera_.cy);
}

std::optional<MirrorHit> CatadioptricSensor::intersect(const Eigen::Vector3d& origin,
                                                       const Eigen::Vector3d& direction) const {
  const double a2 = mirror_.a * mirror_.a, b2 = mirror_.b * mirror_.b, e = mirror_.e();
  const Eigen::Vector3d c = origin - Eigen::Vector3d(0, 0, e);  // hyperboloid centre at origin
  const Eigen::Vector3d& d = direction;
  const double qa = d.z() * d.z() / a2 - (d.x() * d.x() + d.y() * d.y()) / b2;
  const double qb = 2.0 * (c.z() * d.z() / a2 - (c.x() * d.x() + c.y() * d.y()) / b2);
  const double qc = c.z() * c.z() / a2 - (c.x() * c.x() + c.y() * c.y()) / b2 - 1.0;
  double roots[2];
  int count = 0;
  if (std::abs(qa) < 1e-14 * (std::abs(qb) + std::abs(qc) + 1e-300)) {
    if (qb != 0.0) roots[count++] = -qc / qb;
  } else {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0) return std::nullopt;
    // Numerically stable roots.
    const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
    roots[count++] = q / qa;
    if (q != 0.0) roots[count++] = qc / q;
  }
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) {
    const double t = roots[i];
    if (!(t > 1e-12) || t >= best) continue;
    const Eigen::Vector3d p = origin + t * d;
    if (p.z() - e >= 0.0) continue;  // the other sheet
    if (p.x() * p.x() + p.y() * p.y() > mirror_.rim_radius * mirror_.rim_radius) continue;
    best = t;
  }
  if (!std::isfinite(best)) return std::nullopt;
  MirrorHit hit;
  hit.point = origin + best * d;
  // Gradient of g = (z-e)^2/a^2 - r^2/b^2 - 1, negated so that it faces the camera (+z side).
  hit.normal = Eigen::Vector3d(2.0 * hit.point.x() / b2, 2.0 * hit.point.y() / b2,
                               -2.0 * (hit.point.z() - e) / a2)
                   .normalized();
  const Eigen::Vector3d unit = d.normalized();
  hit.reflected = (unit - 2.0 * unit.dot(hit.normal) * hit.normal).normalized();
  return hit;
}

std::optional<MirrorHit> CatadioptricSensor::pixel_to_reflected_ray(
    const Eigen::Vector2d& pixel) const {
  const Eigen::Vector3d direction = sensor_from_camera_.rotation * camera_.ray(pixel);
  auto hit = intersect(camera_centre(), direction);
  if (!hit || direction.dot(hit->normal) >= 0.0) return std::nullopt;  // seen from behind
  return hit;
}

bool CatadioptricSensor::project_exact(const Eigen::Vector3d& point_in_sensor,
                                       Eigen::Vector2d* pixel) const {
  // Start from the single-viewpoint solution: the mirror point on the ray from F to the point.
  auto central = intersect(Eigen::Vector3d::Zero(), point_in_sensor.normalized());
  if (!central) return false;
  Eigen::Vector2d p;
  if (!camera_.project(sensor_from_camera_.inverse() * central->point, &p)) return false;

  // Gauss-Newton on the pixel: the reflected ray must point at the point.
  auto residual = [&](const Eigen::Vector2d& q, Eigen::Vector3d* r) {
    auto hit = pixel_to_reflected_ray(q);
    if (!hit) return false;
    *r = hit->reflected - (point_in_sensor - hit->point).normalized();
    return true;
  };
  Eigen::Vector3d r;
  if (!residual(p, &r)) return false;
  for (int iteration = 0; iteration < 40 && r.norm() > 1e-15; ++iteration) {
    Eigen::Matrix<double, 3, 2> jac;
    const double h = 1e-4;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d plus = p, minus = p;
      plus[k] += h;
      minus[k] -= h;
      Eigen::Vector3d rp, rm;
      if (!residual(plus, &rp) || !residual(minus, &rm)) return false;
      jac.col(k) = (rp - rm) / (2.0 * h);
    }
    const Eigen::Vector2d step = -(jac.transpose() * jac).ldlt().solve(jac.transpose() * r);
    p += step;
    if (!residual(p, &r)) return false;
    if (step.norm() < 1e-12) break;
  }
  if (r.norm() > 1e-9) return false;
  auto hit = pixel_to_reflected_ray(p);
  if (!hit || hit->reflected.dot(point_in_sensor - hit->point) <= 0.0) return false;
  *pixel = p;
  return true;
}

double CatadioptricSensor::rim_image_radius_px() const {
  const int kSamples = 64;
  const double z = mirror_.surface_z(mirror_.rim_radius);
  Eigen::Vector2d pixels[kSamples];
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (int i = 0; i < kSamples; ++i) {
    const double phi = 2.0 * M_PI * i / kSamples;
    const Eigen::Vector3d rim(mirror_.rim_radius * std::cos(phi),
                              mirror_.rim_radius * std::sin(phi), z);
    if (!camera_.project(sensor_from_camera_.inverse() * rim, &pixels[i])) return 0.0;
    centre += pixels[i] / kSamples;
  }
  double radius = 0.0;
  for (const auto& px : pixels) radius += (px - centre).norm() / kSamples;
  return radius;
}

}  // namespace omni3d
