#pragma once
// The checks every set of calibration images gets before any board is searched for, and the
// loop that searches them, on images already read (pipelines/detect_images.h reads them):
//
//   check_view_count(files.size(), "--images");
//   check_board_fits(board, image.size(), file);   // file: the image's name, for the message
#include <cstddef>
#include <functional>
#include <string>

#include <opencv2/core.hpp>

#include "omni3d/board/board.h"

namespace omni3d {

// for_each_index_in_parallel (io/parallel.h): work(i) for every image i on up to `threads`
// threads; per-image work that stores its result at index i gives the same results, and the same
// error (the first in index order), for any thread count.
void for_each_image_in_parallel(size_t count, int threads, const std::function<void(size_t)>& work);

// Each an InputError naming the file: at most limits::kMaxViews images; an image of a size other
// than the first image's; a board whose squares would be smaller than limits::kMinPixelsPerSquare
// even if it filled the image cannot be found in it; a board is searched for in images of at most
// limits::kMaxBoardSearchPixels.
void check_view_count(size_t count, const std::string& flag);
void check_same_image_size(const std::string& file, const cv::Size& size,
                           const std::string& first_file, const cv::Size& first_size);
void check_board_fits(const BoardSpec& board, const cv::Size& image_size, const std::string& file);

}  // namespace omni3d
