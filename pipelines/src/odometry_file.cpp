#include "omni3d/pipelines/odometry_file.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/pipelines/tum.h"

namespace omni3d::pipelines {
namespace {

// The numbers after "KEY:" of an odometry header line, `count` of them.
std::vector<double> header_numbers(const std::string& rest, std::size_t count,
                                   const std::string& file, int line, const std::string& key) {
  std::istringstream in(rest);
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  in.clear();
  std::string extra;
  if (v.size() != count || (in >> extra) ||
      !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) {
    throw InputError(file, line, key,
                     "expected " + std::to_string(count) + " finite number(s), got '" + rest + "'");
  }
  return v;
}

}  // namespace

Odometry read_odometry(const std::filesystem::path& file, const OdometryNoise& defaults) {
  const std::string text = read_text_file(file);
  Odometry odometry{parse_tum(text, file.string()), Rigid3d(), defaults};
  OdometryNoise& n = odometry.noise;
  const std::pair<const char*, double*> sigmas[] = {
      {"distance_sigma_per_m", &n.distance_sigma_per_m},
      {"heading_sigma_per_m", &n.heading_sigma_per_m},
      {"heading_sigma_per_rad", &n.heading_sigma_per_rad},
      {"out_of_plane_sigma_per_m", &n.out_of_plane_sigma_per_m},
      {"floor_m", &n.floor_m},
      {"floor_rad", &n.floor_rad}};
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    if (line.rfind("# ", 0) != 0 || line.find(':') == std::string::npos) continue;
    const std::string key = line.substr(2, line.find(':') - 2),
                      rest = line.substr(line.find(':') + 1);
    if (key == "body_from_low") {
      const std::vector<double> v = header_numbers(rest, 7, file.string(), number, key);
      const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
      if (std::abs(q.norm() - 1) > 1e-6) {
        throw InputError(file.string(), number, key, "the quaternion is not unit");
      }
      odometry.body_from_low = Rigid3d(q.normalized(), Eigen::Vector3d(v[0], v[1], v[2]));
    }
    for (const auto& [name, value] : sigmas) {
      if (key != name) continue;
      *value = header_numbers(rest, 1, file.string(), number, key)[0];
      if (*value < 0) throw InputError(file.string(), number, key, "a sigma must be >= 0");
    }
  }
  if (const std::string why = n.invalid_reason(); !why.empty()) {
    throw InputError(file.string(), 0, "", why);
  }
  if (odometry.poses.empty()) throw InputError(file.string(), 0, "", "no pose in the odometry");
  return odometry;
}

}  // namespace omni3d::pipelines
