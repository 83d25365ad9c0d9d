#pragma once
// Board views for the calibration stages (on renders: calibration.cpp; on exact projections:
// calibration_projections.cpp): board poses drawn around a sensor, the statistics of the errors
// and paper Table 1 beside ours.
//
//   params: poses: {distance_m: [0.45, 0.9], zs: [-0.15, 0.45], max_tilt_deg: 35}
//   const PoseSampling sampling = read_sampling(params);
//   const Rigid3d sensor_from_board = sample_sensor_from_board(rng, board, sampling);
//   if (fully_visible(sensor, sensor_from_board, board, 0.8)) ...
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "omni3d/board/board.h"
#include "omni3d/board/pose_sampling.h"
#include "omni3d/io/config.h"
#include "omni3d/model/hyperbolic_mirror.h"
#include "omni3d/model/rigid3.h"

namespace omni3d::stages {

using PoseSampling = omni3d::PoseSampling;             // omni3d/board/pose_sampling.h
PoseSampling read_sampling(const ConfigNode& params);  // the optional `poses` key
using omni3d::sample_sensor_from_board;

// Every corner seen through the mirror, inside the image, clear of the rim and the camera body
// (directions with z above body_zs).
bool fully_visible(const CatadioptricSensor& sensor, const Rigid3d& sensor_from_board,
                   const BoardSpec& board, double body_zs);

// `count` views of `board` fully seen by `sensor` (fully_visible with body_zs 0.8), the board
// poses drawn from `seed`; EstimationError (naming `stage`) when they cannot be placed.
std::vector<Rigid3d> draw_board_poses(const CatadioptricSensor& sensor, const BoardSpec& board,
                                      int count, const PoseSampling& sampling, std::uint64_t seed,
                                      const std::string& stage);

struct Stats {
  double mean = 0, std = 0, max = 0;
  int count = 0;
};
Stats stats(const std::vector<double>& values);
nlohmann::json stats_json(const Stats& s);  // {"mean_px", "std_px", "max_px", "points"}

// Table 1's points: `count` of `errors`, evenly spaced.
std::vector<double> table1_subset(const std::vector<double>& errors, int count);
// Paper Table 1 (mean and std in pixels) beside ours.
nlohmann::json table1_table(const Stats& ours, const std::string& note);

}  // namespace omni3d::stages
