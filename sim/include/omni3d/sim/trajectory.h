#pragma once
// Where the rig is at each frame, and the simulated wheel odometry along it.
//
// A trajectory is either an explicit list of rig poses (a calibration set, a rail with steps) or
// a path sampled at a frame rate: a straight line, a closed loop (circle or ellipse), or a
// Catmull-Rom spline through waypoints. On a path the rig's x axis (forward) follows the tangent
// in the horizontal plane and z stays up, like a wheeled robot's.
//
//   TrajectorySpec spec = load_trajectory("scenes/trajectories/facade_loop.yaml");  // scene_io.h
//   std::vector<TrajectoryFrame> frames = sample_trajectory(spec);
//   std::vector<TrajectoryFrame> odom = simulate_odometry(frames, spec.odometry, seed);
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "omni3d/model/rigid3.h"

namespace omni3d::sim {

struct TrajectoryFrame {
  double time = 0.0;  // seconds from the first frame
  Rigid3d world_from_rig;
};

// Wheel odometry noise: each frame-to-frame motion (distance d, heading change dtheta) gets
// zero-mean Gaussian errors whose variance grows linearly with d (and |dtheta|), so a sigma is the
// std after 1 m (1 rad) of motion; the noisy steps are integrated from the true first pose.
struct OdometryNoise {
  double distance_sigma_per_m = 0.02;   // std of the distance error after 1 m (metres)
  double heading_sigma_per_m = 0.01;    // std of the heading error after 1 m (rad)
  double heading_sigma_per_rad = 0.02;  // std of the heading error after 1 rad turned (rad)
};

struct TrajectorySpec {
  enum class Kind { kPoses, kLine, kLoop, kSpline };
  std::string name;  // the file's stem
  Kind kind = Kind::kPoses;
  double frame_rate = 1.0;  // frames per second on paths (and the time step of explicit poses)
  double speed = 0.5;       // metres per second along paths
  double height = 0.0;      // z of the rig origin on paths (line, loop, spline), metres

  std::vector<Rigid3d> poses;  // kPoses: world_from_rig of each frame

  // kLine: from start to end (x, y on the ground plane).
  Eigen::Vector2d start = Eigen::Vector2d::Zero(), end = Eigen::Vector2d(1, 0);
  // kLoop: ellipse centre, semi-axes along x and y, number of laps (1 = closed once).
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d radii = Eigen::Vector2d(1, 1);
  double laps = 1.0;
  // kSpline: waypoints (x, y), passed through in order by a centripetal Catmull-Rom spline.
  std::vector<Eigen::Vector2d> waypoints;
  bool closed = false;  // kSpline: join the last waypoint back to the first

  OdometryNoise odometry;
};

// The number of frames sample_trajectory gives, as a double so that an absurd path (1 km at
// 1 um per frame) is measured rather than overflowing; at least 1.
double trajectory_frame_count(const TrajectorySpec& spec);
// Every frame; std::invalid_argument when there would be more than limits::kMaxFrames
// (parse_trajectory refuses such files with their line first).
std::vector<TrajectoryFrame> sample_trajectory(const TrajectorySpec& spec);
// Noisy wheel odometry integrated from frames[0]'s pose (planar: x, y, heading). Seeded.
std::vector<TrajectoryFrame> simulate_odometry(const std::vector<TrajectoryFrame>& frames,
                                               const OdometryNoise& noise, std::uint64_t seed);

}  // namespace omni3d::sim
