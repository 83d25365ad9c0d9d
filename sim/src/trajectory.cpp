#include "omni3d/sim/trajectory.h"

#include <cmath>
#include <stdexcept>

#include "omni3d/io/limits.h"
#include "omni3d/sim/texture.h"

namespace omni3d::sim {

namespace {

// Upright rig pose at (x, y, height) heading along `heading` (radians about z from x).
Rigid3d planar_pose(const Eigen::Vector2d& xy, double heading, double height) {
  return Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ())),
                 Eigen::Vector3d(xy.x(), xy.y(), height));
}

// Centripetal Catmull-Rom point between p1 and p2 at u in [0, 1].
Eigen::Vector2d catmull_rom(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                            const Eigen::Vector2d& p2, const Eigen::Vector2d& p3, double u) {
  auto knot = [](double t, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return t + std::max(1e-9, std::sqrt((b - a).norm()));
  };
  const double t0 = 0, t1 = knot(t0, p0, p1), t2 = knot(t1, p1, p2), t3 = knot(t2, p2, p3);
  const double t = t1 + u * (t2 - t1);
  const Eigen::Vector2d a1 = (t1 - t) / (t1 - t0) * p0 + (t - t0) / (t1 - t0) * p1;
  const Eigen::Vector2d a2 = (t2 - t) / (t2 - t1) * p1 + (t - t1) / (t2 - t1) * p2;
  const Eigen::Vector2d a3 = (t3 - t) / (t3 - t2) * p2 + (t - t2) / (t3 - t2) * p3;
  const Eigen::Vector2d b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2;
  const Eigen::Vector2d b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3;
  return (t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2;
}

// A dense polyline of the path (x, y), to be resampled by arc length.
std::vector<Eigen::Vector2d> path_polyline(const TrajectorySpec& spec) {
  std::vector<Eigen::Vector2d> points;
  const int kDense = 2000;
  if (spec.kind == TrajectorySpec::Kind::kLine) {
    points = {spec.start, spec.end};
  } else if (spec.kind == TrajectorySpec::Kind::kLoop) {
    const int count = static_cast<int>(std::ceil(kDense * spec.laps));
    for (int i = 0; i <= count; ++i) {
      const double phi = 2.0 * M_PI * spec.laps * i / count;
      points.push_back(spec.centre + Eigen::Vector2d(spec.radii.x() * std::cos(phi),
                                                     spec.radii.y() * std::sin(phi)));
    }
  } else {
    const std::vector<Eigen::Vector2d>& w = spec.waypoints;
    const int n = static_cast<int>(w.size());
    const int segments = spec.closed ? n : n - 1;
    // Open splines get phantom end points reflected through the first and last waypoints.
    auto at = [&](int i) -> Eigen::Vector2d {
      if (spec.closed) return w[(i % n + n) % n];
      if (i < 0) return 2.0 * w[0] - w[1];
      if (i >= n) return 2.0 * w[n - 1] - w[n - 2];
      return w[i];
    };
    const int per_segment = std::max(10, kDense / segments);
    for (int s = 0; s < segments; ++s) {
      for (int k = 0; k < per_segment; ++k) {
        points.push_back(catmull_rom(at(s - 1), at(s), at(s + 1), at(s + 2),
                                     static_cast<double>(k) / per_segment));
      }
    }
    points.push_back(spec.closed ? w[0] : w[n - 1]);
  }
  return points;
}

std::vector<double> arc_lengths(const std::vector<Eigen::Vector2d>& points) {
  std::vector<double> arc(points.size(), 0.0);
  for (size_t i = 1; i < points.size(); ++i)
    arc[i] = arc[i - 1] + (points[i] - points[i - 1]).norm();
  return arc;
}

double path_frame_count(double path_length, const TrajectorySpec& spec) {
  return std::floor(path_length / (spec.speed / spec.frame_rate) + 1e-9) + 1;
}

}  // namespace

double trajectory_frame_count(const TrajectorySpec& spec) {
  if (spec.kind == TrajectorySpec::Kind::kPoses) return static_cast<double>(spec.poses.size());
  return path_frame_count(arc_lengths(path_polyline(spec)).back(), spec);
}

std::vector<TrajectoryFrame> sample_trajectory(const TrajectorySpec& spec) {
  const double frame_count = trajectory_frame_count(spec);
  if (!(frame_count >= 1 && frame_count <= limits::kMaxFrames)) {
    throw std::invalid_argument("trajectory " + spec.name + ": " + std::to_string(frame_count) +
                                " frames, outside [1, " + std::to_string(limits::kMaxFrames) + "]");
  }
  std::vector<TrajectoryFrame> frames;
  if (spec.kind == TrajectorySpec::Kind::kPoses) {
    for (size_t i = 0; i < spec.poses.size(); ++i) {
      frames.push_back({static_cast<double>(i) / spec.frame_rate, spec.poses[i]});
    }
    return frames;
  }
  const std::vector<Eigen::Vector2d> points = path_polyline(spec);
  const std::vector<double> arc = arc_lengths(points);
  const double step = spec.speed / spec.frame_rate;
  const int count = static_cast<int>(frame_count);
  size_t segment = 0;
  for (int k = 0; k < count; ++k) {
    const double s = k * step;
    while (segment + 2 < points.size() && arc[segment + 1] < s) ++segment;
    const double length = arc[segment + 1] - arc[segment];
    const double u = length > 0 ? (s - arc[segment]) / length : 0.0;
    const Eigen::Vector2d tangent = points[segment + 1] - points[segment];
    const Eigen::Vector2d xy = points[segment] + u * tangent;
    frames.push_back(
        {k / spec.frame_rate, planar_pose(xy, std::atan2(tangent.y(), tangent.x()), spec.height)});
  }
  return frames;
}

std::vector<TrajectoryFrame> simulate_odometry(const std::vector<TrajectoryFrame>& frames,
                                               const OdometryNoise& noise, std::uint64_t seed) {
  std::vector<TrajectoryFrame> out;
  if (frames.empty()) return out;
  auto normal = [&](std::int64_t i, std::int64_t field) {
    const double u1 = 1.0 - hash_uniform(seed, i, 2 * field);
    const double u2 = hash_uniform(seed, i, 2 * field + 1);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  };
  auto heading_of = [](const Rigid3d& pose) {
    const Eigen::Vector3d x = pose.rotation * Eigen::Vector3d::UnitX();
    return std::atan2(x.y(), x.x());
  };
  Eigen::Vector2d xy = frames[0].world_from_rig.translation.head<2>();
  double heading = heading_of(frames[0].world_from_rig);
  const double height = frames[0].world_from_rig.translation.z();
  out.push_back({frames[0].time, planar_pose(xy, heading, height)});
  for (size_t i = 1; i < frames.size(); ++i) {
    // True motion in the previous frame's heading: forward distance, sideways, turn.
    const Rigid3d& a = frames[i - 1].world_from_rig;
    const Rigid3d& b = frames[i].world_from_rig;
    const double true_heading_a = heading_of(a);
    const Eigen::Vector2d delta = (b.translation - a.translation).head<2>();
    const Eigen::Rotation2Dd to_a(-true_heading_a);
    const Eigen::Vector2d local = to_a * delta;
    const double turn = std::remainder(heading_of(b) - true_heading_a, 2.0 * M_PI);
    const double distance = local.norm();
    const auto index = static_cast<std::int64_t>(i);
    const double noisy_scale = 1.0 + noise.distance_sigma_per_m * normal(index, 0) /
                                         std::sqrt(std::max(distance, 1e-12)) * (distance > 0);
    const double heading_error =
        noise.heading_sigma_per_m * std::sqrt(distance) * normal(index, 1) +
        noise.heading_sigma_per_rad * std::sqrt(std::abs(turn)) * normal(index, 2);
    xy += Eigen::Rotation2Dd(heading) * (local * noisy_scale);
    heading += turn + heading_error;
    out.push_back({frames[i].time, planar_pose(xy, heading, height)});
  }
  return out;
}

}  // namespace omni3d::sim
