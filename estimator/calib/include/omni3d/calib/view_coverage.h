#pragma once
// Which calibration views add something, for live calibration: the image is cut into a grid of
// cells and each kept view marks the cells its board's corners fall in; a view adds something
// when it covers a cell no kept view covers, or shows the board in a new orientation (its
// in-image angle, corner 0 -> corner cols-1, in buckets of orientation_step_deg) where its centre
// is (the centre's cell).
//
//   ViewCoverage coverage(512, 512, {});               // 8 x 8 cells, 45-degree buckets
//   if (coverage.adds(corners_px, board.cols)) { coverage.keep(corners_px, board.cols); ... }
//   coverage.percent();                               // covered cells / cells inside the disc
#include <Eigen/Core>
#include <optional>
#include <set>
#include <utility>
#include <vector>

namespace omni3d {

struct ViewCoverageOptions {
  int cells = 8;                     // the grid is cells x cells over the image
  double orientation_step_deg = 45;  // board orientations closer than this are one
};

class ViewCoverage {
 public:
  // disc: the mirror's border circle (centre, radius) in pixels: the cells whose centre lies in
  // it are the ones to cover; without it, every cell.
  ViewCoverage(int width, int height, ViewCoverageOptions options,
               std::optional<std::pair<Eigen::Vector2d, double>> disc = std::nullopt);

  bool adds(const std::vector<Eigen::Vector2d>& corners_px, int cols) const;
  void keep(const std::vector<Eigen::Vector2d>& corners_px, int cols);
  double percent() const;  // of the cells to cover, those covered, 0-100
  // The cells to cover that no kept view covers (row * cells + col, ascending), and a cell's
  // pixel box (its smallest and largest corner): where more views are needed.
  std::vector<int> uncovered_cells() const;
  std::pair<Eigen::Vector2d, Eigen::Vector2d> cell_box(int cell) const;
  int cells_to_cover() const { return static_cast<int>(to_cover_.size()); }

 private:
  std::set<int> cells_of(const std::vector<Eigen::Vector2d>& corners_px) const;
  std::pair<int, int> orientation_key(const std::vector<Eigen::Vector2d>& corners_px,
                                      int cols) const;
  int cell_of(const Eigen::Vector2d& p) const;

  int width_, height_;
  ViewCoverageOptions options_;
  std::set<int> to_cover_, covered_;
  std::set<std::pair<int, int>> orientations_;  // (centre cell, angle bucket)
};

}  // namespace omni3d
