#pragma once
// The sensor design, what is simulated (docs/ARCHITECTURE.md "Names": a design is given, a
// calibration measured): a hyperbolic mirror, a perspective camera looking into it from F' (or
// displaced and tilted by given amounts: a broken single viewpoint), a camera body that occludes
// the image centre; or a wide-angle camera without a mirror (`lens`, wide_angle_lens.h); and one
// or two of them in the rig, stacked vertically (mirrors) or side by side (lenses).
//
// Frames (docs/ARCHITECTURE.md): sensor frame at the mirror focus F, z from F toward the camera.
// Rig frame: x forward, y left, z up; the mirror is above its camera, so rig_from_sensor is 180
// degrees about x; the high sensor is `baseline` metres above the low one, whose F is the rig
// origin. A lens's sensor frame is its camera frame (z forward, x right, y down), looking along
// rig x (rig_from_lens); a lens rig's `baseline` puts the second camera that far to the first's
// right (rig -y), so high_from_low = (-baseline, 0, 0) in the camera frame.
//
//   SensorDesign design = load_design("designs/paper_stereo_10cm.yaml");  // scene_io.h
//   CatadioptricSensor low = design.sensors[0].spec.make_sensor();
//   Rigid3d high_from_low = design.high_from_low();
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "omni3d/model/hyperbolic_mirror.h"
#include "omni3d/model/rigid3.h"
#include "omni3d/sim/wide_angle_lens.h"

namespace omni3d::sim {

// Where the camera centre sits relative to the single-viewpoint placement.
struct CameraPlacement {
  // Camera centre minus F' = (0, 0, 2e), in the sensor frame, metres.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  // Tilt of the camera, a rotation vector (axis * angle, radians) in the camera frame, applied
  // after the nominal orientation: sensor_from_camera.R = R_nominal * exp(tilt).
  Eigen::Vector3d tilt = Eigen::Vector3d::Zero();

  bool is_nominal() const { return offset.isZero(0.0) && tilt.isZero(0.0); }
};

struct SensorSpec {
  HyperbolicMirror mirror;    // a, b, rim_radius
  PinholeCamera camera;       // focal px, principal point, k1 k2, resolution
  CameraPlacement placement;  // nominal (F') unless offset or tilted
  // The camera body: a disc of this radius centred on the camera centre, perpendicular to the
  // sensor z axis. Reflected rays that hit it see the body (radiance `body_radiance`); it also
  // hides scene points behind it from the truth. 0 disables it.
  double camera_body_radius = 0.0;
  double body_radiance = 0.0;
  // A wide-angle camera without a mirror when set: `mirror`, `placement` and the body are unused,
  // rays leave the camera centre (the sensor frame's origin) through the lens law.
  std::optional<LensSpec> lens;

  bool has_lens() const { return lens.has_value(); }
  WideAngleLens make_lens() const;         // requires has_lens()
  Rigid3d sensor_from_camera() const;      // the identity for a lens
  CatadioptricSensor make_sensor() const;  // requires !has_lens()
  std::string invalid_reason() const;      // empty when usable; names the bad field
};

struct DesignSensor {
  std::string name;  // "low", "high" (names the image files: NNNNNN_<name>.png)
  SensorSpec spec;
  Rigid3d rig_from_sensor;  // pose of the sensor frame (at F) in the rig frame
};

// One or two sensors in the rig. With two, sensors[0] is "low" and sensors[1] is "high".
struct SensorDesign {
  std::string name;  // the file's stem
  std::vector<DesignSensor> sensors;

  // x_in_high = high_from_low * x_in_low (paper eq 20). Requires two sensors.
  Rigid3d high_from_low() const;
  const DesignSensor* find(const std::string& sensor_name) const;
};

// The rig_from_sensor of a sensor whose focus is `height` metres above the rig origin, mirror up.
Rigid3d stacked_rig_from_sensor(double height);
// The rig_from_sensor of a lens looking along rig x (x right = rig -y, y down = rig -z) whose
// centre is `right` metres to the right of the rig origin.
Rigid3d rig_from_lens(double right);

}  // namespace omni3d::sim
