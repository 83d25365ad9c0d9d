#pragma once
// What the trajectory text formats share (tum.cpp, trajectory_files.cpp): their data lines, the
// checks of a pose and of its time stamp, each an InputError naming the file and the line.
#include <functional>
#include <string>
#include <vector>

#include "omni3d/eval/trajectory.h"

namespace omni3d::pipelines::detail {

// Calls `line(text, number)` for every line that is neither blank nor a '#' comment (a trailing
// '\r' removed); numbers start at 1.
void for_each_data_line(const std::string& text,
                        const std::function<void(const std::string&, int)>& line);
// The first such line and its number; false when there is none.
bool first_data_line(const std::string& text, std::string* line, int* number);

// The fields of `line` split at `separator` (' ' splits at any run of blanks and tabs), each a
// finite number, else an InputError at file:number saying what `expected`.
std::vector<double> numbers_of(const std::string& line, char separator, const std::string& file,
                               int number, const std::string& expected);

// A quaternion whose norm is within kQuaternionNormTolerance of 1 (normalised), else an
// InputError. TUM RGB-D's own ground truth prints quaternions to 4 decimals (norms off by up to
// about 2e-4), EuRoC's to 6: a tighter test would refuse the datasets themselves.
constexpr double kQuaternionNormTolerance = 1e-3;
Eigen::Quaterniond unit_quaternion(double w, double x, double y, double z, const std::string& file,
                                   int number, const std::string& key);

// Appends the pose at time t, an InputError when t does not increase.
void append_pose(eval::Trajectory& trajectory, double t, const Rigid3d& pose,
                 const std::string& file, int number);

}  // namespace omni3d::pipelines::detail
