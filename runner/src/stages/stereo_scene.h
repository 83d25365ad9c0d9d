#pragma once
// Synthetic observations for the stereo stages: sensors, boards placed in the rig frame and the
// exact pixels of their corners through the real mirror (CatadioptricSensor::project_exact, the
// same forward map as the renderer's truth), with Gaussian pixel noise as a separate step.
//
// Parameters read here (shared by the stereo stages):
//   sensor: {mirror: {a, b, rim_radius}, camera: {focal_px, width, height, principal_point}}
//   boards: [{cols, rows, square, centre: [x, y, z], facing: [x, y, z]}]   # rig frame; facing
//            defaults to the rig origin; the board's x axis is horizontal
// Rig frame (docs/ARCHITECTURE.md): x forward, y left, z up; a sensor at height h has
// rig_from_sensor = (180 degrees about x, (0, 0, h)).
#include <Eigen/Core>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "omni3d/board/board.h"
#include "omni3d/io/config.h"
#include "omni3d/model/hyperbolic_mirror.h"
#include "omni3d/model/rigid3.h"

namespace omni3d::stages {

CatadioptricSensor read_sensor(const ConfigNode& node);

struct PlacedBoard {
  std::string name;
  BoardSpec spec;
  Rigid3d rig_from_board;
  Eigen::Vector3d normal_in_rig() const {
    return rig_from_board.rotation * Eigen::Vector3d::UnitZ();
  }
};

std::vector<PlacedBoard> read_boards(const ConfigNode& list);
// `noise_px` (optional, default 0): the std of the Gaussian noise added to exact corner pixels.
double read_noise_px(const ConfigNode& params);

Rigid3d rig_from_sensor_at(double height);

// Exact pixels of every corner, with noise; nullopt when one corner is not seen through the
// mirror or falls outside the image.
std::optional<std::vector<Eigen::Vector2d>> observe_board(const CatadioptricSensor& sensor,
                                                          const Rigid3d& sensor_from_rig,
                                                          const PlacedBoard& board, double noise_px,
                                                          std::mt19937_64& rng);

// One 3-D point, same rules.
std::optional<Eigen::Vector2d> observe_point(const CatadioptricSensor& sensor,
                                             const Eigen::Vector3d& point_in_sensor,
                                             double noise_px, std::mt19937_64& rng);

}  // namespace omni3d::stages
