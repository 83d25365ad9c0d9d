#include "omni3d/sim/wide_angle_lens.h"

#include <cmath>

#include "omni3d/io/limits.h"

namespace omni3d::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

const EnumNames<LensLaw>& lens_law_names() {
  static const EnumNames<LensLaw> names{{LensLaw::kUnified, "unified"},
                                        {LensLaw::kEquidistant, "equidistant"},
                                        {LensLaw::kEquisolid, "equisolid"}};
  return names;
}

std::string lens_law_name(LensLaw law) { return lens_law_names().name(law); }

WideAngleLens::WideAngleLens(const LensSpec& spec, const PinholeCamera& camera)
    : spec_(spec), camera_(camera), max_theta_(0.5 * spec.fov_deg * kPi / 180.0) {
  UnifiedCamera<double>::VecN p = UnifiedCamera<double>::VecN::Zero();
  const bool exact = spec.law == LensLaw::kUnified;
  p[UnifiedCamera<double>::kXi] = exact ? spec.xi : 1.0;
  p[UnifiedCamera<double>::kK1] = exact ? camera.k1 : 0.0;
  p[UnifiedCamera<double>::kK2] = exact ? camera.k2 : 0.0;
  p[UnifiedCamera<double>::kGammaU] = exact ? camera.fx : 2.0 * camera.fx;
  p[UnifiedCamera<double>::kGammaV] = exact ? camera.fy : 2.0 * camera.fy;
  p[UnifiedCamera<double>::kU0] = camera.cx;
  p[UnifiedCamera<double>::kV0] = camera.cy;
  unified_ = UnifiedCamera<double>(p);
}

double WideAngleLens::radius_of_angle(double theta) const {
  switch (spec_.law) {
    case LensLaw::kUnified: {
      const double m = std::sin(theta) / (std::cos(theta) + spec_.xi), m2 = m * m;
      return m * (1.0 + camera_.k1 * m2 + camera_.k2 * m2 * m2);
    }
    case LensLaw::kEquidistant:
      return theta;
    case LensLaw::kEquisolid:
      return 2.0 * std::sin(0.5 * theta);
  }
  return 0.0;
}

bool WideAngleLens::project(const Eigen::Vector3d& point, Eigen::Vector2d* pixel) const {
  const double rho = std::hypot(point.x(), point.y());
  if (!point.allFinite() || !(rho > 0.0 || point.z() > 0.0)) return false;
  const double theta = std::atan2(rho, point.z());
  if (!(theta <= max_theta_)) return false;
  if (spec_.law == LensLaw::kUnified) return unified_.project(point, pixel);
  const double r = radius_of_angle(theta);
  const double cx = rho > 0 ? point.x() / rho : 0.0, sy = rho > 0 ? point.y() / rho : 0.0;
  *pixel = Eigen::Vector2d(camera_.cx + camera_.fx * r * cx, camera_.cy + camera_.fy * r * sy);
  return true;
}

bool WideAngleLens::ray(const Eigen::Vector2d& pixel, Eigen::Vector3d* bearing) const {
  Eigen::Vector3d b;
  if (spec_.law == LensLaw::kUnified) {
    if (!unified_.lift(pixel, &b)) return false;
  } else {
    const double mx = (pixel.x() - camera_.cx) / camera_.fx,
                 my = (pixel.y() - camera_.cy) / camera_.fy;
    const double r = std::hypot(mx, my);
    if (spec_.law == LensLaw::kEquisolid && !(r <= 2.0)) return false;
    const double theta = spec_.law == LensLaw::kEquidistant ? r : 2.0 * std::asin(0.5 * r);
    if (!(theta <= max_theta_)) return false;
    const double s = r > 0 ? std::sin(theta) / r : 1.0;
    b = Eigen::Vector3d(s * mx, s * my, std::cos(theta));
  }
  // The angle from the axis: acos loses precision near the axis, atan2 does not.
  if (!(std::atan2(std::hypot(b.x(), b.y()), b.z()) <= max_theta_)) return false;
  *bearing = b.normalized();
  return true;
}

UnifiedCamera<double> WideAngleLens::unified_camera() const { return unified_; }

double WideAngleLens::image_circle_radius_px() const {
  return camera_.fx * radius_of_angle(max_theta_);
}

std::string WideAngleLens::invalid_reason() const {
  if (!(spec_.fov_deg > 0.0 && spec_.fov_deg <= limits::kMaxLensFovDeg)) {
    return "lens.fov_deg must be in (0, " + std::to_string(limits::kMaxLensFovDeg) + "]";
  }
  if (spec_.law != LensLaw::kUnified && (camera_.k1 != 0.0 || camera_.k2 != 0.0)) {
    return "camera.k1/k2 apply to the unified lens law only";
  }
  if (spec_.law == LensLaw::kUnified) {
    if (!(spec_.xi >= 0.0)) return "lens.xi must be >= 0";
    // The model's domain: Zs > -min(xi, 1 / xi).
    const double z_min = -(spec_.xi > 1.0 ? 1.0 / spec_.xi : spec_.xi);
    if (!(std::cos(max_theta_) > z_min)) {
      return "lens.fov_deg is beyond the unified model's field for this xi (cos(fov / 2) must "
             "be > -min(xi, 1 / xi))";
    }
  }
  // One pixel for one ray: the image radius must grow with theta over the whole field.
  constexpr int kSteps = 2000;
  double previous = 0.0;
  for (int i = 1; i <= kSteps; ++i) {
    const double r = radius_of_angle(max_theta_ * i / kSteps);
    if (!(r > previous) || !std::isfinite(r)) {
      return "the lens's image radius does not grow with the angle over its field of view "
             "(lens.fov_deg, camera.k1/k2)";
    }
    previous = r;
  }
  return "";
}

}  // namespace omni3d::sim
