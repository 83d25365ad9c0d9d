#include "omni3d/calib/view_coverage.h"

#include <algorithm>
#include <cmath>

namespace omni3d {

ViewCoverage::ViewCoverage(int width, int height, ViewCoverageOptions options,
                           std::optional<std::pair<Eigen::Vector2d, double>> disc)
    : width_(width), height_(height), options_(options) {
  const int n = options_.cells;
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      const Eigen::Vector2d centre((col + 0.5) * width_ / n, (row + 0.5) * height_ / n);
      if (!disc || (centre - disc->first).norm() <= disc->second) to_cover_.insert(row * n + col);
    }
  }
}

int ViewCoverage::cell_of(const Eigen::Vector2d& p) const {
  const int n = options_.cells;
  const int col = std::clamp(static_cast<int>(std::floor(p.x() * n / width_)), 0, n - 1);
  const int row = std::clamp(static_cast<int>(std::floor(p.y() * n / height_)), 0, n - 1);
  return row * n + col;
}

std::set<int> ViewCoverage::cells_of(const std::vector<Eigen::Vector2d>& corners_px) const {
  std::set<int> cells;
  for (const Eigen::Vector2d& p : corners_px) cells.insert(cell_of(p));
  return cells;
}

std::pair<int, int> ViewCoverage::orientation_key(const std::vector<Eigen::Vector2d>& corners_px,
                                                  int cols) const {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : corners_px) centre += p;
  centre /= static_cast<double>(corners_px.size());
  const Eigen::Vector2d row = corners_px[cols - 1] - corners_px[0];
  const double deg = std::atan2(row.y(), row.x()) * 180.0 / M_PI + 180.0;  // [0, 360]
  const int buckets =
      std::max(1, static_cast<int>(std::lround(360.0 / options_.orientation_step_deg)));
  const int bucket = static_cast<int>(deg / 360.0 * buckets) % buckets;
  return {cell_of(centre), bucket};
}

bool ViewCoverage::adds(const std::vector<Eigen::Vector2d>& corners_px, int cols) const {
  if (corners_px.size() < static_cast<size_t>(cols) || cols < 2) return false;
  for (int cell : cells_of(corners_px)) {
    if (!covered_.count(cell)) return true;
  }
  return !orientations_.count(orientation_key(corners_px, cols));
}

void ViewCoverage::keep(const std::vector<Eigen::Vector2d>& corners_px, int cols) {
  const std::set<int> cells = cells_of(corners_px);
  covered_.insert(cells.begin(), cells.end());
  orientations_.insert(orientation_key(corners_px, cols));
}

double ViewCoverage::percent() const {
  if (to_cover_.empty()) return 0.0;
  int n = 0;
  for (int cell : to_cover_) n += covered_.count(cell) > 0;
  return 100.0 * n / static_cast<double>(to_cover_.size());
}

std::vector<int> ViewCoverage::uncovered_cells() const {
  std::vector<int> out;
  for (int cell : to_cover_) {
    if (!covered_.count(cell)) out.push_back(cell);
  }
  return out;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> ViewCoverage::cell_box(int cell) const {
  const int n = options_.cells;
  const double w = static_cast<double>(width_) / n, h = static_cast<double>(height_) / n;
  const Eigen::Vector2d low((cell % n) * w, (cell / n) * h);
  return {low, low + Eigen::Vector2d(w, h)};
}

}  // namespace omni3d
