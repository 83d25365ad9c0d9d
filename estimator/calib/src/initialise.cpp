// Initialisation with no guess of xi and gamma: a search over (xi, gamma) with a linear pose per
// view (board_pose_from_bearings), scored by the median reprojection rms over the views.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "omni3d/board/board_pose.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;
constexpr double kInf = std::numeric_limits<double>::infinity();
// The search uses at most this many views, evenly spread: the median fit of 10 views is as sharp
// a score as that of more, and the search's cost is proportional to them (calib_bench).
constexpr size_t kMaxSearchViews = 10;
// Log grid of gamma (ratio 1.23 between steps over the default range of 60), then golden-section
// steps in the best point's two grid cells (each shrinks the bracket by 0.618: 1e-5 of gamma).
constexpr int kGridSteps = 20;
constexpr int kGoldenSteps = 24;

Camera candidate(double xi, double gamma, const InitialisationOptions& options) {
  return Camera::ideal(xi, gamma, options.mirror_reflection ? -gamma : gamma,
                       options.principal_point.x(), options.principal_point.y());
}

// Linear pose and its reprojection rms for one view; +inf when a corner does not lift or project.
double view_fit(const Camera& camera, const CalibrationView& view,
                const std::vector<Eigen::Vector3d>& points, Rigid3d* pose) {
  std::vector<Eigen::Vector3d> bearings(view.corners_px.size());
  for (size_t k = 0; k < bearings.size(); ++k) {
    if (!camera.lift(view.corners_px[k], &bearings[k])) return kInf;
  }
  try {
    *pose = board_pose_from_bearings(bearings, points);
  } catch (const EstimationError&) {
    return kInf;
  }
  return board_reprojection_rms(camera, *pose, view.corners_px, points);
}

double median_fit(const Camera& camera, const std::vector<const CalibrationView*>& views,
                  const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> fits;
  Rigid3d pose;
  for (const CalibrationView* view : views) fits.push_back(view_fit(camera, *view, points, &pose));
  std::nth_element(fits.begin(), fits.begin() + fits.size() / 2, fits.end());
  return fits[fits.size() / 2];
}

// The median of the finite values; +inf when there are none.
double finite_median(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  if (values.empty()) return kInf;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

}  // namespace

void pose_views(const UnifiedCamera<double>& camera, const std::vector<CalibrationView>& views,
                const std::vector<Eigen::Vector3d>& points, double max_fit_factor,
                double min_limit_px, std::vector<std::optional<Rigid3d>>* poses,
                std::vector<RejectedView>* rejected) {
  std::vector<Rigid3d> linear(views.size());
  std::vector<double> fits(views.size());
  for (size_t v = 0; v < views.size(); ++v)
    fits[v] = view_fit(camera, views[v], points, &linear[v]);
  // The limit scales with the model's own fit (an undistorted start fits a wide-angle lens's
  // views at several pixels, a mirror's at a fraction of one: a view far worse than the others
  // has corners the model cannot explain), and never under a fraction of the image.
  const double median = finite_median(fits);
  const double limit = std::max(max_fit_factor * median, min_limit_px);
  poses->assign(views.size(), std::nullopt);
  for (size_t v = 0; v < views.size(); ++v) {
    if (fits[v] <= limit) {
      (*poses)[v] = linear[v];
      continue;
    }
    std::ostringstream reason;
    reason << "cannot be initialised: ";
    if (std::isfinite(fits[v])) {
      reason << "its linear pose reprojects at " << fits[v] << " px under the initial model (limit "
             << limit << " px = max(" << max_fit_factor << " x the views' median " << median
             << " px, " << min_limit_px << " px of the image))";
    } else {
      reason << "its corners do not lift or project under the initial model";
    }
    rejected->push_back({views[v].name, reason.str()});
  }
}

std::string InitialisationOptions::invalid_reason() const {
  if (!(principal_point.x() >= 0 && principal_point.y() >= 0)) {
    return "a principal point guess (border circle or image centre) is required";
  }
  if (gamma_min < 0 || gamma_max < 0 || (gamma_max > 0 && gamma_max <= gamma_min)) {
    return "gamma range must satisfy 0 < gamma_min < gamma_max (or both 0 for automatic)";
  }
  if (xi_candidates.empty()) return "xi_candidates must not be empty";
  for (double xi : xi_candidates) {
    if (!(xi >= 0)) return "xi candidates must be >= 0";
  }
  if (!(max_view_rms_factor >= 1)) return "max_view_rms_factor must be >= 1";
  if (!(min_view_rms_limit >= 0)) return "min_view_rms_limit must be >= 0";
  return "";
}

UnifiedCamera<double> initialise_calibration(const std::vector<CalibrationView>& views,
                                             const BoardSpec& board,
                                             const InitialisationOptions& options,
                                             std::vector<std::optional<Rigid3d>>* poses,
                                             std::vector<RejectedView>* rejected) {
  if (const std::string reason = options.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("initialisation: " + reason);
  }
  if (views.empty()) throw EstimationError("initialisation: no views");
  const std::vector<Eigen::Vector3d> points = board.points();
  std::vector<const CalibrationView*> search_views;
  const size_t step = (views.size() + kMaxSearchViews - 1) / kMaxSearchViews;
  for (size_t v = 0; v < views.size(); v += step) search_views.push_back(&views[v]);

  const double scale = std::max(options.principal_point.x(), options.principal_point.y());
  const double gamma_min = options.gamma_min > 0 ? options.gamma_min : 0.05 * scale;
  const double gamma_max = options.gamma_max > 0 ? options.gamma_max : 3.0 * scale;
  // Coarse log grid over gamma for each xi, then a golden-section search around the best.
  double best_xi = options.xi_candidates.front(), best_gamma = gamma_min, best_fit = kInf;
  for (double xi : options.xi_candidates) {
    for (int i = 0; i <= kGridSteps; ++i) {
      const double gamma = gamma_min * std::pow(gamma_max / gamma_min, double(i) / kGridSteps);
      const double fit = median_fit(candidate(xi, gamma, options), search_views, points);
      if (fit < best_fit) std::tie(best_xi, best_gamma, best_fit) = std::tie(xi, gamma, fit);
    }
  }
  if (!std::isfinite(best_fit)) {
    throw EstimationError(
        "initialisation: no (xi, gamma) fits more than half of the views (check the principal "
        "point, the board size and the mirror_reflection option)");
  }
  // Golden-section search over log gamma in the grid cell on either side of the best point: one
  // new evaluation per step (the other interior point is kept).
  const double ratio = std::pow(gamma_max / gamma_min, 1.0 / kGridSteps);
  const auto fit_at = [&](double log_gamma) {
    return median_fit(candidate(best_xi, std::exp(log_gamma), options), search_views, points);
  };
  const double golden = (std::sqrt(5.0) - 1) / 2;
  double lo = std::log(best_gamma / ratio), hi = std::log(best_gamma * ratio);
  double a = hi - golden * (hi - lo), b = lo + golden * (hi - lo);
  double fit_a = fit_at(a), fit_b = fit_at(b);
  for (int i = 0; i < kGoldenSteps; ++i) {
    if (fit_a < fit_b) {
      std::tie(hi, b, fit_b) = std::tie(b, a, fit_a);
      a = hi - golden * (hi - lo);
      fit_a = fit_at(a);
    } else {
      std::tie(lo, a, fit_a) = std::tie(a, b, fit_b);
      b = lo + golden * (hi - lo);
      fit_b = fit_at(b);
    }
  }
  const double refined_log_gamma = fit_a < fit_b ? a : b;
  if (std::min(fit_a, fit_b) < best_fit) best_gamma = std::exp(refined_log_gamma);
  const Camera camera = candidate(best_xi, best_gamma, options);

  pose_views(camera, views, points, options.max_view_rms_factor, options.min_view_rms_limit * scale,
             poses, rejected);
  return camera;
}

}  // namespace omni3d
