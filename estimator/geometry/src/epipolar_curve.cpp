#include "omni3d/geometry/epipolar_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "omni3d/io/error.h"

namespace omni3d {
namespace {

// The arc from `start` to `end` (unit, shorter than pi) sampled by slerp, each direction imaged
// by `image` (false: not seen), split where a sample is not seen or jumps by more than
// max_step_px.
template <typename Image>
std::vector<Polyline> imaged_arc(const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                                 const EpipolarCurveOptions& options, const Image& image) {
  const double arc = std::atan2(start.cross(end).norm(), start.dot(end));
  std::vector<Polyline> curves;
  Polyline current;
  for (int i = 0; i <= options.samples; ++i) {
    const double s = static_cast<double>(i) / options.samples;
    const Eigen::Vector3d direction =
        arc < 1e-12 ? start
                    : (std::sin((1 - s) * arc) * start + std::sin(s * arc) * end) / std::sin(arc);
    Eigen::Vector2d px = Eigen::Vector2d::Zero();  // GCC 12 -O3 false maybe-uninitialized
    const bool seen = image(direction, &px);
    if (!seen || (!current.empty() && (px - current.back()).norm() > options.max_step_px)) {
      if (current.size() >= 2) curves.push_back(current);
      current.clear();
    }
    if (seen) current.push_back(px);
  }
  if (current.size() >= 2) curves.push_back(current);
  return curves;
}

}  // namespace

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
  return imaged_arc(start, end, options,
                    [&](const Eigen::Vector3d& direction, Eigen::Vector2d* px) {
                      return camera_b.project(direction, px);
                    });
}

std::vector<Polyline> epipolar_curve_noncentral(const PhysicalCamera<double>& camera_a,
                                                const PhysicalCamera<double>& camera_b,
                                                const Rigid3d& b_from_a,
                                                const Eigen::Vector2d& pixel_in_a,
                                                const EpipolarCurveOptions& options) {
  const std::optional<MirrorHit> hit = camera_a.lift(pixel_in_a);
  if (!hit) return {};
  // The ray in b's frame; seen from b's origin F it sweeps the arc from its origin's direction
  // (depth 0) to its direction (depth infinity), in the plane through F and the ray.
  const Eigen::Vector3d origin = b_from_a * hit->point;
  const Eigen::Vector3d direction = (b_from_a.rotation * hit->reflected).normalized();
  if (!(origin.norm() > 1e-12)) throw EstimationError("epipolar curve: the ray starts at F");
  return imaged_arc(origin.normalized(), direction, options,
                    [&](const Eigen::Vector3d& u, Eigen::Vector2d* px) {
                      // The point of the ray seen along u from F: origin + s direction parallel to
                      // u.
                      const Eigen::Vector3d n = u.cross(direction);
                      if (!(n.squaredNorm() > 1e-24))
                        return camera_b.project(origin + 1e6 * direction, px);
                      const double s = origin.cross(u).dot(n) / n.squaredNorm();
                      return s >= 0.0 && camera_b.project(origin + s * direction, px);
                    });
}

double distance_to_polylines(const std::vector<Polyline>& polylines, const Eigen::Vector2d& pixel) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polyline& line : polylines) {
    for (size_t i = 0; i + 1 < line.size(); ++i) {
      const Eigen::Vector2d d = line[i + 1] - line[i];
      const double t =
          std::clamp((pixel - line[i]).dot(d) / std::max(d.squaredNorm(), 1e-30), 0.0, 1.0);
      best = std::min(best, (line[i] + t * d - pixel).norm());
    }
  }
  return best;
}

}  // namespace omni3d
