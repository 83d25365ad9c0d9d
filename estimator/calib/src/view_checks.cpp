#include "omni3d/calib/view_checks.h"

#include <algorithm>

#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/parallel.h"

namespace omni3d {

void for_each_image_in_parallel(size_t count, int threads,
                                const std::function<void(size_t)>& work) {
  for_each_index_in_parallel(count, threads, work);
}

void check_view_count(size_t count, const std::string& flag) {
  check_limit(static_cast<std::int64_t>(count), limits::kMaxViews, "", 0, flag + " (images)");
}

void check_same_image_size(const std::string& file, const cv::Size& size,
                           const std::string& first_file, const cv::Size& first_size) {
  if (size == first_size) return;
  throw InputError(file, 0, "",
                   "image size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                       " differs from " + first_file + "'s " + std::to_string(first_size.width) +
                       "x" + std::to_string(first_size.height));
}

void check_board_fits(const BoardSpec& board, const cv::Size& image_size, const std::string& file) {
  check_limit(static_cast<std::int64_t>(image_size.area()), limits::kMaxBoardSearchPixels, file, 0,
              "image size (pixels searched for a board)");
  const int squares = std::max(board.cols, board.rows) + 1;
  const int side = std::max(image_size.width, image_size.height);
  if (squares * limits::kMinPixelsPerSquare > side) {
    throw InputError(file, 0, "",
                     "a board of " + std::to_string(board.cols) + "x" + std::to_string(board.rows) +
                         " inner corners cannot be seen in a " + std::to_string(image_size.width) +
                         "x" + std::to_string(image_size.height) + " image (" +
                         std::to_string(squares) + " squares of at least " +
                         std::to_string(limits::kMinPixelsPerSquare) + " pixels)");
  }
}

}  // namespace omni3d
