#include "omni3d/pipelines/trajectory_files.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/pipelines/tum.h"
#include "pose_lines.h"

namespace omni3d::pipelines {
namespace {

// A 3 x 3 matrix this far from orthonormal (max |R R^T - I|) or with det <= 0 is not a rotation;
// KITTI's files print 6 or 7 significant digits, so their rotations are off by about 1e-6.
constexpr double kRotationTolerance = 1e-3;

Eigen::Matrix3d rotation_of(const std::vector<double>& v, const std::string& file, int number) {
  Eigen::Matrix3d r;
  r << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
  const double off = (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off > kRotationTolerance || r.determinant() <= 0) {
    std::ostringstream message;
    message << "the 3 x 3 part is not a rotation (max |R R^T - I| = " << off << ", det "
            << r.determinant() << ")";
    throw InputError(file, number, "R", message.str());
  }
  return r;
}

}  // namespace

const EnumNames<TrajectoryFormat>& trajectory_format_names() {
  static const EnumNames<TrajectoryFormat> names{{TrajectoryFormat::kAuto, "auto"},
                                                 {TrajectoryFormat::kTum, "tum"},
                                                 {TrajectoryFormat::kEuroc, "euroc"},
                                                 {TrajectoryFormat::kKitti, "kitti"}};
  return names;
}

std::string to_string(TrajectoryFormat format) { return trajectory_format_names().name(format); }

TrajectoryFormat trajectory_format_from_string(const std::string& name) {
  return trajectory_format_names().parse(name, "trajectory format");
}

eval::Trajectory parse_euroc_csv(const std::string& text, const std::string& file_name) {
  eval::Trajectory trajectory;
  detail::for_each_data_line(text, [&](const std::string& line, int number) {
    const std::string expected = "'timestamp [ns], p_x, p_y, p_z, q_w, q_x, q_y, q_z, ...'";
    const std::vector<double> v = detail::numbers_of(line, ',', file_name, number, expected);
    if (v.size() < 8) {
      throw InputError(file_name, number, "",
                       "expected at least 8 comma-separated numbers " + expected + ", got " +
                           std::to_string(v.size()));
    }
    const Eigen::Quaterniond q =
        detail::unit_quaternion(v[4], v[5], v[6], v[7], file_name, number, "q_w q_x q_y q_z");
    detail::append_pose(trajectory, v[0] * 1e-9, Rigid3d(q, Eigen::Vector3d(v[1], v[2], v[3])),
                        file_name, number);
  });
  return trajectory;
}

eval::Trajectory parse_kitti_poses(const std::string& text, const std::string& file_name) {
  eval::Trajectory trajectory;
  detail::for_each_data_line(text, [&](const std::string& line, int number) {
    const std::string expected = "12 numbers (the 3 x 4 matrix [R | t] row by row)";
    const std::vector<double> v = detail::numbers_of(line, ' ', file_name, number, expected);
    if (v.size() != 12) {
      throw InputError(file_name, number, "",
                       "expected " + expected + ", got " + std::to_string(v.size()));
    }
    const Rigid3d pose(rotation_of(v, file_name, number), Eigen::Vector3d(v[3], v[7], v[11]));
    detail::append_pose(trajectory, static_cast<double>(trajectory.size()), pose, file_name,
                        number);
  });
  return trajectory;
}

TrajectoryFormat detect_trajectory_format(const std::string& text, const std::string& file_name) {
  std::string line;
  int number = 0;
  if (!detail::first_data_line(text, &line, &number)) {
    throw InputError(file_name, 0, "", "holds no poses (only blank or '#' lines)");
  }
  if (line.find(',') != std::string::npos) return TrajectoryFormat::kEuroc;
  std::istringstream in(line);
  int fields = 0;
  for (std::string f; in >> f;) ++fields;
  if (fields == 8) return TrajectoryFormat::kTum;
  if (fields == 12) return TrajectoryFormat::kKitti;
  throw InputError(file_name, number, "",
                   "not a trajectory line: " + std::to_string(fields) +
                       " fields, where TUM has 8 ('t tx ty tz qx qy qz qw'), KITTI 12 and EuRoC "
                       "CSV is comma-separated (or give the format)");
}

eval::Trajectory parse_trajectory(const std::string& text, const std::string& file_name,
                                  TrajectoryFormat format) {
  if (format == TrajectoryFormat::kAuto) format = detect_trajectory_format(text, file_name);
  const eval::Trajectory t = format == TrajectoryFormat::kTum ? parse_tum(text, file_name)
                             : format == TrajectoryFormat::kEuroc
                                 ? parse_euroc_csv(text, file_name)
                                 : parse_kitti_poses(text, file_name);
  if (t.empty()) throw InputError(file_name, 0, "", "holds no poses (only blank or '#' lines)");
  return t;
}

eval::Trajectory read_trajectory_file(const std::filesystem::path& file, TrajectoryFormat format) {
  return parse_trajectory(read_text_file(file), file.string(), format);
}

}  // namespace omni3d::pipelines
