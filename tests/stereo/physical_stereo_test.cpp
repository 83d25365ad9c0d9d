// The rig with the physical (non-central) model, from synthetic truth: two displaced and tilted
// sensors, board corners and points projected through the exact reflection
// (CatadioptricSensor::project_exact), the board poses, the relative pose and triangulated points
// recovered; the unified model of the same sensors cannot do as well.
#include "omni3d/stereo/physical_stereo.h"
#include "placed_sensor.h"

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "omni3d/board/board.h"
#include "omni3d/geometry/triangulation.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

using Model = PhysicalCamera<double>;

using testing::camera;
using testing::mirror;
using testing::placed;

// The paper's stacked rig: the high sensor 10 cm above, both sensor frames z down (the rig's
// sensors at heights 0 and 0.1 with rig_from_sensor = (180 degrees about x, (0, 0, h))).
Rigid3d high_from_low() {
  return Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 0.1));
}

// A 9 x 6 board at `centre` (low frame) facing the sensors' axis.
Rigid3d low_from_board(const Eigen::Vector3d& centre) {
  const Eigen::Vector3d z = Eigen::Vector3d(-centre.x(), -centre.y(), 0.0).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z).normalized();
  Eigen::Matrix3d r;
  r << x, z.cross(x), z;
  const BoardSpec board{9, 6, 0.04};
  return Rigid3d(Eigen::Quaterniond(r), centre - r * board.points()[board.points().size() / 2]);
}

std::vector<Eigen::Vector2d> corners(const CatadioptricSensor& sensor, const Rigid3d& from_board,
                                     double noise_px, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector3d& p : BoardSpec{9, 6, 0.04}.points()) {
    Eigen::Vector2d px;
    EXPECT_TRUE(sensor.project_exact(from_board * p, &px));
    const double du = noise(rng), dv = noise(rng);
    out.push_back(px + Eigen::Vector2d(du, dv));
  }
  return out;
}

struct Pair {
  CatadioptricSensor low = placed({2, 0, 1}, 0.5), high = placed({-1, 1.5, -0.5}, -0.4);
};

std::vector<StereoView> views(const Pair& pair, double noise_px, std::mt19937_64& rng) {
  std::vector<StereoView> out;
  for (const Eigen::Vector3d& centre :
       {Eigen::Vector3d(0.8, 0.0, 0.15), Eigen::Vector3d(0.35, 0.65, 0.25),
        Eigen::Vector3d(-0.4, 0.7, 0.05), Eigen::Vector3d(-0.85, 0.0, 0.3),
        Eigen::Vector3d(-0.35, -0.7, 0.2), Eigen::Vector3d(0.45, -0.6, 0.1)}) {
    const Rigid3d pose = low_from_board(centre);
    out.push_back({"board" + std::to_string(out.size()), BoardSpec{9, 6, 0.04}.points(),
                   corners(pair.low, pose, noise_px, rng),
                   corners(pair.high, high_from_low() * pose, noise_px, rng), false});
  }
  return out;
}

TEST(PhysicalStereo, BoardPoseIsExactOnNoiseFreeCorners) {
  const Pair pair;
  std::mt19937_64 rng(1);
  const Rigid3d truth = low_from_board(Eigen::Vector3d(0.5, -0.4, 0.2));
  const Rigid3d pose =
      estimate_board_pose_physical(Model::from_sensor(pair.low), corners(pair.low, truth, 0.0, rng),
                                   BoardSpec{9, 6, 0.04}.points());
  EXPECT_LT((pose.translation - truth.translation).norm(), 1e-9);
  EXPECT_LT(pose.rotation.angularDistance(truth.rotation), 1e-9);
}

TEST(PhysicalStereo, RecoversTheRigOnNoiseFreeCorners) {
  const Pair pair;
  std::mt19937_64 rng(2);
  const PhysicalStereoReport r = calibrate_stereo_physical(
      Model::from_sensor(pair.low), Model::from_sensor(pair.high), views(pair, 0.0, rng));
  EXPECT_LT((r.rig.high_from_low.translation - high_from_low().translation).norm(), 1e-9);
  EXPECT_LT(r.rig.high_from_low.rotation.angularDistance(high_from_low().rotation), 1e-9);
  EXPECT_LT(r.rms_px, 1e-6);
}

TEST(PhysicalStereo, BaselineWithinThreeSigmaAtATenthOfAPixel) {
  const Pair pair;
  std::mt19937_64 rng(3);
  const PhysicalStereoReport r = calibrate_stereo_physical(
      Model::from_sensor(pair.low), Model::from_sensor(pair.high), views(pair, 0.1, rng));
  ASSERT_TRUE(r.covariance_ok);
  EXPECT_GT(r.baseline_std_m, 1e-6);
  EXPECT_LT(r.baseline_std_m, 1e-3);
  EXPECT_LT(std::abs(r.rig.high_from_low.translation.norm() - 0.1), 3 * r.baseline_std_m);
  EXPECT_NEAR(r.rms_px, 0.1 * std::sqrt(2.0), 0.02);  // per corner in 2-D
}

// Points at 0.5-10 m all round, their exact pixels in both sensors: the physical rig gives them
// back to 1e-7 of their range; the unified model of the same (non-central) sensors, exact at F',
// misses by more than 1e-4.
TEST(PhysicalStereo, TriangulatesExactPixelsWhereTheUnifiedModelCannot) {
  const Pair pair;
  const PhysicalRig rig{Model::from_sensor(pair.low), Model::from_sensor(pair.high),
                        high_from_low()};
  const UnifiedCamera<double> unified = pair.low.unified_camera();
  double worst_physical = 0.0, worst_unified = 0.0;
  for (double range : {0.5, 2.0, 10.0}) {
    for (int a = 0; a < 12; ++a) {
      const double az = 2 * M_PI * a / 12;
      const Eigen::Vector3d point(range * std::cos(az), range * std::sin(az), 0.05 + 0.15 * range);
      Eigen::Vector2d low, high;
      ASSERT_TRUE(pair.low.project_exact(point, &low));
      ASSERT_TRUE(pair.high.project_exact(high_from_low() * point, &high));
      const PhysicalPoint p = triangulate_physical(rig, low, high);
      ASSERT_TRUE(p.ok);
      worst_physical = std::max(worst_physical, (p.refined_in_low - point).norm() / range);
      EXPECT_LT(p.rms_px, 1e-6);
      Eigen::Vector3d bl, bh;
      ASSERT_TRUE(unified.lift(low, &bl) && unified.lift(high, &bh));
      const Triangulation u = triangulate_optimal_angular(high_from_low(), bl, bh);
      worst_unified = std::max(worst_unified, (u.point_in_a - point).norm() / range);
    }
  }
  EXPECT_LT(worst_physical, 1e-7);
  EXPECT_GT(worst_unified, 1e-4);
}

// With noise, the refinement lowers the reprojection error of the rays' midpoint at every point
// (the midpoint of two nearly symmetric rays is already close to the optimum: by about 0.5 %).
TEST(PhysicalStereo, RefinementLowersTheMidpointsReprojectionError) {
  const Pair pair;
  const PhysicalRig rig{Model::from_sensor(pair.low), Model::from_sensor(pair.high),
                        high_from_low()};
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.5);
  double mid_sum = 0.0, refined_sum = 0.0;
  int lowered = 0;
  for (int i = 0; i < 40; ++i) {
    const double az = 2 * M_PI * i / 40;
    const Eigen::Vector3d point(2 * std::cos(az), 2 * std::sin(az), 0.4);
    Eigen::Vector2d low, high;
    ASSERT_TRUE(pair.low.project_exact(point, &low));
    ASSERT_TRUE(pair.high.project_exact(high_from_low() * point, &high));
    const double n0 = noise(rng), n1 = noise(rng), n2 = noise(rng), n3 = noise(rng);
    low += Eigen::Vector2d(n0, n1);
    high += Eigen::Vector2d(n2, n3);
    const PhysicalPoint p = triangulate_physical(rig, low, high);
    ASSERT_TRUE(p.ok);
    std::array<double, 2> cost{};
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d& x = k == 0 ? p.midpoint_in_low : p.refined_in_low;
      Eigen::Vector2d a, b;
      ASSERT_TRUE(rig.low.project(x, &a) && rig.high.project(high_from_low() * x, &b));
      cost[k] = (a - low).squaredNorm() + (b - high).squaredNorm();
    }
    EXPECT_NEAR(p.rms_px, std::sqrt(cost[1] / 2), 1e-9);
    lowered += cost[1] < cost[0] ? 1 : 0;
    mid_sum += cost[0];
    refined_sum += cost[1];
  }
  EXPECT_EQ(lowered, 40);
  EXPECT_LT(refined_sum, 0.999 * mid_sum);
}

TEST(PhysicalStereo, NoViewsOrAnAmbiguousOrderIsAnEstimationError) {
  const Pair pair;
  const Model low = Model::from_sensor(pair.low), high = Model::from_sensor(pair.high);
  EXPECT_THROW(calibrate_stereo_physical(low, high, {}), EstimationError);
  std::mt19937_64 rng(6);
  std::vector<StereoView> v = views(pair, 0.0, rng);
  v[2].order_ambiguous = true;
  EXPECT_THROW(calibrate_stereo_physical(low, high, v), EstimationError);
  v[2].order_ambiguous = false;
  v[1].corners_high.pop_back();
  EXPECT_THROW(calibrate_stereo_physical(low, high, v), EstimationError);
}

}  // namespace
}  // namespace omni3d
