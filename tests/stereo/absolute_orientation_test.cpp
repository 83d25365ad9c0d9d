#include "omni3d/stereo/absolute_orientation.h"

#include <gtest/gtest.h>

#include <random>

#include "omni3d/io/error.h"

namespace omni3d {
namespace {

TEST(AbsoluteOrientation, ExactOnNoiseFreePoints) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const Rigid3d truth(
      Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Vector3d(0.1, -0.2, 0.3));
  std::vector<Eigen::Vector3d> a, b;
  for (int i = 0; i < 30; ++i) {
    a.emplace_back(u(rng), u(rng), u(rng));
    b.push_back(truth * a.back());
  }
  const AbsoluteOrientation fit = absolute_orientation(a, b);
  EXPECT_LT(rotation_angle_between(fit.b_from_a, truth), 1e-12);
  EXPECT_LT((fit.b_from_a.translation - truth.translation).norm(), 1e-12);
  EXPECT_LT(fit.rms_m, 1e-12);
}

TEST(AbsoluteOrientation, PlanarPointsAreEnoughCollinearAreNot) {
  const Rigid3d truth(Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY())),
                      Eigen::Vector3d(0, 0, 0.1));
  std::vector<Eigen::Vector3d> plane, plane_b, line, line_b;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 4; ++j) {
      plane.emplace_back(0.03 * i, 0.03 * j, 0.0);
      plane_b.push_back(truth * plane.back());
    }
    line.emplace_back(0.03 * i, 0.0, 0.0);
    line_b.push_back(truth * line.back());
  }
  EXPECT_LT(rotation_angle_between(absolute_orientation(plane, plane_b).b_from_a, truth), 1e-12);
  EXPECT_THROW(absolute_orientation(line, line_b), EstimationError);
  EXPECT_THROW(absolute_orientation({plane[0], plane[1]}, {plane_b[0], plane_b[1]}),
               EstimationError);
}

}  // namespace
}  // namespace omni3d
