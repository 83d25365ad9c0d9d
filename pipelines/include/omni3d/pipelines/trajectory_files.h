#pragma once
// Trajectory files of other tools, for `omni3d eval` (the TUM format itself: tum.h); the
// estimator's trajectories are data (omni3d/eval/trajectory.h), read and written here:
//
//   - EuRoC / ASL ground truth (state_groundtruth_estimate0/data.csv) and estimates in its layout:
//     comma-separated `#timestamp [ns], p_x, p_y, p_z, q_w, q_x, q_y, q_z[, more columns]`, the
//     columns after the eighth (velocities, biases) ignored; times in nanoseconds.
//   - KITTI odometry poses (poses/NN.txt): 12 numbers a line, the 3 x 4 matrix [R | t] row by
//     row, world_from_camera; no times: pose k is at t = k seconds (frames associate by index).
//
//   eval::Trajectory truth = read_trajectory_file("data.csv");                 // format from the
//   file eval::Trajectory kitti = read_trajectory_file("00.txt", TrajectoryFormat::kKitti);
//
// Every reader throws InputError naming the file and the line of a bad line (a field that is not
// a finite number, too few fields, a non-unit quaternion, a matrix that is not a rotation, a time
// that does not increase) and a file that holds no pose.
#include <filesystem>
#include <string>

#include "omni3d/eval/trajectory.h"
#include "omni3d/io/enum_names.h"

namespace omni3d::pipelines {

enum class TrajectoryFormat { kAuto, kTum, kEuroc, kKitti };
const EnumNames<TrajectoryFormat>& trajectory_format_names();  // "auto", "tum", "euroc", "kitti"
std::string to_string(TrajectoryFormat format);
// Throws std::invalid_argument for a name not in the table.
TrajectoryFormat trajectory_format_from_string(const std::string& name);

eval::Trajectory parse_euroc_csv(const std::string& text, const std::string& file_name);
eval::Trajectory parse_kitti_poses(const std::string& text, const std::string& file_name);

// kAuto: EuRoC when the first data line has commas, else TUM for 8 fields and KITTI for 12; an
// InputError at that line otherwise (or when the file has no data line).
TrajectoryFormat detect_trajectory_format(const std::string& text, const std::string& file_name);
eval::Trajectory parse_trajectory(const std::string& text, const std::string& file_name,
                                  TrajectoryFormat format = TrajectoryFormat::kAuto);
eval::Trajectory read_trajectory_file(const std::filesystem::path& file,
                                      TrajectoryFormat format = TrajectoryFormat::kAuto);

}  // namespace omni3d::pipelines
