#include "omni3d/slam/odometry.h"

#include <algorithm>
#include <cmath>

namespace omni3d {

std::string OdometryNoise::invalid_reason() const {
  for (double s : {distance_sigma_per_m, heading_sigma_per_m, heading_sigma_per_rad,
                   out_of_plane_sigma_per_m}) {
    if (!(std::isfinite(s) && s >= 0)) return "odometry sigmas must be finite and >= 0";
  }
  if (!(floor_m > 0 && floor_rad > 0 && std::isfinite(floor_m) && std::isfinite(floor_rad))) {
    return "odometry floors must be finite and > 0";
  }
  return "";
}

Eigen::Matrix<double, 6, 1> odometry_sigma(const Rigid3d& body_motion, const OdometryNoise& n) {
  const double d = body_motion.translation.head<2>().norm();
  const Eigen::Vector3d x = body_motion.rotation * Eigen::Vector3d::UnitX();
  const double turn = std::abs(std::atan2(x.y(), x.x()));
  const double heading = std::sqrt(n.heading_sigma_per_m * n.heading_sigma_per_m * d +
                                   n.heading_sigma_per_rad * n.heading_sigma_per_rad * turn);
  const auto with_floor = [](double s, double floor) { return std::sqrt(s * s + floor * floor); };
  const double out_of_plane = n.out_of_plane_sigma_per_m * std::sqrt(d);
  Eigen::Matrix<double, 6, 1> sigma;
  sigma << with_floor(n.distance_sigma_per_m * std::sqrt(d), n.floor_m),
      with_floor(heading * d / std::sqrt(3.0), n.floor_m), with_floor(out_of_plane, n.floor_m),
      with_floor(out_of_plane, n.floor_rad), with_floor(out_of_plane, n.floor_rad),
      with_floor(heading, n.floor_rad);
  return sigma;
}

bool Odometry::world_from_body(double t, Rigid3d* out) const {
  constexpr double kSlack = 1e-6;
  if (poses.empty() || t < poses.front().t - kSlack || t > poses.back().t + kSlack) return false;
  const auto after = std::lower_bound(poses.begin(), poses.end(), t,
                                      [](const eval::TimedPose& p, double v) { return p.t < v; });
  if (after == poses.begin() || after == poses.end() || after->t - t <= kSlack) {
    *out = (after == poses.end() ? poses.back() : *after).world_from_body;
    return true;
  }
  const eval::TimedPose& a = *(after - 1);
  const double f = (t - a.t) / (after->t - a.t);
  *out = Rigid3d(a.world_from_body.rotation.slerp(f, after->world_from_body.rotation),
                 a.world_from_body.translation +
                     f * (after->world_from_body.translation - a.world_from_body.translation));
  return true;
}

bool Odometry::motion(double a, double b, RelativeMotion* out) const {
  Rigid3d world_from_a, world_from_b;
  if (!world_from_body(a, &world_from_a) || !world_from_body(b, &world_from_b)) return false;
  out->from_body_to_body = world_from_a.inverse() * world_from_b;
  out->body_from_low = body_from_low;
  out->sigma = odometry_sigma(out->from_body_to_body, noise);
  return true;
}

Rigid3d low_motion(const RelativeMotion& m) {
  return m.body_from_low.inverse() * m.from_body_to_body * m.body_from_low;
}

}  // namespace omni3d
