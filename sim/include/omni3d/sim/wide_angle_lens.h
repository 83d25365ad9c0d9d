#pragma once
// A wide-angle (dioptric, fisheye) camera without a mirror: rays leave the camera centre straight
// into the scene. Its sensor frame is the camera frame: origin at the centre, z along the optical
// axis, x right, y down (the image is not mirrored: gamma_v > 0 in unified_camera.h's terms).
//
// Lens laws, theta the angle from the optical axis, phi the azimuth, (fx, fy, cx, cy) the camera's:
//   unified:      the unified model itself (unified_camera.h) with xi, k1, k2 of the design and
//                 gamma_u = fx, gamma_v = fy, (u0, v0) = (cx, cy): the model is exact;
//   equidistant:  r = theta,             u = cx + fx r cos(phi), v = cy + fy r sin(phi);
//   equisolid:    r = 2 sin(theta / 2),  the same;
// the last two test how well the unified model fits a lens it is not. The field of view
// (fov_deg, full angle, up to limits::kMaxLensFovDeg) bounds theta: rays beyond it see nothing.
//
//   WideAngleLens lens(LensSpec{LensLaw::kEquidistant, 0.0, 190.0}, camera);
//   Eigen::Vector3d ray;
//   if (lens.ray(Eigen::Vector2d(u, v), &ray)) trace(centre, ray);
#include <Eigen/Core>
#include <string>

#include "omni3d/io/enum_names.h"
#include "omni3d/model/hyperbolic_mirror.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d::sim {

enum class LensLaw { kUnified, kEquidistant, kEquisolid };

// The design file's `lens:` block (the camera's intrinsics come from its `camera:` block).
struct LensSpec {
  LensLaw law = LensLaw::kUnified;
  double xi = 0.0;  // unified only
  double fov_deg = 180.0;
};

const EnumNames<LensLaw>& lens_law_names();  // "unified", "equidistant", "equisolid"
std::string lens_law_name(LensLaw law);

class WideAngleLens {
 public:
  WideAngleLens(const LensSpec& spec, const PinholeCamera& camera);

  // Pixel of a point (sensor frame); false beyond the field of view or outside the law's domain.
  bool project(const Eigen::Vector3d& point, Eigen::Vector2d* pixel) const;
  // Unit ray of a pixel; false when the pixel is outside the image circle of the field of view.
  bool ray(const Eigen::Vector2d& pixel, Eigen::Vector3d* bearing) const;
  // The unified model of the lens: exact for the unified law, else the one that agrees near the
  // axis (xi = 1, gamma = 2 f: r = 2 tan(theta / 2) ~ theta).
  UnifiedCamera<double> unified_camera() const;
  bool unified_is_exact() const { return spec_.law == LensLaw::kUnified; }
  // Radius (pixels, along x) of the image of the field's edge about the principal point.
  double image_circle_radius_px() const;
  // Empty when usable; names the bad field (the projection must grow with theta over the field).
  std::string invalid_reason() const;

 private:
  double radius_of_angle(double theta) const;  // the law's r(theta), normalised
  LensSpec spec_;
  PinholeCamera camera_;
  UnifiedCamera<double> unified_;
  double max_theta_;
};

}  // namespace omni3d::sim
