#pragma once
// Synthetic calibration data for the calib tests: a known unified camera, board poses around
// the sensor, exact corner projections; noise is a separate step.
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "omni3d/board/board.h"
#include "omni3d/model/rigid3.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d::testing {

// A catadioptric-like model of a 1024x1024 image (gamma_v < 0: one mirror reflection) with every
// distortion term non-zero.
inline UnifiedCamera<double> distorted_test_camera() {
  UnifiedCamera<double> camera = UnifiedCamera<double>::ideal(0.95, 300.0, -301.0, 512.3, 509.7);
  camera.params()[UnifiedCamera<double>::kK1] = -0.04;
  camera.params()[UnifiedCamera<double>::kK2] = 0.008;
  camera.params()[UnifiedCamera<double>::kK3] = 2e-4;
  camera.params()[UnifiedCamera<double>::kK4] = -3e-4;
  camera.params()[UnifiedCamera<double>::kK5] = -0.0005;
  camera.params()[UnifiedCamera<double>::kAlpha] = 2e-4;
  return camera;
}

// A board pose seen by the sensor: centre at a random azimuth, Zs of its direction in
// [z_min, z_max], range_min-range_max metres away, facing the sensor within +-max_tilt radians
// about two axes, any roll. The board's z axis points away from the sensor (its printed face is
// seen, board.h).
inline Rigid3d random_board_pose(std::mt19937& rng, const BoardSpec& board, double z_min,
                                 double z_max, double range_min, double range_max,
                                 double max_tilt) {
  std::uniform_real_distribution<double> azimuth(-M_PI, M_PI), zs(z_min, z_max),
      range(range_min, range_max), tilt(-max_tilt, max_tilt), roll(-M_PI, M_PI);
  const double az = azimuth(rng), z = zs(rng), r = std::sqrt(1 - z * z);
  const Eigen::Vector3d centre =
      range(rng) * Eigen::Vector3d(r * std::cos(az), r * std::sin(az), z);
  const Eigen::Vector3d away = centre.normalized();
  const Eigen::Quaterniond face =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), away);
  // Drawn in sequence (roll, then the tilts about y and x: the order GCC evaluated them in when
  // the tests were written); the operands of a product have no order of evaluation, and clang's
  // gave other boards.
  const double roll_angle = roll(rng);
  const double tilt_y = tilt(rng);
  const double tilt_x = tilt(rng);
  const Eigen::Quaterniond rotation = Eigen::AngleAxisd(tilt_x, face * Eigen::Vector3d::UnitX()) *
                                      Eigen::AngleAxisd(tilt_y, face * Eigen::Vector3d::UnitY()) *
                                      face *
                                      Eigen::AngleAxisd(roll_angle, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d board_centre((board.cols - 1) * board.square_m / 2,
                                     (board.rows - 1) * board.square_m / 2, 0);
  return Rigid3d(rotation, centre - rotation * board_centre);
}

// The calibration tests' default spread: Zs in [-0.25, 0.6], 0.5-1.2 m, tilt +-40 degrees.
inline Rigid3d random_board_pose(std::mt19937& rng, const BoardSpec& board) {
  return random_board_pose(rng, board, -0.25, 0.6, 0.5, 1.2, 0.7);
}

// Exact pixels of every board corner; false if one does not project.
inline bool project_board(const UnifiedCamera<double>& camera, const Rigid3d& sensor_from_board,
                          const BoardSpec& board, std::vector<Eigen::Vector2d>* corners_px) {
  corners_px->clear();
  for (const Eigen::Vector3d& p : board.points()) {
    Eigen::Vector2d px;
    if (!camera.project(sensor_from_board * p, &px)) return false;
    corners_px->push_back(px);
  }
  return true;
}

inline void add_pixel_noise(std::mt19937& rng, double sigma_px, std::vector<Eigen::Vector2d>* px) {
  std::normal_distribution<double> noise(0.0, sigma_px);
  for (Eigen::Vector2d& p : *px) {
    const double dy = noise(rng);  // sequenced, y first (as above)
    const double dx = noise(rng);
    p += Eigen::Vector2d(dx, dy);
  }
}

}  // namespace omni3d::testing
