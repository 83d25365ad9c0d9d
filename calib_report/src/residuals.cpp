// The report's numbers: residuals per view, the histogram, correlations, the disc's coverage.
#include <algorithm>
#include <cmath>
#include <limits>

#include "omni3d/calib/view_coverage.h"
#include "omni3d/calib_report/calib_report.h"

namespace omni3d::calib_report {

ViewResiduals view_residuals(const std::string& name, const UnifiedCamera<double>& camera,
                             const Rigid3d& sensor_from_board,
                             const std::vector<Eigen::Vector2d>& corners_px,
                             const std::vector<Eigen::Vector3d>& board_points) {
  ViewResiduals view;
  view.name = name;
  view.detected_px = corners_px;
  double sum = 0.0;
  for (size_t k = 0; k < board_points.size() && k < corners_px.size(); ++k) {
    Eigen::Vector2d px;
    if (!camera.project(sensor_from_board * board_points[k], &px)) {
      px.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    view.residual_px.push_back(px - corners_px[k]);
    sum += view.residual_px.back().squaredNorm();
  }
  const double n = static_cast<double>(view.residual_px.size());
  view.rms_px =
      std::isfinite(sum) && n > 0 ? std::sqrt(sum / n) : std::numeric_limits<double>::infinity();
  return view;
}

void flag_high_views(std::vector<ViewResiduals>* views) {
  std::vector<double> rms;
  for (const ViewResiduals& v : *views) {
    if (v.used) rms.push_back(v.rms_px);
  }
  if (rms.empty()) return;
  std::sort(rms.begin(), rms.end());
  const size_t mid = rms.size() / 2;
  const double median = rms.size() % 2 ? rms[mid] : 0.5 * (rms[mid - 1] + rms[mid]);
  for (ViewResiduals& v : *views) v.high = v.used && v.rms_px > kHighViewRmsFactor * median;
}

std::vector<size_t> views_with_figures(const std::vector<ViewResiduals>& views) {
  std::vector<size_t> order(views.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  if (order.size() <= kMaxViewFigures) return order;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return views[a].rms_px > views[b].rms_px ||
           (std::isnan(views[b].rms_px) && !std::isnan(views[a].rms_px));
  });
  order.resize(kMaxViewFigures);
  std::sort(order.begin(), order.end());
  return order;
}

Histogram histogram(const std::vector<double>& values, int bins) {
  Histogram h;
  double largest = 0.0;
  for (double v : values) largest = std::max(largest, v);
  if (!(largest > 0)) largest = 1.0;
  for (int b = 0; b <= bins; ++b) h.edges.push_back(largest * b / bins);
  h.counts.assign(static_cast<size_t>(bins), 0);
  for (double v : values) {
    const int b = static_cast<int>(std::floor(v / largest * bins));
    ++h.counts[static_cast<size_t>(std::clamp(b, 0, bins - 1))];
  }
  return h;
}

std::vector<Correlation> strongest_correlations(const Eigen::Matrix<double, 11, 11>& correlation,
                                                size_t count) {
  using Camera = UnifiedCamera<double>;
  std::vector<Correlation> out;
  for (int i = 0; i < Camera::N; ++i) {
    for (int j = i + 1; j < Camera::N; ++j) {
      if (std::isfinite(correlation(i, j))) {
        out.push_back({Camera::names()[i], Camera::names()[j], correlation(i, j)});
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Correlation& x, const Correlation& y) {
    return std::abs(x.value) > std::abs(y.value);
  });
  if (out.size() > count) out.resize(count);
  return out;
}

namespace {

// Where a cell is in the disc, in words: its ring and its direction from the centre (image up).
std::string place_of(const Eigen::Vector2d& cell_centre, const Disc& disc) {
  const Eigen::Vector2d d = cell_centre - disc.centre;
  const double r = d.norm() / disc.radius_px;
  const std::string ring = r > 2.0 / 3.0   ? "near the rim"
                           : r > 1.0 / 3.0 ? "half-way out"
                                           : "near the centre";
  if (r <= 1.0 / 3.0) return ring;
  static const char* const kSides[] = {"right", "top right",   "top",    "top left",
                                       "left",  "bottom left", "bottom", "bottom right"};
  const double deg = std::atan2(-d.y(), d.x()) * 180.0 / M_PI + 360.0 + 22.5;
  return ring + " at the " + kSides[static_cast<int>(deg / 45.0) % 8];
}

}  // namespace

Coverage board_coverage(const std::vector<ViewResiduals>& views, int width, int height,
                        const Disc& disc, int cells) {
  ViewCoverageOptions options;
  options.cells = cells;
  ViewCoverage coverage(width, height, options, std::pair(disc.centre, disc.radius_px));
  for (const ViewResiduals& v : views) {
    if (v.used) coverage.keep(v.detected_px, 1);
  }
  Coverage out;
  out.cells = cells;
  out.cells_to_cover = coverage.cells_to_cover();
  out.percent = coverage.percent();
  std::vector<std::pair<std::string, int>> places;  // in the order first met
  for (int cell : coverage.uncovered_cells()) {
    out.uncovered.push_back(coverage.cell_box(cell));
    const std::string place =
        place_of(0.5 * (out.uncovered.back().first + out.uncovered.back().second), disc);
    auto it =
        std::find_if(places.begin(), places.end(), [&](const auto& p) { return p.first == place; });
    if (it == places.end()) {
      places.emplace_back(place, 1);
    } else {
      ++it->second;
    }
  }
  for (const auto& [place, n] : places) {
    out.where += (out.where.empty() ? "" : ", ") + place + " (" + std::to_string(n) +
                 (n == 1 ? " cell)" : " cells)");
  }
  return out;
}

}  // namespace omni3d::calib_report
