#pragma once
// Scoring of a SLAM run against a render's truth, shared by the slam and physical_slam stages
// (slam.cpp): the truth of the low sensor (the body of trajectory.tum) and the metrics of an
// estimated trajectory (ATE after SE3 alignment, drift, RPE at the given lengths).
//
//   const LowSensorTruth truth = read_low_sensor_truth(render_folder);
//   nlohmann::json m = score_trajectory(result.trajectory, truth.truth, {1, 2});
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "omni3d/eval/trajectory.h"
#include "omni3d/model/rigid3.h"

namespace omni3d::stages {

// Scoring only: a trajectory of the rig (TUM) as the trajectory of the low sensor.
eval::Trajectory low_sensor_trajectory(const eval::Trajectory& rig, const Rigid3d& rig_from_low);

// {poses, ate_rmse_m, ate_max_m, ate_alignment, ate_rotation_rmse_deg, drift_*, final_error_m,
// path_length_m, rpe_*} of `estimate` against `truth`.
nlohmann::json score_trajectory(const eval::Trajectory& estimate, const eval::Trajectory& truth,
                                const std::vector<double>& lengths);

// Scoring only: the truth of the low sensor in a render folder (trajectory_truth.tum and
// truth.json's sensor_from_rig), and the wheel odometry (odometry.tum) the same way.
struct LowSensorTruth {
  eval::Trajectory truth, odometry;
};
LowSensorTruth read_low_sensor_truth(const std::filesystem::path& folder);

}  // namespace omni3d::stages
