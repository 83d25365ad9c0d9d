#pragma once
// Where in an 8-bit image a checkerboard can be, found cheaply: BoardDetector runs
// cv::findChessboardCorners (whose contours and quads cost in proportion to the pixels it is
// given) on that box first (BoardDetectionOptions::classic_in_checker_box), the whole image after
// it fails.
#include <opencv2/core.hpp>

#include "omni3d/board/board.h"

namespace omni3d {

// The side of checker_box's blocks, pixels.
constexpr int kCheckerBlockPx = 16;

// The box holding the image's checker-corner blocks and a margin for the board's outer squares,
// clipped to the image; the whole image when it has no such block or the box would cover more
// than max_area_fraction of it (the search then stops there). A block of kCheckerBlockPx
// pixels is a checker corner's when its range (largest - smallest level) is at least half the
// image's largest block range and its border, binarised at its mid-level with a hysteresis of a
// quarter of its range, changes level at least four times (two dark and two light runs: an
// X-junction, or several; a straight edge, such as a mirror's rim or the disc's hole, changes
// twice). The margin: 1.5 squares (the box's larger side over the board's fewer corners less
// one, which bounds a square's side under any rotation and a 1.5x perspective ratio) and a block.
cv::Rect checker_box(const cv::Mat& gray8, const BoardSpec& board, double max_area_fraction = 1);

}  // namespace omni3d
