#pragma once
// The physical-model tests' sensor (tests/stereo/physical_stereo_test.cpp,
// tests/slam/physical_slam_test.cpp): the paper's mirror seen by a 1024 x 1024 camera whose rim
// fills 95 % of the half-width, its centre `offset_mm` from F' and tilted by `tilt_deg` about the
// camera's x axis.
#include <Eigen/Geometry>
#include <cmath>

#include "omni3d/model/hyperbolic_mirror.h"

namespace omni3d::testing {

inline HyperbolicMirror mirror() { return HyperbolicMirror{0.0281, 0.0234, 0.03}; }

inline PinholeCamera camera() {
  const HyperbolicMirror m = mirror();
  PinholeCamera c;
  c.width = c.height = 1024;
  c.fx = c.fy = 0.95 * 512.0 * (m.d() - m.surface_z(m.rim_radius)) / m.rim_radius;
  c.cx = c.cy = 511.5;
  return c;
}

inline CatadioptricSensor placed(const Eigen::Vector3d& offset_mm, double tilt_deg) {
  const Rigid3d nominal = CatadioptricSensor::nominal_placement(mirror());
  const Eigen::Quaterniond tilt(
      Eigen::AngleAxisd(tilt_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()));
  return CatadioptricSensor(
      mirror(), camera(), Rigid3d(nominal.rotation * tilt, nominal.translation + 1e-3 * offset_mm));
}

}  // namespace omni3d::testing
