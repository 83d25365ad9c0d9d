#include "omni3d/board/board.h"

#include <algorithm>
#include <cmath>

#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"

namespace omni3d {

std::vector<Eigen::Vector3d> BoardSpec::points() const {
  std::vector<Eigen::Vector3d> result;
  result.reserve(static_cast<size_t>(corner_count()));
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      result.emplace_back(col * square_m, row * square_m, 0.0);
    }
  }
  return result;
}

std::string BoardSpec::invalid_reason() const {
  if (cols < 2) return "cols must be >= 2 (inner corners), got " + std::to_string(cols);
  if (rows < 2) return "rows must be >= 2 (inner corners), got " + std::to_string(rows);
  if (std::max(cols, rows) > limits::kMaxBoardCornersPerSide) {
    return std::to_string(cols) + "x" + std::to_string(rows) +
           " inner corners: above the limit of " + std::to_string(limits::kMaxBoardCornersPerSide) +
           " per side";
  }
  if (!(std::isfinite(square_m) && square_m > 0)) return "square size must be > 0 metres";
  return "";
}

BoardSpec parse_board_size(const std::string& text, double square_m, const std::string& key) {
  BoardSpec board;
  board.square_m = square_m;
  const size_t x = text.find_first_of("xX");
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    size_t used_cols = 0, used_rows = 0;
    board.cols = std::stoi(text.substr(0, x), &used_cols);
    board.rows = std::stoi(text.substr(x + 1), &used_rows);
    if (used_cols != x || used_rows != text.size() - x - 1) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw FlagError(key, "expected COLSxROWS of inner corners (e.g. 8x6), got '" + text + "'");
  }
  const std::string reason = board.invalid_reason();
  if (!reason.empty()) throw FlagError(key, reason);
  return board;
}

}  // namespace omni3d
