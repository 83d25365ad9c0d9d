#include "omni3d/geometry/triangulation.h"

#include <gtest/gtest.h>

#include "omni3d/io/error.h"
#include "synthetic_bearings.h"

namespace omni3d {
namespace {

using testing::make_pairs;
using testing::perturb;
using testing::random_pose;

double squared_angular_cost(const Triangulation& t) {
  return t.angular_error_a * t.angular_error_a + t.angular_error_b * t.angular_error_b;
}

TEST(Triangulation, ExactOnNoiseFreeBearingsBothMethods) {
  std::mt19937_64 rng(21);
  const Rigid3d truth = random_pose(rng, M_PI, 0.1);
  const auto pairs = make_pairs(rng, truth, 200, M_PI, 0.5, 10.0);
  for (size_t i = 0; i < pairs.low.size(); ++i) {
    for (const Triangulation& t :
         {triangulate_midpoint(truth, pairs.low[i], pairs.high[i]),
          triangulate_optimal_angular(truth, pairs.low[i], pairs.high[i])}) {
      if (!t.valid) continue;  // a point on the baseline's line
      const double range = pairs.points_in_low[i].norm();
      EXPECT_TRUE(t.in_front());
      EXPECT_LT((t.point_in_a - pairs.points_in_low[i]).norm(), 1e-8 * range * range);
    }
  }
}

TEST(Triangulation, OptimalAngularNeverWorseThanMidpointInAngle) {
  std::mt19937_64 rng(22);
  const Rigid3d truth = random_pose(rng, 0.3, 0.1);
  const auto pairs = make_pairs(rng, truth, 300, M_PI, 0.5, 10.0);
  int compared = 0;
  double total_mid = 0.0, total_opt = 0.0;
  for (size_t i = 0; i < pairs.low.size(); ++i) {
    const Eigen::Vector3d low = perturb(rng, pairs.low[i], 2e-3);
    const Eigen::Vector3d high = perturb(rng, pairs.high[i], 2e-3);
    const Triangulation mid = triangulate_midpoint(truth, low, high);
    const Triangulation opt = triangulate_optimal_angular(truth, low, high);
    if (!mid.in_front() || !opt.in_front()) continue;
    ++compared;
    EXPECT_LE(squared_angular_cost(opt), squared_angular_cost(mid) * (1 + 1e-9) + 1e-20);
    total_mid += squared_angular_cost(mid);
    total_opt += squared_angular_cost(opt);
  }
  EXPECT_GT(compared, 250);
  EXPECT_LT(total_opt, total_mid);
}

TEST(Triangulation, PointBehindARayIsReportedNotInFront) {
  const Rigid3d high_from_low(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, -0.1));
  const Eigen::Vector3d point(1.0, 0.0, 0.5);
  const Eigen::Vector3d low = point.normalized();
  const Eigen::Vector3d high = -(high_from_low * point).normalized();  // the opposite direction
  EXPECT_FALSE(triangulate_midpoint(high_from_low, low, high).in_front());
  EXPECT_FALSE(triangulate_optimal_angular(high_from_low, low, high).in_front());
}

TEST(Triangulation, ParallelRaysAreInvalidAndZeroBaselineThrows) {
  const Rigid3d high_from_low(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, -0.1));
  const Eigen::Vector3d along(1.0, 0.0, 0.0);
  EXPECT_FALSE(triangulate_midpoint(high_from_low, along, along).valid);
  const Rigid3d zero;
  EXPECT_THROW(triangulate_midpoint(zero, along, along), EstimationError);
  EXPECT_THROW(triangulate_optimal_angular(zero, along, along), EstimationError);
}

}  // namespace
}  // namespace omni3d
