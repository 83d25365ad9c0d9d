#pragma once
// A timed trajectory: world_from_body per time stamp (TUM's convention: the pose of the body in
// the world). Trajectories to compare are first associated by time stamp. Data only: their files
// (TUM, EuRoC, KITTI) are read and written by the pipelines layer (pipelines/tum.h,
// pipelines/trajectory_files.h).
//
//   Trajectory truth = ..., estimate = ...;   // e.g. pipelines::read_tum_file("slam.tum")
//   AssociatedPairs pairs = associate(estimate, truth, 1e-3);   // same-time poses, in order
#include <vector>

#include "omni3d/model/rigid3.h"

namespace omni3d::eval {

struct TimedPose {
  double t = 0.0;  // seconds
  Rigid3d world_from_body;
};
using Trajectory = std::vector<TimedPose>;

// The poses of `estimate` and `reference` whose time stamps agree within max_dt, in time order.
struct AssociatedPairs {
  std::vector<double> t;
  std::vector<Rigid3d> estimate, reference;
  int size() const { return static_cast<int>(t.size()); }
};
AssociatedPairs associate(const Trajectory& estimate, const Trajectory& reference,
                          double max_dt = 1e-3);

// Length of the reference path up to each pose (metres, cumulative; [0] = 0).
std::vector<double> distances_travelled(const std::vector<Rigid3d>& poses);

}  // namespace omni3d::eval
