#pragma once
// Synthetic calibration data for the calib tests: a known unified camera, board poses around
// the sensor, exact corner projections; noise is a separate step.
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "omni3d/board/board.h"
#include "omni3d/board/pose_sampling.h"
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

// A board pose seen by the sensor (pose_sampling.h): centre at a random azimuth, Zs of its
// direction in [z_min, z_max], range_min-range_max metres away, facing the sensor within
// +-max_tilt radians about two axes, any roll.
inline Rigid3d random_board_pose(std::mt19937& rng, const BoardSpec& board, double z_min,
                                 double z_max, double range_min, double range_max,
                                 double max_tilt) {
  return sample_sensor_from_board(rng, board,
                                  PoseSampling{range_min, range_max, z_min, z_max, max_tilt});
}

// The calibration tests' default spread: Zs in [-0.25, 0.6], 0.5-1.2 m, tilt +-40 degrees.
inline Rigid3d random_board_pose(std::mt19937& rng, const BoardSpec& board) {
  return random_board_pose(rng, board, -0.25, 0.6, 0.5, 1.2, 0.7);
}

// Whether every corner of the board at sensor_from_board is seen above Zs = min_zs (a mirror's
// rim plus a margin: the renders keep the board inside the disc).
inline bool board_above_zs(const Rigid3d& sensor_from_board, const BoardSpec& board,
                           double min_zs) {
  for (const Eigen::Vector3d& p : board.points()) {
    if (!((sensor_from_board * p).normalized().z() > min_zs)) return false;
  }
  return true;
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
