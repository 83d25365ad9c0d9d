#include "omni3d/sim/reflected_rays.h"

#include <cmath>
#include <limits>

#include "omni3d/sim/texture.h"

namespace omni3d::sim {

PixelSamples::PixelSamples(int samples_per_axis, PixelSampling sampling)
    : n_(samples_per_axis),
      sampling_(sampling),
      u_(static_cast<size_t>(n_) * n_),
      v_(static_cast<size_t>(n_) * n_),
      order_(static_cast<size_t>(n_)) {}

namespace {

// The hashed Fisher-Yates permutation of 0 .. n-1 of pixel_sample (render.cpp), all of it:
// swap j of step i is hash_uniform(seed, i, 0) * (i + 1), with mix64(seed) hoisted.
void permutation(int n, std::uint64_t seed, int* order) {
  for (int i = 0; i < n; ++i) order[i] = i;
  const std::uint64_t mixed = mix64(seed);
  for (int i = n - 1; i > 0; --i) {
    const double uniform = unit_from_hash(mix64(mix64(mixed ^ static_cast<std::uint64_t>(i))));
    const int j = static_cast<int>(uniform * (i + 1));
    std::swap(order[i], order[j]);
  }
}

}  // namespace

void PixelSamples::compute(int x, int y) {
  const int n = n_;
  if (sampling_ == PixelSampling::kGrid) {
    for (int b = 0; b < n; ++b) {
      for (int a = 0; a < n; ++a) {
        u_[b * n + a] = x + (a + 0.5) / n - 0.5;
        v_[b * n + a] = y + (b + 0.5) / n - 0.5;
      }
    }
    return;
  }
  // Multi-jittered, as pixel_sample: sub-stratum along x of stratum (a, b) is element b of the
  // permutation of column a; along y element a of the permutation of row b.
  const std::uint64_t pixel =
      mix64((static_cast<std::uint64_t>(y) << 32) ^ static_cast<std::uint64_t>(x));
  const std::uint64_t mixed_pixel = mix64(pixel);
  int* order = order_.data();
  for (int a = 0; a < n; ++a) {  // column a: sub_x and the jitter jx = hash_uniform(pixel, a, b)
    permutation(n, pixel ^ mix64(2 * static_cast<std::uint64_t>(a) + 1), order);
    const std::uint64_t ha = mix64(mixed_pixel ^ static_cast<std::uint64_t>(a));
    for (int b = 0; b < n; ++b) {
      const double jx = unit_from_hash(mix64(ha ^ static_cast<std::uint64_t>(b)));
      u_[b * n + a] = x + (a + (order[b] + jx) / n) / n - 0.5;
    }
  }
  for (int b = 0; b < n; ++b) {  // row b: sub_y and jy = hash_uniform(pixel, b + 1000, a)
    permutation(n, pixel ^ mix64(2 * static_cast<std::uint64_t>(b) + 2), order);
    const std::uint64_t hb = mix64(mixed_pixel ^ static_cast<std::uint64_t>(b + 1000));
    for (int a = 0; a < n; ++a) {
      const double jy = unit_from_hash(mix64(hb ^ static_cast<std::uint64_t>(a)));
      v_[b * n + a] = y + (b + (order[a] + jy) / n) / n - 0.5;
    }
  }
}

ReflectedRays::ReflectedRays(const SensorSpec& spec, const Rigid3d& world_from_sensor)
    : camera_(spec.camera), distorted_(spec.camera.k1 != 0.0 || spec.camera.k2 != 0.0) {
  const Rigid3d sensor_from_camera = spec.sensor_from_camera();
  inv_fx_ = 1.0 / camera_.fx;
  inv_fy_ = 1.0 / camera_.fy;
  sensor_from_camera_ = sensor_from_camera.rotation.toRotationMatrix();
  centre_ = sensor_from_camera.translation;
  const HyperbolicMirror& m = spec.mirror;
  e_ = m.e();
  inv_a2_ = 1.0 / (m.a * m.a);
  inv_b2_ = 1.0 / (m.b * m.b);
  rim2_ = m.rim_radius * m.rim_radius;
  centre_from_vertex_ = centre_ - Eigen::Vector3d(0, 0, e_);
  const Eigen::Vector3d& c = centre_from_vertex_;
  qc_ = c.z() * c.z() * inv_a2_ - (c.x() * c.x() + c.y() * c.y()) * inv_b2_ - 1.0;
  body_radius2_ =
      spec.camera_body_radius > 0 ? spec.camera_body_radius * spec.camera_body_radius : -1.0;
  world_from_sensor_rotation_ = world_from_sensor.rotation.toRotationMatrix();
  world_from_sensor_translation_ = world_from_sensor.translation;
}

bool ReflectedRays::trace(double u, double v, ReflectedRay* out) const {
  // Camera ray (camera frame, z = 1; its length does not matter below) into the sensor frame.
  Eigen::Vector3d camera_ray;
  if (distorted_) {
    camera_ray = camera_.ray(Eigen::Vector2d(u, v));
  } else {
    camera_ray = Eigen::Vector3d((u - camera_.cx) * inv_fx_, (v - camera_.cy) * inv_fy_, 1.0);
  }
  const Eigen::Vector3d d = sensor_from_camera_ * camera_ray;
  // The hyperboloid (z - e)^2 / a^2 - r^2 / b^2 = 1 along centre + t d: qa t^2 + qb t + qc = 0.
  const Eigen::Vector3d& c = centre_from_vertex_;
  const double qa = d.z() * d.z() * inv_a2_ - (d.x() * d.x() + d.y() * d.y()) * inv_b2_;
  const double qb = 2.0 * (c.z() * d.z() * inv_a2_ - (c.x() * d.x() + c.y() * d.y()) * inv_b2_);
  double roots[2];
  int count = 0;
  if (std::abs(qa) < 1e-14 * (std::abs(qb) + std::abs(qc_) + 1e-300)) {
    if (qb != 0.0) roots[count++] = -qc_ / qb;
  } else {
    const double disc = qb * qb - 4.0 * qa * qc_;
    if (disc < 0.0) return false;
    const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));  // stable roots
    roots[count++] = q / qa;
    if (q != 0.0) roots[count++] = qc_ / q;
  }
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) {
    const double t = roots[i];
    if (!(t > 1e-12) || t >= best) continue;
    const double pz = c.z() + t * d.z();  // z - e of the hit
    if (pz >= 0.0) continue;              // the other sheet
    const double px = centre_.x() + t * d.x(), py = centre_.y() + t * d.y();
    if (px * px + py * py > rim2_) continue;
    best = t;
  }
  if (!(best < std::numeric_limits<double>::infinity())) return false;
  const Eigen::Vector3d p = centre_ + best * d;
  // Gradient of the quadric (up to a factor), facing the camera side; seen from behind: none.
  const Eigen::Vector3d normal(p.x() * inv_b2_, p.y() * inv_b2_, -(p.z() - e_) * inv_a2_);
  const double dn = d.dot(normal);
  if (dn >= 0.0) return false;
  Eigen::Vector3d r = d - (2.0 * dn / normal.squaredNorm()) * normal;  // mirror reflection
  r /= r.norm();
  // The camera body: a disc of body radius around the camera centre, normal to the sensor z.
  double max_distance = 1e30;
  out->to_body = false;
  if (body_radius2_ > 0 && std::abs(r.z()) >= 1e-15) {
    const double t = (centre_.z() - p.z()) / r.z();
    if (t > 0) {
      const double bx = p.x() + t * r.x() - centre_.x(), by = p.y() + t * r.y() - centre_.y();
      if (bx * bx + by * by <= body_radius2_) {
        max_distance = t;
        out->to_body = true;
      }
    }
  }
  out->ray.origin = world_from_sensor_rotation_ * p + world_from_sensor_translation_;
  out->ray.direction = world_from_sensor_rotation_ * r;
  out->ray.max_distance = max_distance;
  return true;
}

}  // namespace omni3d::sim
