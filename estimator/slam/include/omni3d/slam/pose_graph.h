#pragma once
// Pose-graph optimisation (after Ceres' examples/slam/pose_graph_3d): keyframe poses linked by
// measured relative motions (consecutive keyframes, loop closures); the first pose is held.
// Used to spread a loop closure's correction along the loop before the global BA.
//
//   std::vector<Rigid3d> world_from_kf = ...;
//   std::vector<PoseGraphEdge> edges = {{i, j, kf_i_from_kf_j, weight}, ...};
//   optimise_pose_graph(edges, &world_from_kf);
#include <vector>

#include "omni3d/model/rigid3.h"

namespace omni3d {

struct PoseGraphEdge {
  int from = -1, to = -1;
  Rigid3d from_from_to;  // measured pose of `to` in the frame of `from`
  double weight = 1.0;   // on both the rotation and the translation residuals
};

// Levenberg-Marquardt on residuals [2 vec(q_err), t_err] * weight; poses[0] held. Returns the
// final cost.
double optimise_pose_graph(const std::vector<PoseGraphEdge>& edges, std::vector<Rigid3d>* poses);

}  // namespace omni3d
