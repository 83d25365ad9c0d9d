// ViewCoverage: which live calibration views add coverage of the image or a new orientation.
#include "omni3d/calib/view_coverage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace omni3d {
namespace {

// A 3 x 2 grid of corners, spacing `step` px, rotated by `deg` about its first corner at `origin`.
std::vector<Eigen::Vector2d> grid(Eigen::Vector2d origin, double step, double deg) {
  const double a = deg * M_PI / 180.0;
  const Eigen::Vector2d x(std::cos(a), std::sin(a)), y(-std::sin(a), std::cos(a));
  std::vector<Eigen::Vector2d> corners;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) corners.push_back(origin + step * (c * x + r * y));
  }
  return corners;
}

TEST(ViewCoverage, AViewAddsNewCellsOrANewOrientationOnly) {
  ViewCoverage coverage(400, 400, {});       // 8 x 8 cells of 50 px
  const auto first = grid({10, 10}, 20, 0);  // cells (0,0), (0,1)
  EXPECT_TRUE(coverage.adds(first, 3));
  coverage.keep(first, 3);
  EXPECT_DOUBLE_EQ(coverage.percent(), 100.0 * 2 / 64);
  EXPECT_FALSE(coverage.adds(grid({12, 12}, 20, 0), 3)) << "the same cells, the same orientation";
  EXPECT_TRUE(coverage.adds(grid({10, 10}, 20, 200), 3)) << "turned beyond the step: new";
  EXPECT_TRUE(coverage.adds(grid({210, 210}, 20, 0), 3)) << "new cells";
  EXPECT_FALSE(coverage.adds({}, 3));
}

TEST(ViewCoverage, OnlyTheCellsInsideTheMirrorDiscAreToCover) {
  // A disc of radius 100 at the centre of 400 x 400: the cells of the middle 4 x 4 whose centres
  // lie within 100 px, 12 of them (the block's corner cells' centres are 106 px away).
  ViewCoverage coverage(400, 400, {}, std::pair(Eigen::Vector2d(200, 200), 100.0));
  coverage.keep(grid({160, 160}, 30, 0), 3);  // corners in cells (row 3, cols 3 and 4)
  EXPECT_NEAR(coverage.percent(), 100.0 * 2 / 12, 1e-9);
  coverage.keep(grid({5, 5}, 10, 0), 3);  // a cell outside the disc counts for nothing
  EXPECT_NEAR(coverage.percent(), 100.0 * 2 / 12, 1e-9);
}

TEST(ViewCoverage, TheUncoveredCellsOfTheDiscAreListedWithTheirBoxes) {
  ViewCoverage coverage(400, 400, {}, std::pair(Eigen::Vector2d(200, 200), 100.0));
  EXPECT_EQ(coverage.cells_to_cover(), 12);
  EXPECT_EQ(coverage.uncovered_cells().size(), 12u);
  coverage.keep(grid({160, 160}, 30, 0), 3);  // cells (row 3, cols 3 and 4): 27 and 28
  const std::vector<int> uncovered = coverage.uncovered_cells();
  ASSERT_EQ(uncovered.size(), 10u);
  EXPECT_EQ(std::count(uncovered.begin(), uncovered.end(), 27), 0);
  EXPECT_EQ(std::count(uncovered.begin(), uncovered.end(), 28), 0);
  EXPECT_EQ(std::count(uncovered.begin(), uncovered.end(), 36), 1);  // row 4, col 4
  const auto [low, high] = coverage.cell_box(36);
  EXPECT_EQ(low, Eigen::Vector2d(200, 200));
  EXPECT_EQ(high, Eigen::Vector2d(250, 250));
}

}  // namespace
}  // namespace omni3d
