#include "omni3d/board/checker_box.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <opencv2/core/hal/intrin.hpp>

namespace omni3d {
namespace {

constexpr int B = kCheckerBlockPx;

// Each whole block's smallest and largest levels, one byte per block, row-major: sixteen pixels of
// a row at a time.
struct BlockExtremes {
  cv::Mat lo, hi;
};
BlockExtremes block_extremes(const cv::Mat& gray8) {
  const int bx = gray8.cols / B, by = gray8.rows / B;
  BlockExtremes e{cv::Mat(by, bx, CV_8U), cv::Mat(by, bx, CV_8U)};
  std::vector<uint8_t> hi(static_cast<size_t>(bx) * B), lo(hi.size());
  for (int j = 0; j < by; ++j) {
    std::fill(hi.begin(), hi.end(), uint8_t{0});
    std::fill(lo.begin(), lo.end(), uint8_t{255});
    for (int y = j * B; y < (j + 1) * B; ++y) {
      const uint8_t* row = gray8.ptr<uint8_t>(y);
      int x = 0;
#if CV_SIMD128
      for (; x + 16 <= bx * B; x += 16) {
        const cv::v_uint8x16 v = cv::v_load(row + x);
        cv::v_store(&hi[x], cv::v_max(cv::v_load(&hi[x]), v));
        cv::v_store(&lo[x], cv::v_min(cv::v_load(&lo[x]), v));
      }
#endif
      for (; x < bx * B; ++x) {
        hi[x] = std::max(hi[x], row[x]);
        lo[x] = std::min(lo[x], row[x]);
      }
    }
    for (int i = 0; i < bx; ++i) {
      const auto first = static_cast<std::ptrdiff_t>(i) * B;
      e.hi.at<uint8_t>(j, i) = *std::max_element(hi.begin() + first, hi.begin() + first + B);
      e.lo.at<uint8_t>(j, i) = *std::min_element(lo.begin() + first, lo.begin() + first + B);
    }
  }
  return e;
}

// The level changes along block (i, j)'s border (its 4 B - 4 pixels, in order round it), with
// hysteresis: a pixel above mid + band is light, below mid - band dark, between it keeps the
// state before it.
int border_level_changes(const cv::Mat& gray8, int i, int j, int mid, int band) {
  const int x0 = i * B, y0 = j * B, x1 = x0 + B - 1, y1 = y0 + B - 1;
  std::vector<uint8_t> border;
  border.reserve(4 * B - 4);
  for (int x = x0; x < x1; ++x) border.push_back(gray8.at<uint8_t>(y0, x));
  for (int y = y0; y < y1; ++y) border.push_back(gray8.at<uint8_t>(y, x1));
  for (int x = x1; x > x0; --x) border.push_back(gray8.at<uint8_t>(y1, x));
  for (int y = y1; y > y0; --y) border.push_back(gray8.at<uint8_t>(y, x0));
  int state = 0, first = 0, changes = 0;  // -1 dark, 1 light, 0 not yet known
  for (uint8_t level : border) {
    const int s = level > mid + band ? 1 : level < mid - band ? -1 : state;
    if (s != state && state != 0) ++changes;
    if (first == 0) first = s;
    state = s;
  }
  return changes + (state != 0 && first != 0 && state != first ? 1 : 0);
}

}  // namespace

cv::Rect checker_box(const cv::Mat& gray8, const BoardSpec& board) {
  if (gray8.type() != CV_8UC1) {
    throw std::invalid_argument("checker_box: the image must be 8-bit gray (one channel)");
  }
  const cv::Rect whole(0, 0, gray8.cols, gray8.rows);
  const BlockExtremes e = block_extremes(gray8);
  cv::Mat range;
  cv::subtract(e.hi, e.lo, range);
  double largest = 0;
  if (!range.empty()) cv::minMaxLoc(range, nullptr, &largest);
  cv::Rect blocks;  // the corner blocks' box, in blocks
  for (int j = 0; j < range.rows; ++j) {
    for (int i = 0; i < range.cols; ++i) {
      const int r = range.at<uint8_t>(j, i);
      if (r == 0 || 2 * r < largest) continue;
      const int mid = (e.hi.at<uint8_t>(j, i) + e.lo.at<uint8_t>(j, i)) / 2;
      if (border_level_changes(gray8, i, j, mid, r / 4) < 4) continue;
      blocks = blocks.area() ? blocks | cv::Rect(i, j, 1, 1) : cv::Rect(i, j, 1, 1);
    }
  }
  if (blocks.area() == 0) return whole;
  const int squares = std::max(1, std::min(board.cols, board.rows) - 1);
  const int margin =
      static_cast<int>(1.5 * std::max(blocks.width, blocks.height) * B / squares) + B;
  const cv::Rect box(blocks.x * B - margin, blocks.y * B - margin, blocks.width * B + 2 * margin,
                     blocks.height * B + 2 * margin);
  return box & whole;
}

}  // namespace omni3d
