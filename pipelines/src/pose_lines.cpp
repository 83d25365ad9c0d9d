#include "pose_lines.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "omni3d/io/error.h"

namespace omni3d::pipelines::detail {

namespace {

// Calls `line` on the data lines until it returns false.
void visit_data_lines(const std::string& text,
                      const std::function<bool(const std::string&, int)>& line) {
  std::istringstream lines(text);
  std::string s;
  int number = 0;
  while (std::getline(lines, s)) {
    ++number;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    const std::size_t first = s.find_first_not_of(" \t");
    if (first == std::string::npos || s[first] == '#') continue;
    if (!line(s, number)) return;
  }
}

std::vector<std::string> fields_of(const std::string& line, char separator) {
  std::vector<std::string> fields;
  if (separator == ' ') {
    std::istringstream in(line);
    for (std::string f; in >> f;) fields.push_back(f);
    return fields;
  }
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, separator);) fields.push_back(f);
  if (!line.empty() && line.back() == separator) fields.emplace_back();
  return fields;
}

}  // namespace

void for_each_data_line(const std::string& text,
                        const std::function<void(const std::string&, int)>& line) {
  visit_data_lines(text, [&](const std::string& s, int number) {
    line(s, number);
    return true;
  });
}

bool first_data_line(const std::string& text, std::string* line, int* number) {
  bool found = false;
  visit_data_lines(text, [&](const std::string& s, int n) {
    *line = s;
    *number = n;
    found = true;
    return false;
  });
  return found;
}

std::vector<double> numbers_of(const std::string& line, char separator, const std::string& file,
                               int number, const std::string& expected) {
  std::vector<double> values;
  for (const std::string& field : fields_of(line, separator)) {
    const std::size_t begin = field.find_first_not_of(" \t");
    const std::size_t end = field.find_last_not_of(" \t");
    const std::string f = begin == std::string::npos ? "" : field.substr(begin, end - begin + 1);
    char* stop = nullptr;
    const double v = std::strtod(f.c_str(), &stop);
    if (f.empty() || stop != f.c_str() + f.size() || !std::isfinite(v)) {
      throw InputError(file, number, "",
                       "expected " + expected + "; field " + std::to_string(values.size() + 1) +
                           " '" + f + "' is not a finite number");
    }
    values.push_back(v);
  }
  return values;
}

Eigen::Quaterniond unit_quaternion(double w, double x, double y, double z, const std::string& file,
                                   int number, const std::string& key) {
  const Eigen::Quaterniond q(w, x, y, z);
  if (std::abs(q.norm() - 1.0) > kQuaternionNormTolerance) {
    std::ostringstream message;
    message << "quaternion is not unit (norm " << q.norm() << ")";
    throw InputError(file, number, key, message.str());
  }
  return q.normalized();
}

void append_pose(eval::Trajectory& trajectory, double t, const Rigid3d& pose,
                 const std::string& file, int number) {
  if (!trajectory.empty() && !(t > trajectory.back().t)) {
    std::ostringstream message;
    message.precision(17);
    message << "time stamps must increase: " << t << " after " << trajectory.back().t;
    throw InputError(file, number, "t", message.str());
  }
  trajectory.push_back({t, pose});
}

}  // namespace omni3d::pipelines::detail
