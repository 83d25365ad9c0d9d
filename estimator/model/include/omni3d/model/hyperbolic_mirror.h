#pragma once
// The real catadioptric sensor: a hyperbolic mirror and a perspective (pinhole) camera looking
// into it, with the exact reflection geometry, for any camera placement.
//
// Sensor frame (shared by every module, docs/ARCHITECTURE.md "Conventions"): origin at the mirror
// focus F, z axis from F toward the camera, right-handed. The second focus F' is at (0, 0, 2e). The
// mirror is the sheet of the hyperboloid (z - e)^2 / a^2 - r^2 / b^2 = 1 around F,
//   z(r) = e - a sqrt(1 + r^2 / b^2),  0 <= r <= rim_radius,   e = sqrt(a^2 + b^2).
// With the camera centre at F' on the axis (the single-viewpoint placement), the sensor obeys the
// unified model exactly with d = 2e, p = b^2 / (2a), xi = d / sqrt(d^2 + 4p^2),
// gamma = 2 p f / sqrt(d^2 + 4p^2); the reflection reverses handedness, so gamma_v = -gamma
// (see unified_camera.h).
//
//   HyperbolicMirror mirror{.a = 0.0281, .b = 0.0234, .rim_radius = 0.03};
//   CatadioptricSensor sensor(mirror, PinholeCamera{...},
//   CatadioptricSensor::nominal_placement(mirror)); Eigen::Vector2d px;
//   sensor.project_exact(point_in_sensor, &px);
#include <optional>
#include <string>

#include "omni3d/model/rigid3.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d {

struct HyperbolicMirror {
  double a = 0.0;           // semi-axis along z, metres
  double b = 0.0;           // semi-axis across, metres
  double rim_radius = 0.0;  // radius of the mirror's rim, metres

  double e() const;  // half the distance between the foci
  double d() const { return 2.0 * e(); }
  double p() const { return b * b / (2.0 * a); }
  double xi() const;
  double gamma(double focal_px) const;
  double surface_z(double r) const;  // z of the mirror at radius r (sensor frame)
  std::string invalid_reason() const;
};

// A perspective camera with optional radial lens distortion: pixel = K * D(x/z, y/z), with
// D(m) = m (1 + k1 r^2 + k2 r^4). Camera frame: z along the optical axis, x right, y down.
struct PinholeCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double k1 = 0, k2 = 0;
  int width = 0, height = 0;

  bool project(const Eigen::Vector3d& point_in_camera, Eigen::Vector2d* pixel) const;
  // Unit ray through a pixel (radial distortion inverted by Newton's method).
  Eigen::Vector3d ray(const Eigen::Vector2d& pixel) const;
  std::string invalid_reason() const;
};

struct MirrorHit {
  Eigen::Vector3d point;      // on the mirror, sensor frame
  Eigen::Vector3d normal;     // unit, pointing away from F (toward the camera's side)
  Eigen::Vector3d reflected;  // unit direction of the reflected ray
};

class CatadioptricSensor {
 public:
  CatadioptricSensor(HyperbolicMirror mirror, PinholeCamera camera, Rigid3d sensor_from_camera);

  // The single-viewpoint placement: camera centre at F', optical axis toward F, camera x along
  // sensor x (so camera y = -sensor y, camera z = -sensor z).
  static Rigid3d nominal_placement(const HyperbolicMirror& mirror);
  // The unified model that the sensor obeys exactly in the nominal placement without lens
  // distortion (and approximately otherwise): xi, gamma_u = gamma * fx / f, gamma_v = -gamma_u *
  // fy / fx, principal point of the camera.
  UnifiedCamera<double> unified_camera() const;

  const HyperbolicMirror& mirror() const { return mirror_; }
  const PinholeCamera& camera() const { return camera_; }
  const Rigid3d& sensor_from_camera() const { return sensor_from_camera_; }
  Eigen::Vector3d camera_centre() const { return sensor_from_camera_.translation; }

  // First intersection of a ray (sensor frame) with the mirror inside the rim.
  std::optional<MirrorHit> intersect(const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction) const;
  // The ray of a pixel after reflection: origin on the mirror, unit direction. nullopt when the
  // pixel does not see the mirror.
  std::optional<MirrorHit> pixel_to_reflected_ray(const Eigen::Vector2d& pixel) const;

  // The exact forward map: the pixel at which a point (sensor frame) is seen through the mirror.
  // Solves for the reflection point on the real hyperboloid (exact for any camera placement) to
  // 1e-10 px. False when the point is not seen through the mirror.
  bool project_exact(const Eigen::Vector3d& point_in_sensor, Eigen::Vector2d* pixel) const;

  // Radius and centre in pixels of the image of the rim (the border circle of paper Fig 3),
  // computed for the current placement by projecting rim points.
  double rim_image_radius_px() const;

 private:
  HyperbolicMirror mirror_;
  PinholeCamera camera_;
  Rigid3d sensor_from_camera_;
};

}  // namespace omni3d
