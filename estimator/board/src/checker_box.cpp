#include "omni3d/board/checker_box.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <opencv2/core/hal/intrin.hpp>

namespace omni3d {
namespace {

constexpr int B = kCheckerBlockPx;

// The largest and smallest of B levels.
uint8_t largest_of(const uint8_t* p) {
#if CV_SIMD128
  static_assert(B == 16, "one v_uint8x16 per block row");
  return cv::v_reduce_max(cv::v_load(p));
#else
  return *std::max_element(p, p + B);
#endif
}
uint8_t smallest_of(const uint8_t* p) {
#if CV_SIMD128
  return cv::v_reduce_min(cv::v_load(p));
#else
  return *std::min_element(p, p + B);
#endif
}

// Each whole block's smallest and largest levels, one byte per block, row-major: per block row,
// each column's extremes over its B rows (sixteen columns at a time), then each block's over its
// B columns.
struct BlockExtremes {
  cv::Mat lo, hi;
};
BlockExtremes block_extremes(const cv::Mat& gray8) {
  const int bx = gray8.cols / B, by = gray8.rows / B, width = bx * B;
  BlockExtremes e{cv::Mat(by, bx, CV_8U), cv::Mat(by, bx, CV_8U)};
  std::vector<uint8_t> hi(static_cast<size_t>(width)), lo(hi.size());
  for (int j = 0; j < by; ++j) {
    std::fill(hi.begin(), hi.end(), uint8_t{0});
    std::fill(lo.begin(), lo.end(), uint8_t{255});
    for (int y = j * B; y < (j + 1) * B; ++y) {
      const uint8_t* row = gray8.ptr<uint8_t>(y);
      int x = 0;
#if CV_SIMD128
      for (; x + 16 <= width; x += 16) {
        const cv::v_uint8x16 v = cv::v_load(row + x);
        cv::v_store(&hi[x], cv::v_max(cv::v_load(&hi[x]), v));
        cv::v_store(&lo[x], cv::v_min(cv::v_load(&lo[x]), v));
      }
#endif
      for (; x < width; ++x) {
        hi[x] = std::max(hi[x], row[x]);
        lo[x] = std::min(lo[x], row[x]);
      }
    }
    for (int i = 0; i < bx; ++i) {
      e.hi.at<uint8_t>(j, i) = largest_of(&hi[static_cast<size_t>(i) * B]);
      e.lo.at<uint8_t>(j, i) = smallest_of(&lo[static_cast<size_t>(i) * B]);
    }
  }
  return e;
}

// The level changes along block (i, j)'s border (its 4 B - 4 pixels, in order round it), with
// hysteresis: a pixel above mid + band is light, below mid - band dark, between it keeps the
// state before it.
int border_level_changes(const cv::Mat& gray8, int i, int j, int mid, int band) {
  const int x0 = i * B, y0 = j * B, x1 = x0 + B - 1, y1 = y0 + B - 1;
  std::array<uint8_t, 4 * B - 4> border{};
  size_t n = 0;
  const uint8_t* top = gray8.ptr<uint8_t>(y0);
  const uint8_t* bottom = gray8.ptr<uint8_t>(y1);
  for (int x = x0; x < x1; ++x) border[n++] = top[x];
  for (int y = y0; y < y1; ++y) border[n++] = gray8.ptr<uint8_t>(y)[x1];
  for (int x = x1; x > x0; --x) border[n++] = bottom[x];
  for (int y = y1; y > y0; --y) border[n++] = gray8.ptr<uint8_t>(y)[x0];
  int state = 0, first = 0, changes = 0;  // -1 dark, 1 light, 0 not yet known
  for (uint8_t level : border) {
    const int s = level > mid + band ? 1 : level < mid - band ? -1 : state;
    changes += s != state && state != 0;
    if (first == 0) first = s;
    state = s;
  }
  return changes + (state != 0 && first != 0 && state != first ? 1 : 0);
}

// The box of `blocks` (in blocks) in pixels, with the margin for the board's outer squares
// (checker_box), clipped to the image `whole`.
cv::Rect with_margin(const cv::Rect& blocks, const BoardSpec& board, const cv::Rect& whole) {
  const int squares = std::max(1, std::min(board.cols, board.rows) - 1);
  const int margin =
      static_cast<int>(1.5 * std::max(blocks.width, blocks.height) * B / squares) + B;
  const cv::Rect box(blocks.x * B - margin, blocks.y * B - margin, blocks.width * B + 2 * margin,
                     blocks.height * B + 2 * margin);
  return box & whole;
}

}  // namespace

cv::Rect checker_box(const cv::Mat& gray8, const BoardSpec& board, double max_area_fraction) {
  if (gray8.type() != CV_8UC1) {
    throw std::invalid_argument("checker_box: the image must be 8-bit gray (one channel)");
  }
  const cv::Rect whole(0, 0, gray8.cols, gray8.rows);
  const BlockExtremes e = block_extremes(gray8);
  cv::Mat range;
  cv::subtract(e.hi, e.lo, range);
  double largest = 0;
  if (!range.empty()) cv::minMaxLoc(range, nullptr, &largest);
  const double max_area = max_area_fraction * static_cast<double>(whole.area());
  cv::Rect blocks;  // the corner blocks' box, in blocks
  for (int j = 0; j < range.rows; ++j) {
    for (int i = 0; i < range.cols; ++i) {
      const int r = range.at<uint8_t>(j, i);
      if (r == 0 || 2 * r < largest || blocks.contains(cv::Point(i, j))) continue;
      const int mid = (e.hi.at<uint8_t>(j, i) + e.lo.at<uint8_t>(j, i)) / 2;
      if (border_level_changes(gray8, i, j, mid, r / 4) < 4) continue;
      blocks = blocks.area() ? blocks | cv::Rect(i, j, 1, 1) : cv::Rect(i, j, 1, 1);
      if (with_margin(blocks, board, whole).area() > max_area) return whole;
    }
  }
  return blocks.area() ? with_margin(blocks, board, whole) : whole;
}

}  // namespace omni3d
