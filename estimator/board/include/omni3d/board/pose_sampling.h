#pragma once
// Board poses drawn around a sensor, for synthetic views: the calibration stages' board views
// (runner/src/stages/board_views.h) and the calibration tests (tests/board/synthetic.h) draw
// them here, so the two place boards alike.
//
//   std::mt19937 rng(seed);
//   const Rigid3d sensor_from_board = sample_sensor_from_board(rng, board, PoseSampling{});
#include <cmath>
#include <random>

#include "omni3d/board/board.h"
#include "omni3d/model/rigid3.h"

namespace omni3d {

// Board centres at a distance in [distance_min, distance_max] from the sensor, their direction's
// z (sensor frame) in [zs_min, zs_max], tilted by up to max_tilt (radians) about two axes, any
// roll.
struct PoseSampling {
  double distance_min = 0.45, distance_max = 0.9;
  double zs_min = -0.15, zs_max = 0.45;
  double max_tilt = 35 * M_PI / 180;
};

// A sensor_from_board with the board's printed face toward the sensor (board z away from it,
// board.h). Draws, in this order: azimuth, zs, distance, roll, tilt about y, tilt about x.
Rigid3d sample_sensor_from_board(std::mt19937& rng, const BoardSpec& board, const PoseSampling& s);

}  // namespace omni3d
