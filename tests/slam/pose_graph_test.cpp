// Pose graph: exact relative measurements pull perturbed poses back to the truth; a loop edge
// spreads an accumulated error along the chain.
#include "omni3d/slam/pose_graph.h"

#include <gtest/gtest.h>

#include "synthetic_track.h"

namespace omni3d {
namespace {

std::vector<Rigid3d> square_loop() {
  std::vector<Rigid3d> poses;
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * M_PI * k / 16;
    poses.emplace_back(Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())),
                       Eigen::Vector3d(3 * std::cos(a), 3 * std::sin(a), 0));
  }
  return poses;
}

TEST(PoseGraph, ExactEdgesRecoverTheTruth) {
  const std::vector<Rigid3d> truth = square_loop();
  std::vector<PoseGraphEdge> edges;
  for (int i = 0; i < 16; ++i) {
    const int j = (i + 1) % 16;
    edges.push_back({i, j, truth[i].inverse() * truth[j], 1.0});
  }
  std::mt19937_64 rng(51);
  std::vector<Rigid3d> poses = truth;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    poses[k] = testing::random_pose(rng, 0.05, 0.1) * poses[k];
  }
  optimise_pose_graph(edges, &poses);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    EXPECT_LT((poses[k].translation - truth[k].translation).norm(), 1e-6) << k;
    EXPECT_LT(rotation_angle_between(poses[k], truth[k]), 1e-6) << k;
  }
}

TEST(PoseGraph, ALoopEdgeSpreadsTheDrift) {
  const std::vector<Rigid3d> truth = square_loop();
  // Odometry edges with a small scale error (2 % too long), the loop edge exact.
  std::vector<PoseGraphEdge> edges;
  std::vector<Rigid3d> poses = {truth[0]};
  for (int i = 0; i + 1 < 16; ++i) {
    Rigid3d rel = truth[i].inverse() * truth[i + 1];
    rel.translation *= 1.02;
    edges.push_back({i, i + 1, rel, 1.0});
    poses.push_back(poses.back() * rel);
  }
  const double before = (poses[15].translation - truth[15].translation).norm();
  edges.push_back({15, 0, truth[15].inverse() * truth[0], 10.0});
  optimise_pose_graph(edges, &poses);
  const double after = (poses[15].translation - truth[15].translation).norm();
  EXPECT_LT(after, 0.3 * before);
}

}  // namespace
}  // namespace omni3d
