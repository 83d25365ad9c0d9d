#include "omni3d/board/opencv_sb.h"

#include <cstdint>

#include <opencv2/calib3d.hpp>

namespace omni3d {

bool find_chessboard_corners_sb(const cv::Mat& image, cv::Size pattern,
                                std::vector<cv::Point2f>* corners, int flags, cv::Mat* meta) {
  cv::RNG& rng = cv::theRNG();
  const uint64_t callers_state = rng.state;
  rng.state = cv::RNG().state;
  const bool found = cv::findChessboardCornersSB(image, pattern, *corners, flags, *meta);
  rng.state = callers_state;
  return found;
}

}  // namespace omni3d
