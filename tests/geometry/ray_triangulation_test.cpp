// Triangulation of rays with their own origins (non-central sensors), from synthetic truth.
#include "omni3d/geometry/ray_triangulation.h"

#include <gtest/gtest.h>

#include <random>

namespace omni3d {
namespace {

Ray3 ray_through(const Eigen::Vector3d& origin, const Eigen::Vector3d& point) {
  return {origin, (point - origin).normalized()};
}

TEST(RayTriangulation, MeetingRaysGiveTheirCommonPointAndDepths) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d point(3 * u(rng), 3 * u(rng), 3 * u(rng));
    const Eigen::Vector3d oa(0.01 * u(rng), 0.01 * u(rng), 0.0);
    const Eigen::Vector3d ob(0.01 * u(rng), 0.01 * u(rng), -0.1);
    const RayTriangulation t =
        triangulate_rays_midpoint(ray_through(oa, point), ray_through(ob, point));
    ASSERT_TRUE(t.in_front());
    EXPECT_LT((t.point - point).norm(), 1e-10);
    EXPECT_NEAR(t.depth_a, (point - oa).norm(), 1e-10);
    EXPECT_NEAR(t.depth_b, (point - ob).norm(), 1e-10);
    EXPECT_LT(t.gap_m, 1e-10);
  }
}

// Two skew lines: x axis at z = 0 and the y axis shifted to z = 1 and x = 2: the common
// perpendicular joins (2, 0, 0) and (2, 0, 1).
TEST(RayTriangulation, SkewRaysGiveTheMidpointOfTheCommonPerpendicular) {
  const Ray3 a{Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d::UnitX()};
  const Ray3 b{Eigen::Vector3d(2, -3, 1), Eigen::Vector3d::UnitY()};
  const RayTriangulation t = triangulate_rays_midpoint(a, b);
  ASSERT_TRUE(t.valid);
  EXPECT_LT((t.point - Eigen::Vector3d(2, 0, 0.5)).norm(), 1e-12);
  EXPECT_NEAR(t.gap_m, 1.0, 1e-12);
  EXPECT_NEAR(t.depth_a, 3.0, 1e-12);
  EXPECT_NEAR(t.depth_b, 3.0, 1e-12);
}

TEST(RayTriangulation, ParallelRaysAreInvalidAndBehindIsNotInFront) {
  const Ray3 a{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  EXPECT_FALSE(
      triangulate_rays_midpoint(a, {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d::UnitX()}).valid);
  const RayTriangulation behind = triangulate_rays_midpoint(
      a, ray_through(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(-2, 0, 0)));
  EXPECT_TRUE(behind.valid);
  EXPECT_FALSE(behind.in_front());
}

TEST(RayTriangulation, TransformedMovesOriginAndTurnsDirection) {
  const Rigid3d pose(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())),
                     Eigen::Vector3d(1, 2, 3));
  const Ray3 r = transformed(pose, {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::UnitX()});
  EXPECT_LT((r.origin - Eigen::Vector3d(1, 3, 3)).norm(), 1e-12);
  EXPECT_LT((r.direction - Eigen::Vector3d::UnitY()).norm(), 1e-12);
}

}  // namespace
}  // namespace omni3d
