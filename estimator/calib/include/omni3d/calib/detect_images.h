#pragma once
// Board detection over a set of image files, for calibration: every image is read (an unreadable
// image is an InputError naming it), all must have the same size, the board is detected in each
// (images without one are listed with the reason), and the principal point guess is the median
// of the mirror circles' centres (the image centre when no circle is found).
//
//   CornersFile corners = detect_boards_in_images(paths, board, {}, /*threads=*/2);
//   write_corners_file("corners.yaml", corners);   // calib_files.h
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "omni3d/board/board_detect.h"
#include "omni3d/calib/calib_files.h"

namespace omni3d {

// for_each_index_in_parallel (io/parallel.h): work(i) for every image i on up to `threads`
// threads; per-image work that stores its result at index i gives the same results, and the same
// error (the first in index order), for any thread count.
void for_each_image_in_parallel(size_t count, int threads, const std::function<void(size_t)>& work);

// The checks every set of calibration images gets before any board is searched for, each an
// InputError naming the file: at most limits::kMaxViews images; all of one size (the first
// image's; `sizes` may hold the first images only, as they are read); a board whose squares would
// be smaller than limits::kMinPixelsPerSquare even if it filled the image cannot be found in it;
// a board is searched for in images of at most limits::kMaxBoardSearchPixels.
void check_view_count(size_t count, const std::string& flag);
void check_same_image_size(const std::vector<std::filesystem::path>& files,
                           const std::vector<cv::Size>& sizes);
void check_board_fits(const BoardSpec& board, const cv::Size& image_size,
                      const std::filesystem::path& file);

// Results do not depend on `threads` (each image is independent, results kept in input order).
// `on_image`, when given, is called once per image searched (from the worker threads: it must be
// thread-safe, as omni3d::ProgressLine::step is).
CornersFile detect_boards_in_images(const std::vector<std::filesystem::path>& images,
                                    const BoardSpec& board, const BoardDetectionOptions& options,
                                    int threads = 1,
                                    const std::function<void()>& on_image = nullptr);

}  // namespace omni3d
