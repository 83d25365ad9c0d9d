#include "omni3d/geometry/epipolar_curve.h"

#include <cmath>

#include "omni3d/io/error.h"

namespace omni3d {

std::vector<Polyline> epipolar_curve(const UnifiedCamera<double>& camera_a,
                                     const UnifiedCamera<double>& camera_b, const Rigid3d& b_from_a,
                                     const Eigen::Vector2d& pixel_in_a,
                                     const EpipolarCurveOptions& options) {
  const double baseline = b_from_a.translation.norm();
  if (!(baseline > 1e-12)) throw EstimationError("epipolar curve: zero baseline");
  Eigen::Vector3d bearing_a;
  if (!camera_a.lift(pixel_in_a, &bearing_a)) return {};
  // Depth 0: b sees a's centre along t; depth infinity: along R X_S1. Both lie on the epipolar
  // great circle; the arc between them (shorter than pi) is the ray's image.
  const Eigen::Vector3d start = b_from_a.translation / baseline;
  const Eigen::Vector3d end = (b_from_a.rotation * bearing_a).normalized();
  const double arc = std::atan2(start.cross(end).norm(), start.dot(end));
  std::vector<Polyline> curves;
  Polyline current;
  for (int i = 0; i <= options.samples; ++i) {
    // Slerp from start to end.
    const double s = static_cast<double>(i) / options.samples;
    const Eigen::Vector3d direction =
        arc < 1e-12 ? start
                    : (std::sin((1 - s) * arc) * start + std::sin(s * arc) * end) / std::sin(arc);
    Eigen::Vector2d px = Eigen::Vector2d::Zero();  // GCC 12 -O3 false maybe-uninitialized
    const bool seen = camera_b.project(direction, &px);
    if (!seen || (!current.empty() && (px - current.back()).norm() > options.max_step_px)) {
      if (current.size() >= 2) curves.push_back(current);
      current.clear();
    }
    if (seen) current.push_back(px);
  }
  if (current.size() >= 2) curves.push_back(current);
  return curves;
}

}  // namespace omni3d
