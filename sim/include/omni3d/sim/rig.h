#pragma once
// The simulated sensors: a hyperbolic mirror, a perspective camera looking into it from F' (or
// displaced and tilted by given amounts: a broken single viewpoint), a camera body that occludes
// the image centre; and a rig of one or two of them stacked vertically.
//
// Frames (docs/ARCHITECTURE.md): sensor frame at the mirror focus F, z from F toward the camera.
// Rig frame: x forward, y left, z up; the mirror is above its camera, so rig_from_sensor is 180
// degrees about x; the high sensor is `baseline` metres above the low one, whose F is the rig
// origin.
//
//   RigSpec rig = load_rig("rigs/paper_stereo_10cm.yaml");  // scene_io.h
//   CatadioptricSensor low = rig.sensors[0].spec.make_sensor();
//   Rigid3d high_from_low = rig.high_from_low();
#include <Eigen/Core>
#include <string>
#include <vector>

#include "omni3d/model/hyperbolic_mirror.h"
#include "omni3d/model/rigid3.h"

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

  Rigid3d sensor_from_camera() const;
  CatadioptricSensor make_sensor() const;
  std::string invalid_reason() const;  // empty when usable; names the bad field
};

struct RigSensor {
  std::string name;  // "low", "high" (names the image files: NNNNNN_<name>.png)
  SensorSpec spec;
  Rigid3d rig_from_sensor;  // pose of the sensor frame (at F) in the rig frame
};

// One or two sensors. With two, sensors[0] is "low" and sensors[1] is "high".
struct RigSpec {
  std::string name;  // the file's stem
  std::vector<RigSensor> sensors;

  // x_in_high = high_from_low * x_in_low (paper eq 20). Requires two sensors.
  Rigid3d high_from_low() const;
  const RigSensor* find(const std::string& sensor_name) const;
};

// The rig_from_sensor of a sensor whose focus is `height` metres above the rig origin, mirror up.
Rigid3d stacked_rig_from_sensor(double height);

}  // namespace omni3d::sim
