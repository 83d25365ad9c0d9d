#include "omni3d/board/pose_sampling.h"

#include <Eigen/Geometry>

namespace omni3d {

Rigid3d sample_sensor_from_board(std::mt19937& rng, const BoardSpec& board, const PoseSampling& s) {
  std::uniform_real_distribution<double> azimuth(-M_PI, M_PI), zs(s.zs_min, s.zs_max),
      range(s.distance_min, s.distance_max), tilt(-s.max_tilt, s.max_tilt), roll(-M_PI, M_PI);
  const double az = azimuth(rng), z = zs(rng), r = std::sqrt(1 - z * z);
  const Eigen::Vector3d centre =
      range(rng) * Eigen::Vector3d(r * std::cos(az), r * std::sin(az), z);
  const Eigen::Quaterniond face =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), centre.normalized());
  // Sequenced draws (a product's operands have no order of evaluation: GCC drew roll first,
  // clang last), so that a seed gives the same boards whatever the compiler.
  const double roll_angle = roll(rng);
  const double tilt_y = tilt(rng);
  const double tilt_x = tilt(rng);
  const Eigen::Quaterniond rotation = Eigen::AngleAxisd(tilt_x, face * Eigen::Vector3d::UnitX()) *
                                      Eigen::AngleAxisd(tilt_y, face * Eigen::Vector3d::UnitY()) *
                                      face *
                                      Eigen::AngleAxisd(roll_angle, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d middle((board.cols - 1) * board.square_m / 2,
                               (board.rows - 1) * board.square_m / 2, 0);
  return Rigid3d(rotation, centre - rotation * middle);
}

}  // namespace omni3d
