#include "omni3d/sim/design.h"

#include <cmath>
#include <stdexcept>

namespace omni3d::sim {

namespace {

Eigen::Quaterniond rotation_from_vector(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle));
}

}  // namespace

WideAngleLens SensorSpec::make_lens() const {
  if (!lens) throw std::logic_error("SensorSpec::make_lens: the sensor has a mirror");
  return WideAngleLens(*lens, camera);
}

Rigid3d SensorSpec::sensor_from_camera() const {
  if (lens) return Rigid3d();
  const Rigid3d nominal = CatadioptricSensor::nominal_placement(mirror);
  return Rigid3d(nominal.rotation * rotation_from_vector(placement.tilt),
                 nominal.translation + placement.offset);
}

CatadioptricSensor SensorSpec::make_sensor() const {
  if (lens) throw std::logic_error("SensorSpec::make_sensor: a wide-angle lens has no mirror");
  return CatadioptricSensor(mirror, camera, sensor_from_camera());
}

std::string SensorSpec::invalid_reason() const {
  if (lens) {
    if (auto reason = camera.invalid_reason(); !reason.empty()) return reason;
    return make_lens().invalid_reason();
  }
  if (auto reason = mirror.invalid_reason(); !reason.empty()) return reason;
  if (auto reason = camera.invalid_reason(); !reason.empty()) return reason;
  if (!placement.offset.allFinite() || !placement.tilt.allFinite()) {
    return "placement must be finite";
  }
  if (!(camera_body_radius >= 0.0)) return "camera_body_radius must be >= 0";
  // The camera centre must stay outside the mirror (on the camera side of its surface).
  const Eigen::Vector3d centre = sensor_from_camera().translation;
  const double r = std::hypot(centre.x(), centre.y());
  if (r <= mirror.rim_radius && centre.z() <= mirror.surface_z(r)) {
    return "placement puts the camera centre behind the mirror";
  }
  return "";
}

Rigid3d SensorDesign::high_from_low() const {
  const Rigid3d& rig_from_low = sensors.at(0).rig_from_sensor;
  const Rigid3d& rig_from_high = sensors.at(1).rig_from_sensor;
  return rig_from_high.inverse() * rig_from_low;
}

const DesignSensor* SensorDesign::find(const std::string& sensor_name) const {
  for (const DesignSensor& sensor : sensors) {
    if (sensor.name == sensor_name) return &sensor;
  }
  return nullptr;
}

Rigid3d stacked_rig_from_sensor(double height) {
  // 180 degrees about x: sensor z (toward the camera, below the mirror) is rig -z.
  return Rigid3d(Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, height));
}

Rigid3d rig_from_lens(double right) {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, -1, 0);  // camera x (right)
  r.col(1) = Eigen::Vector3d(0, 0, -1);  // camera y (down)
  r.col(2) = Eigen::Vector3d(1, 0, 0);   // optical axis (forward)
  return Rigid3d(Eigen::Quaterniond(r), Eigen::Vector3d(0.0, -right, 0.0));
}

}  // namespace omni3d::sim
