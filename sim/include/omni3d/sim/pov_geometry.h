#pragma once
// The pieces of a POV-Ray 3.7 scene that carry our conventions: numbers in POV-Ray units, poses as
// POV-Ray `matrix` transforms, our pinhole camera as POV-Ray's perspective camera vectors, and the
// catadioptric sensor (mirror quadric, blocker, camera body). pov_export.h assembles whole scenes
// from them.
//
// Coordinates are written as they are: POV-Ray's "left-handed, y up" is only a convention of its
// default camera (right = +x, up = +y, direction = +z). Its ray of screen point (x0, y0) is
// direction + x0 right + y0 up whatever the three vectors are, so we give all three explicitly in
// our right-handed world frame and no axis is flipped anywhere.
//
//   PovWriter pov(1000.0);                       // POV-Ray units: millimetres
//   std::string text = pov.camera(pov_camera(camera, world_from_camera));
//   text += pov.mirror(mirror, world_from_sensor);
#include <Eigen/Core>
#include <string>

#include "omni3d/model/hyperbolic_mirror.h"
#include "omni3d/model/rigid3.h"

namespace omni3d::sim {

// POV-Ray's perspective camera, in our world frame (metres). The ray of POV-Ray's screen point
// (x, y) of a W x H image is
//   direction + (x / W - 0.5) right + (0.5 - y / H) up,
// and pixel (i, j) without anti-aliasing is traced at (x, y) = (i + 0.5, j + 0.5) (POV-Ray 3.7,
// tracepixel.cpp CreateCameraRay and tracetask.cpp SimpleSamplingM0).
struct PovCamera {
  Eigen::Vector3d location = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
};

// The camera vectors that make POV-Ray's pixel (i, j) trace our pinhole's ray of pixel
// (u, v) = (i, j), i.e. world_from_camera.R ((u - cx) / fx, (v - cy) / fy, 1):
//   right = (W / fx) x_c,   up = -(H / fy) y_c,
//   direction = z_c + ((W / 2 - 0.5 - cx) / fx) x_c + ((H / 2 - 0.5 - cy) / fy) y_c
// (x_c, y_c, z_c: the camera axes in the world). The same vectors hold when POV-Ray renders an
// n-times larger image: its pixel (i', j') is then our sub-pixel sample
// (u, v) = ((i' + 0.5) / n - 0.5, (j' + 0.5) / n - 0.5), the stratified n x n grid of our renderer.
// Radial lens distortion (k1, k2) has no POV-Ray equivalent: the caller must refuse it.
PovCamera pov_camera(const PinholeCamera& camera, const Rigid3d& world_from_camera);

// Writes POV-Ray text. Lengths are multiplied by `units_per_metre`: millimetres (1000) keep the
// sensor's centimetre geometry far above POV-Ray's absolute tolerances (1e-6 .. 1e-3 units).
class PovWriter {
 public:
  explicit PovWriter(double units_per_metre) : units_(units_per_metre) {}
  double units_per_metre() const { return units_; }

  std::string number(double value) const;                     // shortest exact decimal form
  std::string length(double metres) const;                    // number(metres * units)
  std::string point(const Eigen::Vector3d& metres) const;     // <x, y, z> scaled
  std::string vector(const Eigen::Vector3d& unitless) const;  // <x, y, z> as is
  // `matrix <...>` mapping the object's frame to the world (POV-Ray's row-vector convention:
  // the first three triples are the images of the x, y, z axes, the last the translation).
  std::string transform(const Rigid3d& world_from_object) const;
  // `matrix <...>` of any affine map x -> linear x + translation (both in metres per unit).
  std::string affine(const Eigen::Matrix3d& linear, const Eigen::Vector3d& translation) const;

  std::string camera(const PovCamera& camera) const;
  // The F-side sheet of (z - e)^2 / a^2 - r^2 / b^2 = 1 in the sensor frame, clipped (and
  // bounded) by the cylinder r <= rim_radius, e - a >= z >= z(rim) - margin: exactly the surface
  // that CatadioptricSensor::intersect() hits. A perfect mirror: reflection 1, no diffuse,
  // ambient, specular or phong; it casts no shadow (the renderer does not trace the sensor).
  std::string mirror(const HyperbolicMirror& mirror, const Rigid3d& world_from_sensor) const;
  // A black annulus in the rim plane, from the rim outwards: the camera rays that miss the
  // mirror end on it (our renderer leaves those pixels black). Invisible to reflected rays and
  // shadows (no_reflection, no_shadow).
  std::string blocker(const HyperbolicMirror& mirror, const Rigid3d& world_from_sensor) const;
  // The camera body: a disc of `radius` around the camera centre, perpendicular to the sensor z
  // axis, of radiance `radiance`. Seen only in the mirror (no_image: the camera looks through
  // it), casts no shadow.
  std::string camera_body(const Eigen::Vector3d& centre_in_sensor, double radius, double radiance,
                          const Rigid3d& world_from_sensor) const;

 private:
  std::string finish_matrix(std::string text, const Eigen::Vector3d& translation) const;
  double units_;
};

}  // namespace omni3d::sim
