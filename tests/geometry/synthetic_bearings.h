#pragma once
// Synthetic truth for the geometry tests: a random pose and matched bearings, noise apart.
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "omni3d/model/rigid3.h"

namespace omni3d::testing {

// The draws are sequenced (z, y, x: the order GCC happened to evaluate the constructor's arguments
// in when these tests were written): the order of a call's arguments is unspecified, and clang's
// left-to-right order gave other test data.
inline Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const double z = normal(rng);
  const double y = normal(rng);
  const double x = normal(rng);
  return Eigen::Vector3d(x, y, z).normalized();
}

// A pose with a rotation of up to max_angle and a translation of length `baseline`.
inline Rigid3d random_pose(std::mt19937_64& rng, double max_angle, double baseline) {
  std::uniform_real_distribution<double> angle(0.0, max_angle);
  const Eigen::Vector3d axis = random_unit(rng);  // drawn before the angle, as above
  const Eigen::Quaterniond q(Eigen::AngleAxisd(angle(rng), axis));
  return Rigid3d(q, baseline * random_unit(rng));
}

struct BearingPairs {
  std::vector<Eigen::Vector3d> low, high, points_in_low;
};

// Points at distances [min_range, max_range] from the low centre, in directions all around the
// sphere (cone_half_angle = pi) or within a cone about +z.
inline BearingPairs make_pairs(std::mt19937_64& rng, const Rigid3d& high_from_low, int n,
                               double cone_half_angle = M_PI, double min_range = 1.0,
                               double max_range = 10.0) {
  std::uniform_real_distribution<double> range(min_range, max_range);
  std::uniform_real_distribution<double> cos_theta(std::cos(cone_half_angle), 1.0),
      phi(-M_PI, M_PI);
  BearingPairs pairs;
  while (static_cast<int>(pairs.low.size()) < n) {
    const double c = cos_theta(rng), s = std::sqrt(1.0 - c * c), p = phi(rng);
    const Eigen::Vector3d point = range(rng) * Eigen::Vector3d(s * std::cos(p), s * std::sin(p), c);
    const Eigen::Vector3d in_high = high_from_low * point;
    if (in_high.norm() < 0.05) continue;
    pairs.points_in_low.push_back(point);
    pairs.low.push_back(point.normalized());
    pairs.high.push_back(in_high.normalized());
  }
  return pairs;
}

// Rotates a bearing by an angle drawn from N(0, sigma) about a random perpendicular axis.
inline Eigen::Vector3d perturb(std::mt19937_64& rng, const Eigen::Vector3d& bearing, double sigma) {
  std::normal_distribution<double> noise(0.0, sigma);
  const Eigen::Vector3d axis = bearing.cross(random_unit(rng)).normalized();
  return Eigen::AngleAxisd(noise(rng), axis) * bearing;
}

}  // namespace omni3d::testing
