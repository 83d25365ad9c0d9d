#pragma once
// Small scenes and sensors shared by the sim tests (kept small so the suite stays fast).
#include <cmath>

#include "omni3d/sim/design.h"
#include "omni3d/sim/render.h"
#include "omni3d/sim/scene.h"

namespace omni3d::sim::testing {

// The paper-like sensor (designs/paper_stereo_10cm.yaml) scaled to `size` x `size` pixels.
inline SensorSpec small_sensor(int size, double body_radius = 0.015) {
  SensorSpec s;
  s.mirror = HyperbolicMirror{0.0281, 0.0234, 0.030};
  s.camera.fx = s.camera.fy = 1350.0 * size / 1024.0;
  s.camera.cx = s.camera.cy = 0.5 * (size - 1);
  s.camera.width = s.camera.height = size;
  s.camera_body_radius = body_radius;
  return s;
}

// A board facing the rig origin, its centre `distance` metres away at `elevation` radians above
// the rig's horizontal plane, toward azimuth `azimuth` (rig frame: x forward, z up).
inline SceneObject facing_board(const std::string& name, const CheckerboardPattern& pattern,
                                double distance, double azimuth, double elevation) {
  const Eigen::Vector3d centre(distance * std::cos(elevation) * std::cos(azimuth),
                               distance * std::cos(elevation) * std::sin(azimuth),
                               distance * std::sin(elevation));
  const Eigen::Vector3d z_axis = -centre.normalized();
  const Eigen::Vector3d x_axis = Eigen::Vector3d::UnitZ().cross(z_axis).normalized();
  const Eigen::Vector3d y_axis = z_axis.cross(x_axis);
  Eigen::Matrix3d r;
  r << x_axis, y_axis, z_axis;
  const Eigen::Vector3d origin = centre - 0.5 * (pattern.inner_cols - 1) * pattern.square * x_axis -
                                 0.5 * (pattern.inner_rows - 1) * pattern.square * y_axis;
  SceneObject object;
  object.name = name;
  object.world_from_object = Rigid3d(r, origin);
  object.shape = BoardObject{pattern};
  return object;
}

inline SensorDesign mono_design(const SensorSpec& spec) {
  SensorDesign design;
  design.name = "test_mono";
  design.sensors.push_back({"low", spec, stacked_rig_from_sensor(0.0)});
  return design;
}

}  // namespace omni3d::sim::testing
