#pragma once
// The renderer's per-sample front end, in a form cheap enough for its inner loop:
//  - PixelSamples: the n x n sample positions of one pixel, or of a tile's pixels, at once (the
//    same values as pixel_sample(), but each multi-jitter permutation and hash prefix computed
//    once per pixel instead of once per sample, and over a tile's pixels together);
//  - ReflectedRays: pixel -> camera ray -> hyperboloid hit -> reflected ray (world frame), the
//    same geometry as CatadioptricSensor::pixel_to_reflected_ray (any camera placement, lens
//    distortion) with the sensor's constants precomputed, unnormalised directions where the
//    result does not depend on their length, and one square root for the reflected direction.
//    It agrees with pixel_to_reflected_ray to rounding (tests/sim/render_test.cpp). For a
//    wide-angle lens (SensorSpec::lens) the rays leave the camera centre along the lens law's
//    ray, valid inside its field of view (no mirror, no body).
//
//   ReflectedRays rays(spec, world_from_sensor);
//   PixelSamples samples(n, sampling);
//   samples.compute(x, y);
//   rays.trace(samples.u(), samples.v(), samples.count(), &batch);  // batch.valid[k], ray(k)
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "omni3d/sim/design.h"
#include "omni3d/sim/render.h"

namespace omni3d::sim {

class PixelSamples {
 public:
  PixelSamples(int samples_per_axis, PixelSampling sampling);
  // Sample k = b * n + a (row-major over the strata (a, b)) of pixel (x, y) is
  // pixel_sample(x, y, a, b, n, sampling).
  void compute(int x, int y);
  int count() const { return n_ * n_; }
  double u(int k) const { return u_[k]; }
  double v(int k) const { return v_[k]; }
  const double* u() const { return u_.data(); }
  const double* v() const { return v_.data(); }
  // The samples of every pixel of [x0, x1) x [y0, y1), pixel by pixel (row-major), each pixel's
  // as compute() orders them: sample k of pixel p at u[p * count() + k], v[...]. The hashes of
  // all the pixels go through loops that vectorise.
  void compute(int x0, int y0, int x1, int y1, double* u, double* v);

 private:
  // One axis of the multi-jittered samples of the rectangle's pixels (pixel_sample): line L
  // (column a along x, row b along y) has the permutation seeded by pixel ^ mix64(2 L + salt)
  // and the jitters hash_uniform(pixel, L + key, e) of its elements e; element e of line L at
  // out[p * n^2 + sample], sample e n + L along x, L n + e along y.
  void jittered_axis(const double* coordinate, std::uint64_t salt, std::uint64_t key, bool along_x,
                     double* out);

  int n_;
  PixelSampling sampling_;
  std::vector<double> u_, v_;
  // Scratch of compute(rectangle), pixel p at [p] (orders: element e at [e * pixels + p]).
  int pixels_ = 0;
  std::vector<double> x_, y_;
  std::vector<std::uint64_t> pixel_hash_, mixed_pixel_, hash_;
  std::vector<int> order_, swap_, other_;
};

// One reflected ray: world frame, unit direction; `to_body` when it ends on the camera body
// (then max_distance is the distance to it).
struct ReflectedRay {
  WorldRay ray;
  bool to_body = false;
};

// The rays of a batch of image points, structure of arrays (so that the batch loop vectorises).
struct ReflectedRayBatch {
  void resize(int count);
  int size() const { return static_cast<int>(valid.size()); }
  ReflectedRay ray(int k) const;

  std::vector<double> valid;       // 1 when the point sees the mirror, else 0 (doubles: vectorises)
  std::vector<double> to_body;     // 1 when the reflected ray ends on the camera body, else 0
  std::vector<double> ox, oy, oz;  // origin, world
  std::vector<double> dx, dy, dz;  // unit direction, world
  std::vector<double> max_distance;  // to the body, or 1e30
  std::vector<double> mx, my, mz;    // scratch: camera rays
};

class ReflectedRays {
 public:
  ReflectedRays(const SensorSpec& spec, const Rigid3d& world_from_sensor);
  // The reflected ray of image point (u, v); false when it does not see the mirror (outside the
  // rim, or the mirror seen from behind).
  bool trace(double u, double v, ReflectedRay* out) const;
  // The same for `count` points at once, branch-free (the same values as trace()).
  void trace(const double* u, const double* v, int count, ReflectedRayBatch* out) const;
  // False only when no image point of [u0, u1] x [v0, v1] sees the mirror (trace() would find
  // every one invalid), so that a tile outside the mirror's image skips its samples and front
  // end; true when it may. Exact and conservative: when every camera ray of the rectangle goes
  // down steeper than the mirror's steepest slope inside the rim, a ray that meets the mirror
  // inside the rim crosses the rim's plane inside the rim, so a rectangle whose rays cross that
  // plane (a quadrilateral: the corners' rays) farther than the rim radius from the axis (with
  // a margin far above rounding) sees nothing. Always true for a distorted lens.
  bool may_see_mirror(double u0, double v0, double u1, double v1) const;

 private:
  void trace_lens(const double* u, const double* v, int count, ReflectedRayBatch* out) const;
  std::optional<WideAngleLens> lens_;
  PinholeCamera camera_;
  bool distorted_;
  double inv_fx_, inv_fy_;
  Eigen::Matrix3d sensor_from_camera_;  // rotation
  Eigen::Vector3d centre_;              // camera centre, sensor frame
  Eigen::Vector3d centre_from_vertex_;  // centre - (0, 0, e): the hyperboloid's centre at 0
  double inv_a2_, inv_b2_, e_, rim2_;
  double qc_;  // the constant term of the ray-quadric equation (depends on the centre only)
  double body_radius2_;
  // may_see_mirror(): whether it can cull (undistorted, camera above the rim's plane), the rim's
  // plane z, the squared rim radius with a margin, and the least steepness (-d_z / |d_xy|) of
  // the rays it culls.
  bool can_cull_ = false;
  double rim_z_ = 0, cull_radius2_ = 0, cull_steepness_ = 0;
  Eigen::Matrix3d world_from_sensor_rotation_;
  Eigen::Vector3d world_from_sensor_translation_;
};

}  // namespace omni3d::sim
