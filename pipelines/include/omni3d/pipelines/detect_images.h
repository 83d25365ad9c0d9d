#pragma once
// Board detection over a set of image files, for calibration: every image is read (an unreadable
// image is an InputError naming it), all must have the same size, the board is detected in each
// (images without one are listed with the reason), and the principal point guess is the median
// of the mirror circles' centres (the image centre when no circle is found). The checks are
// calib/view_checks.h's.
//
//   CornersFile corners = detect_boards_in_images(paths, board, {}, /*threads=*/2);
//   write_corners_file("corners.yaml", corners);   // calib_files.h
#include <filesystem>
#include <functional>
#include <vector>

#include "omni3d/board/board_detect.h"
#include "omni3d/pipelines/calib_files.h"

namespace omni3d::pipelines {

// Results do not depend on `threads` (each image is independent, results kept in input order).
// `on_image`, when given, is called once per image searched (from the worker threads: it must be
// thread-safe, as omni3d::ProgressLine::step is).
CornersFile detect_boards_in_images(const std::vector<std::filesystem::path>& images,
                                    const BoardSpec& board, const BoardDetectionOptions& options,
                                    int threads = 1,
                                    const std::function<void()>& on_image = nullptr);

}  // namespace omni3d::pipelines
