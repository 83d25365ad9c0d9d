#include "omni3d/eval/tum.h"

#include <cmath>
#include <sstream>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"

namespace omni3d::eval {

Trajectory parse_tum(const std::string& text, const std::string& file_name) {
  Trajectory trajectory;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double v[8];
    for (double& x : v) {
      if (!(fields >> x) || !std::isfinite(x)) {
        throw InputError(file_name, line_number, "",
                         "expected 8 numbers 't tx ty tz qx qy qz qw', got '" + line + "'");
      }
    }
    std::string extra;
    if (fields >> extra) throw InputError(file_name, line_number, "", "more than 8 fields");
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-6) {
      throw InputError(file_name, line_number, "qx qy qz qw", "quaternion is not unit");
    }
    if (!trajectory.empty() && !(v[0] > trajectory.back().t)) {
      throw InputError(file_name, line_number, "t", "time stamps must increase");
    }
    trajectory.push_back({v[0], Rigid3d(q, Eigen::Vector3d(v[1], v[2], v[3]))});
  }
  return trajectory;
}

Trajectory read_tum_file(const std::filesystem::path& file) {
  return parse_tum(read_text_file(file), file.string());
}

std::string tum_text(const Trajectory& trajectory) {
  std::ostringstream out;
  out.precision(9);
  out << std::fixed;
  for (const TimedPose& p : trajectory) {
    const Eigen::Quaterniond& q = p.world_from_body.rotation;
    const Eigen::Vector3d& t = p.world_from_body.translation;
    out << p.t << ' ' << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y()
        << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  return out.str();
}

}  // namespace omni3d::eval
