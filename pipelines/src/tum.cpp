#include "omni3d/pipelines/tum.h"

#include <sstream>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "pose_lines.h"

namespace omni3d::pipelines {

eval::Trajectory parse_tum(const std::string& text, const std::string& file_name) {
  eval::Trajectory trajectory;
  detail::for_each_data_line(text, [&](const std::string& line, int number) {
    const std::string expected = "8 numbers 't tx ty tz qx qy qz qw'";
    const std::vector<double> v = detail::numbers_of(line, ' ', file_name, number, expected);
    if (v.size() != 8) {
      throw InputError(
          file_name, number, "",
          "expected " + expected + ", got " + std::to_string(v.size()) + " in '" + line + "'");
    }
    const Eigen::Quaterniond q =
        detail::unit_quaternion(v[7], v[4], v[5], v[6], file_name, number, "qx qy qz qw");
    detail::append_pose(trajectory, v[0], Rigid3d(q, Eigen::Vector3d(v[1], v[2], v[3])), file_name,
                        number);
  });
  return trajectory;
}

eval::Trajectory read_tum_file(const std::filesystem::path& file) {
  return parse_tum(read_text_file(file), file.string());
}

std::string tum_text(const eval::Trajectory& trajectory) {
  std::ostringstream out;
  out.precision(9);
  out << std::fixed;
  for (const eval::TimedPose& p : trajectory) {
    const Eigen::Quaterniond& q = p.world_from_body.rotation;
    const Eigen::Vector3d& t = p.world_from_body.translation;
    out << p.t << ' ' << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y()
        << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  return out.str();
}

}  // namespace omni3d::pipelines
