#include "omni3d/slam/motion_essential.h"

#include <algorithm>

#include "omni3d/io/error.h"

namespace omni3d {

EssentialMotion estimate_motion_essential(const std::vector<Eigen::Vector3d>& previous,
                                          const std::vector<Eigen::Vector3d>& current,
                                          const std::vector<Eigen::Vector3d>& points_previous,
                                          const std::vector<Eigen::Vector3d>& points_current,
                                          const EssentialMotionOptions& options) {
  EssentialMotion m;
  if (static_cast<int>(points_previous.size()) < options.min_scale_points) {
    m.why_not = "too few stereo points at both times for the scale (eq 18)";
    return m;
  }
  try {
    m.relative = estimate_relative_pose(previous, current, options.relative);
  } catch (const EstimationError& e) {
    m.why_not = e.what();
    return m;
  }
  if (!m.relative.ransac.success) {
    m.why_not = m.relative.ransac.brief();
    return m;
  }
  const Eigen::Matrix3d r = m.relative.high_from_low.rotation.toRotationMatrix();
  const Eigen::Vector3d unit_t = m.relative.high_from_low.translation.normalized();
  // Eq 18 for each point, projected on E's direction: the signed norm of t.
  std::vector<double> along;
  for (std::size_t i = 0; i < points_previous.size(); ++i) {
    along.push_back((points_current[i] - r * points_previous[i]).dot(unit_t));
  }
  std::nth_element(along.begin(), along.begin() + static_cast<std::ptrdiff_t>(along.size() / 2),
                   along.end());
  m.scale_m = along[along.size() / 2];
  m.scale_points = static_cast<int>(along.size());
  m.current_from_previous = Rigid3d(m.relative.high_from_low.rotation, m.scale_m * unit_t);
  m.success = true;
  return m;
}

}  // namespace omni3d
