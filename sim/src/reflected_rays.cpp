#include "omni3d/sim/reflected_rays.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "omni3d/sim/texture.h"
#include "target_clones.h"

namespace omni3d::sim {

PixelSamples::PixelSamples(int samples_per_axis, PixelSampling sampling)
    : n_(samples_per_axis),
      sampling_(sampling),
      u_(static_cast<size_t>(n_) * n_),
      v_(static_cast<size_t>(n_) * n_) {}

namespace {

// The loops of the multi-jittered samples over a tile's pixels, compiled for AVX-512 (64-bit
// multiplies and conversions in vectors), AVX2 and the baseline; integer hashes and exact
// conversions, then the arithmetic of pixel_sample in its order: every clone gives its bits.

// out[p] = mix64(in[p] ^ salt).
OMNI3D_TARGET_CLONES void mix_all(const std::uint64_t* __restrict in, std::uint64_t salt, int count,
                                  std::uint64_t* __restrict out) {
  for (int p = 0; p < count; ++p) out[p] = mix64(in[p] ^ salt);
}

// Swap j of step i of the hashed Fisher-Yates permutation of pixel_sample (render.cpp):
// hash_uniform(seed, i, 0) * (i + 1), with mixed[p] = mix64(seed of pixel p).
OMNI3D_TARGET_CLONES void swap_indices(const std::uint64_t* __restrict mixed, int i, int count,
                                       int* __restrict swap) {
  const auto step = static_cast<std::uint64_t>(i);
  for (int p = 0; p < count; ++p) {
    const double uniform = unit_from_hash(mix64(mix64(mixed[p] ^ step)));
    swap[p] = static_cast<int>(uniform * (i + 1));
  }
}

// out[p] = coordinate[p] + (line + (order[p] + jitter) / n) / n - 0.5, the jitter
// unit_from_hash(mix64(hash[p] ^ element)).
// out[p * stride] = ..., straight into the pixel-major samples.
OMNI3D_TARGET_CLONES void jittered(const double* __restrict coordinate,
                                   const std::uint64_t* __restrict hash, std::uint64_t element,
                                   const int* __restrict order, double line, double n, int count,
                                   int stride, double* __restrict out) {
  for (int p = 0; p < count; ++p) {
    const double jitter = unit_from_hash(mix64(hash[p] ^ element));
    out[static_cast<size_t>(p) * stride] =
        coordinate[p] + (line + (order[p] + jitter) / n) / n - 0.5;
  }
}

// Step i of the Fisher-Yates shuffles of all the pixels (permutation p's element e at
// order[e * count + p]): elements i and swap[p] <= i exchanged, as selects over the elements
// e < i (for small n: it vectorises, where the swaps through a computed index do not).
OMNI3D_TARGET_CLONES void swap_step(int i, const int* __restrict swap, int count,
                                    int* __restrict order, int* __restrict other) {
  int* __restrict row_i = order + static_cast<size_t>(i) * count;
  for (int p = 0; p < count; ++p) other[p] = row_i[p];
  for (int e = 0; e < i; ++e) {
    int* __restrict row = order + static_cast<size_t>(e) * count;
    for (int p = 0; p < count; ++p) {
      const bool chosen = swap[p] == e;
      const int value = row[p];
      row[p] = chosen ? row_i[p] : value;
      other[p] = chosen ? value : other[p];
    }
  }
  for (int p = 0; p < count; ++p) row_i[p] = other[p];
}

// jittered() for n a power of two: x / n and x * (1 / n) are then the same double (both the
// exact quotient, rounded once), and the two divisions per sample become multiplications.
OMNI3D_TARGET_CLONES void jittered_power_of_two(const double* __restrict coordinate,
                                                const std::uint64_t* __restrict hash,
                                                std::uint64_t element, const int* __restrict order,
                                                double line, double inv_n, int count, int stride,
                                                double* __restrict out) {
  for (int p = 0; p < count; ++p) {
    const double jitter = unit_from_hash(mix64(hash[p] ^ element));
    out[static_cast<size_t>(p) * stride] =
        coordinate[p] + (line + (order[p] + jitter) * inv_n) * inv_n - 0.5;
  }
}

}  // namespace

void PixelSamples::compute(int x, int y) { compute(x, y, x + 1, y + 1, u_.data(), v_.data()); }

void PixelSamples::jittered_axis(const double* coordinate, std::uint64_t salt, std::uint64_t key,
                                 bool along_x, double* out) {
  const int n = n_, count = pixels_;
  order_.resize(static_cast<size_t>(n) * count);
  swap_.resize(static_cast<size_t>(count));
  other_.resize(static_cast<size_t>(count));
  const int n2 = n * n;
  for (int line = 0; line < n; ++line) {
    const auto l = static_cast<std::uint64_t>(line);
    mix_all(pixel_hash_.data(), mix64(2 * l + salt), count, hash_.data());
    int* order = order_.data();
    for (int e = 0; e < n; ++e) std::fill_n(order + e * count, count, e);
    for (int i = n - 1; i > 0; --i) {
      swap_indices(hash_.data(), i, count, swap_.data());
      if (n <= 8) {
        swap_step(i, swap_.data(), count, order, other_.data());
      } else {
        for (int p = 0; p < count; ++p) {
          std::swap(order[i * count + p], order[swap_[p] * count + p]);
        }
      }
    }
    mix_all(mixed_pixel_.data(), l + key, count, hash_.data());
    const bool power_of_two = (n & (n - 1)) == 0;
    for (int e = 0; e < n; ++e) {
      const int sample = along_x ? e * n + line : line * n + e;
      double* element_out = out + sample;  // sample k of pixel p at out[p * n2 + k]
      if (power_of_two) {
        jittered_power_of_two(coordinate, hash_.data(), static_cast<std::uint64_t>(e),
                              order + e * count, line, 1.0 / n, count, n2, element_out);
      } else {
        jittered(coordinate, hash_.data(), static_cast<std::uint64_t>(e), order + e * count, line,
                 n, count, n2, element_out);
      }
    }
  }
}

void PixelSamples::compute(int x0, int y0, int x1, int y1, double* u, double* v) {
  const int n = n_, n2 = n * n, width = x1 - x0;
  pixels_ = width * (y1 - y0);
  const auto pixels = static_cast<size_t>(pixels_);
  if (sampling_ == PixelSampling::kGrid) {
    for (size_t p = 0; p < pixels; ++p) {
      const int x = x0 + static_cast<int>(p) % width, y = y0 + static_cast<int>(p) / width;
      for (int b = 0; b < n; ++b) {
        for (int a = 0; a < n; ++a) {
          u[p * n2 + b * n + a] = x + (a + 0.5) / n - 0.5;
          v[p * n2 + b * n + a] = y + (b + 0.5) / n - 0.5;
        }
      }
    }
    return;
  }
  // Multi-jittered, as pixel_sample: sub-stratum along x of stratum (a, b) is element b of the
  // permutation of column a; along y element a of the permutation of row b.
  for (auto* buffer : {&pixel_hash_, &mixed_pixel_, &hash_}) buffer->resize(pixels);
  x_.resize(pixels);
  y_.resize(pixels);
  for (size_t p = 0; p < pixels; ++p) {
    const int x = x0 + static_cast<int>(p) % width, y = y0 + static_cast<int>(p) / width;
    x_[p] = x;
    y_[p] = y;
    hash_[p] = (static_cast<std::uint64_t>(y) << 32) ^ static_cast<std::uint64_t>(x);
  }
  mix_all(hash_.data(), 0, pixels_, pixel_hash_.data());
  mix_all(pixel_hash_.data(), 0, pixels_, mixed_pixel_.data());
  jittered_axis(x_.data(), 1, 0, true, u);
  jittered_axis(y_.data(), 2, 1000, false, v);
}

ReflectedRays::ReflectedRays(const SensorSpec& spec, const Rigid3d& world_from_sensor)
    : camera_(spec.camera), distorted_(spec.camera.k1 != 0.0 || spec.camera.k2 != 0.0) {
  world_from_sensor_rotation_ = world_from_sensor.rotation.toRotationMatrix();
  world_from_sensor_translation_ = world_from_sensor.translation;
  if (spec.has_lens()) {
    lens_ = spec.make_lens();
    return;  // no mirror: can_cull_ stays false
  }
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
  // The mirror's sheet z = e - a sqrt(1 + r^2 / b^2) (r <= rim) falls from its vertex to the
  // rim's plane; its slope a r / (b^2 sqrt(1 + r^2 / b^2)) grows with r. Margins (1e-6 relative)
  // cover the rounding of trace()'s hit, which may pass the rim test a few ulps outside.
  const double rim = m.rim_radius * (1.0 + 1e-6);
  const double root = std::sqrt(1.0 + rim * rim * inv_b2_);
  rim_z_ = e_ - m.a * std::sqrt(1.0 + m.rim_radius * m.rim_radius * inv_b2_);
  cull_radius2_ = rim * rim;
  cull_steepness_ = m.a * rim * inv_b2_ / root * (1.0 + 1e-6) + 1e-9;
  can_cull_ = !distorted_ && std::isfinite(cull_steepness_) && centre_.z() > rim_z_ + 1e-9;
}

bool ReflectedRays::may_see_mirror(double u0, double v0, double u1, double v1) const {
  if (!can_cull_) return true;
  // The four corners' rays (the rectangle's rays are their convex combinations: the camera ray
  // is affine in (u, v)) cross the rim's plane at q[i], in order around the quadrilateral.
  const double us[4] = {u0, u1, u1, u0}, vs[4] = {v0, v0, v1, v1};
  double qx[4], qy[4];
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d d =
        sensor_from_camera_ *
        Eigen::Vector3d((us[i] - camera_.cx) * inv_fx_, (vs[i] - camera_.cy) * inv_fy_, 1.0);
    // Steep downward rays only (a convex cone: their combinations are steep too).
    if (!(-d.z() > cull_steepness_ * std::hypot(d.x(), d.y()))) return true;
    const double t = (rim_z_ - centre_.z()) / d.z();
    qx[i] = centre_.x() + t * d.x();
    qy[i] = centre_.y() + t * d.y();
  }
  // The axis (0, 0) inside the quadrilateral: it may see the mirror.
  int positive = 0, negative = 0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    const double cross = (qx[j] - qx[i]) * (0 - qy[i]) - (qy[j] - qy[i]) * (0 - qx[i]);
    positive += cross >= 0;
    negative += cross <= 0;
  }
  if (positive == 4 || negative == 4) return true;
  // Otherwise its distance to the quadrilateral is the least distance to an edge.
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    const double ex = qx[j] - qx[i], ey = qy[j] - qy[i];
    const double length2 = ex * ex + ey * ey;
    const double along =
        length2 > 0 ? std::clamp(-(qx[i] * ex + qy[i] * ey) / length2, 0.0, 1.0) : 0.0;
    const double cx = qx[i] + along * ex, cy = qy[i] + along * ey;
    if (!(cx * cx + cy * cy > cull_radius2_)) return true;
  }
  return false;
}

namespace {

// The constants of ReflectedRays::trace's batch loop.
struct BatchConstants {
  Eigen::Matrix3d rc, rw;  // sensor_from_camera, world_from_sensor rotations
  Eigen::Vector3d centre, centre_from_vertex, t;
  double inv_a2 = 0, inv_b2 = 0, e = 0, rim2 = 0, qc = 0, body2 = 0;
};

// The batch loop: camera rays (mx, my, mz) -> reflected rays. Compiled for AVX-512, AVX2 and
// the baseline (chosen at load time); no contraction into FMA (-ffp-contract=off for this file),
// so all three give the same bits.
OMNI3D_TARGET_CLONES void reflect_batch(const BatchConstants& k, int count,
                                        const double* __restrict mx, const double* __restrict my,
                                        const double* __restrict mz, ReflectedRayBatch* out) {
  // Local copies, so that the loop's stores cannot alias them (then it vectorises).
  const double c00 = k.rc(0, 0), c01 = k.rc(0, 1), c02 = k.rc(0, 2), c10 = k.rc(1, 0),
               c11 = k.rc(1, 1), c12 = k.rc(1, 2), c20 = k.rc(2, 0), c21 = k.rc(2, 1),
               c22 = k.rc(2, 2);
  const double w00 = k.rw(0, 0), w01 = k.rw(0, 1), w02 = k.rw(0, 2), w10 = k.rw(1, 0),
               w11 = k.rw(1, 1), w12 = k.rw(1, 2), w20 = k.rw(2, 0), w21 = k.rw(2, 1),
               w22 = k.rw(2, 2);
  const double cx = k.centre.x(), cy = k.centre.y(), cz = k.centre.z();
  const double vx = k.centre_from_vertex.x(), vy = k.centre_from_vertex.y(),
               vz = k.centre_from_vertex.z();
  const double inv_a2 = k.inv_a2, inv_b2 = k.inv_b2, e = k.e, rim2 = k.rim2, qc = k.qc;
  const double body2 = k.body2;
  const double tx = k.t.x(), ty = k.t.y(), tz = k.t.z();
  const double kInf = std::numeric_limits<double>::infinity();
  double* __restrict valid_out = out->valid.data();
  double* __restrict body_out = out->to_body.data();
  double* __restrict ox = out->ox.data();
  double* __restrict oy = out->oy.data();
  double* __restrict oz = out->oz.data();
  double* __restrict odx = out->dx.data();
  double* __restrict ody = out->dy.data();
  double* __restrict odz = out->dz.data();
  double* __restrict max_distance = out->max_distance.data();
  // Branch-free, every test a select, the arrays independent: it vectorises.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC ivdep
#endif
  for (int i = 0; i < count; ++i) {
    // The camera ray in the sensor frame: centre + t d.
    const double dx = c00 * mx[i] + c01 * my[i] + c02 * mz[i];
    const double dy = c10 * mx[i] + c11 * my[i] + c12 * mz[i];
    const double dz = c20 * mx[i] + c21 * my[i] + c22 * mz[i];
    // The hyperboloid (z - e)^2 / a^2 - r^2 / b^2 = 1: qa t^2 + qb t + qc = 0.
    const double qa = dz * dz * inv_a2 - (dx * dx + dy * dy) * inv_b2;
    const double qb = 2.0 * (vz * dz * inv_a2 - (vx * dx + vy * dy) * inv_b2);
    const bool linear = std::abs(qa) < 1e-14 * (std::abs(qb) + std::abs(qc) + 1e-300);
    const double disc = qb * qb - 4.0 * qa * qc;
    const double q = -0.5 * (qb + std::copysign(std::sqrt(std::max(disc, 0.0)), qb));
    // Stable roots; a linear equation has the one root -qc / qb.
    const double t0 = (linear ? -qc : q) / (linear ? qb : qa);
    const double t1 = qc / q;
    const bool has0 = (linear & (qb != 0.0)) | (!linear & (disc >= 0.0));
    const bool has1 = !linear & (disc >= 0.0) & (q != 0.0);
    // A root counts when it is ahead, on the mirror's sheet (z < e) and inside the rim.
    const double px0 = cx + t0 * dx, py0 = cy + t0 * dy, pz0 = vz + t0 * dz;
    const double px1 = cx + t1 * dx, py1 = cy + t1 * dy, pz1 = vz + t1 * dz;
    const bool ok0 = has0 & (t0 > 1e-12) & !(pz0 >= 0.0) & !(px0 * px0 + py0 * py0 > rim2);
    const bool ok1 = has1 & (t1 > 1e-12) & !(pz1 >= 0.0) & !(px1 * px1 + py1 * py1 > rim2);
    const double candidate0 = ok0 ? t0 : kInf, candidate1 = ok1 ? t1 : kInf;
    const double best = candidate1 < candidate0 ? candidate1 : candidate0;
    bool valid = best < kInf;
    const double t = valid ? best : 0.0;
    const double px = cx + t * dx, py = cy + t * dy, pz = cz + t * dz;
    // Gradient of the quadric (up to a factor), facing the camera side; not seen from behind.
    const double nx = px * inv_b2, ny = py * inv_b2, nz = -(pz - e) * inv_a2;
    const double dn = dx * nx + dy * ny + dz * nz;
    valid = valid & !(dn >= 0.0);
    const double scale = 2.0 * dn / (nx * nx + ny * ny + nz * nz);
    double rx = dx - scale * nx, ry = dy - scale * ny, rz = dz - scale * nz;  // reflection
    const double inv_norm = 1.0 / std::sqrt(rx * rx + ry * ry + rz * rz);
    rx *= inv_norm;
    ry *= inv_norm;
    rz *= inv_norm;
    // The camera body: a disc of radius sqrt(body2) around the centre, normal to the sensor z.
    const double tb = (cz - pz) / rz;
    const double bx = px + tb * rx - cx, by = py + tb * ry - cy;
    const bool body =
        (body2 > 0) & (std::abs(rz) >= 1e-15) & (tb > 0) & (bx * bx + by * by <= body2);
    valid_out[i] = valid ? 1.0 : 0.0;
    body_out[i] = body ? 1.0 : 0.0;
    max_distance[i] = body ? tb : 1e30;
    ox[i] = w00 * px + w01 * py + w02 * pz + tx;
    oy[i] = w10 * px + w11 * py + w12 * pz + ty;
    oz[i] = w20 * px + w21 * py + w22 * pz + tz;
    odx[i] = w00 * rx + w01 * ry + w02 * rz;
    ody[i] = w10 * rx + w11 * ry + w12 * rz;
    odz[i] = w20 * rx + w21 * ry + w22 * rz;
  }
}

// Camera rays of an undistorted pinhole camera (camera frame, z = 1): ((u - cx) / fx,
// (v - cy) / fy, 1) with the reciprocals of fx and fy.
OMNI3D_TARGET_CLONES void pinhole_rays(double cx, double cy, double inv_fx, double inv_fy,
                                       const double* __restrict u, const double* __restrict v,
                                       int count, double* __restrict mx, double* __restrict my,
                                       double* __restrict mz) {
  for (int k = 0; k < count; ++k) {
    mx[k] = (u[k] - cx) * inv_fx;
    my[k] = (v[k] - cy) * inv_fy;
    mz[k] = 1.0;
  }
}

}  // namespace

void ReflectedRayBatch::resize(int count) {
  const auto n = static_cast<size_t>(count);
  for (auto* v : {&valid, &to_body, &ox, &oy, &oz, &dx, &dy, &dz, &max_distance, &mx, &my, &mz}) {
    v->resize(n);
  }
}

ReflectedRay ReflectedRayBatch::ray(int k) const {
  ReflectedRay out;
  out.ray.origin = Eigen::Vector3d(ox[k], oy[k], oz[k]);
  out.ray.direction = Eigen::Vector3d(dx[k], dy[k], dz[k]);
  out.ray.max_distance = max_distance[k];
  out.to_body = to_body[k] != 0.0;
  return out;
}

bool ReflectedRays::trace(double u, double v, ReflectedRay* out) const {
  thread_local ReflectedRayBatch batch;
  trace(&u, &v, 1, &batch);
  if (!batch.valid[0]) return false;
  *out = batch.ray(0);
  return true;
}

void ReflectedRays::trace_lens(const double* u, const double* v, int count,
                               ReflectedRayBatch* out) const {
  const Eigen::Vector3d& t = world_from_sensor_translation_;
  for (int k = 0; k < count; ++k) {
    Eigen::Vector3d bearing;
    const bool valid = lens_->ray(Eigen::Vector2d(u[k], v[k]), &bearing);
    const Eigen::Vector3d d =
        world_from_sensor_rotation_ * (valid ? bearing : Eigen::Vector3d::UnitZ());
    out->valid[k] = valid ? 1.0 : 0.0;
    out->to_body[k] = 0.0;
    out->max_distance[k] = 1e30;
    out->ox[k] = t.x();
    out->oy[k] = t.y();
    out->oz[k] = t.z();
    out->dx[k] = d.x();
    out->dy[k] = d.y();
    out->dz[k] = d.z();
  }
}

void ReflectedRays::trace(const double* u, const double* v, int count,
                          ReflectedRayBatch* out) const {
  out->resize(count);
  if (lens_) {
    trace_lens(u, v, count, out);
    return;
  }
  double* __restrict mx = out->mx.data();
  double* __restrict my = out->my.data();
  double* __restrict mz = out->mz.data();
  // Camera rays (camera frame; their length does not matter below).
  if (distorted_) {
    for (int k = 0; k < count; ++k) {
      const Eigen::Vector3d ray = camera_.ray(Eigen::Vector2d(u[k], v[k]));
      mx[k] = ray.x();
      my[k] = ray.y();
      mz[k] = ray.z();
    }
  } else {
    pinhole_rays(camera_.cx, camera_.cy, inv_fx_, inv_fy_, u, v, count, mx, my, mz);
  }
  BatchConstants k;
  k.rc = sensor_from_camera_;
  k.rw = world_from_sensor_rotation_;
  k.centre = centre_;
  k.centre_from_vertex = centre_from_vertex_;
  k.t = world_from_sensor_translation_;
  k.inv_a2 = inv_a2_;
  k.inv_b2 = inv_b2_;
  k.e = e_;
  k.rim2 = rim2_;
  k.qc = qc_;
  k.body2 = body_radius2_;
  reflect_batch(k, count, mx, my, mz, out);
}

}  // namespace omni3d::sim
