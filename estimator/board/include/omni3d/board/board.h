#pragma once
// The calibration target: a planar checkerboard described by its count of INNER corners.
//
// Board frame and corner order (shared by detection, calibration and stereo):
//   - origin at the first inner corner, x along a row (increasing column index), y along a
//     column (increasing row index), z = x cross y, so z = 0 on the board plane;
//   - corner k = row * cols + col is at (col * square_m, row * square_m, 0), row-major;
//   - seen from its printed face, z points away from the viewer (as in OpenCV), and the square
//     between corners 0, 1, cols and cols + 1 is dark (the sim's boards are so). Detection fixes
//     the origin by that colour when cols + rows is odd (e.g. 9x6); when it is even a
//     180-degree ambiguity remains (harmless for calibration, not for stereo).
// The detector orders its corners to match this (see board_detect.h), so index k of detected
// corners and of points() name the same physical corner.
//
//   BoardSpec board{.cols = 8, .rows = 6, .square_m = 0.03};
//   std::vector<Eigen::Vector3d> points_in_board = board.points();   // 48 points
#include <Eigen/Core>
#include <string>
#include <vector>

namespace omni3d {

struct BoardSpec {
  int cols = 0;           // inner corners along a row (x)
  int rows = 0;           // inner corners along a column (y)
  double square_m = 0.0;  // side of a square, metres

  int corner_count() const { return cols * rows; }
  int index(int row, int col) const { return row * cols + col; }
  // Inner-corner positions in the board frame, in the order above.
  std::vector<Eigen::Vector3d> points() const;
  // Empty when usable, else the reason (e.g. "cols must be >= 2").
  std::string invalid_reason() const;
};

// Parses "COLSxROWS" (e.g. "8x6"); throws InputError(file "", key) naming the text when bad.
BoardSpec parse_board_size(const std::string& text, double square_m, const std::string& key);

}  // namespace omni3d
