// find_chessboard_corners_sb (omni3d/board/opencv_sb.h): on a real 190-degree fisheye view where
// OpenCV's exhaustive findChessboardCornersSB finds the board for some states of the thread's
// cv::theRNG() and not for others (tests/data/realdata/fisheye, README there), the pinned call
// gives one result whatever the state before it, and leaves that state as it was.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "omni3d/board/opencv_sb.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;

struct SbResult {
  bool found = false;
  std::vector<cv::Point2f> corners;
};

SbResult search_with_rng_state(const cv::Mat& gray8, uint64_t state) {
  cv::theRNG().state = state;
  SbResult result;
  cv::Mat meta;
  result.found = find_chessboard_corners_sb(
      gray8, cv::Size(7, 6), &result.corners,
      cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY, &meta);
  EXPECT_EQ(cv::theRNG().state, state) << "the caller's RNG state is restored";
  return result;
}

TEST(OpenCvSb, ResultDoesNotDependOnTheThreadsRng) {
  const fs::path image =
      fs::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata/fisheye/Fisheye190deg/Fisheye190deg5.jpg";
  const cv::Mat gray8 = cv::imread(image.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(gray8.empty()) << image;
  // With cv::findChessboardCornersSB itself, seeds 1 and 23 disagree on this image (measured
  // with OpenCV 4.6: found for seeds 23, 24 and 31 of 1-40).
  const SbResult first = search_with_rng_state(gray8, 1);
  const SbResult again = search_with_rng_state(gray8, 23);
  EXPECT_EQ(again.found, first.found);
  ASSERT_EQ(again.corners.size(), first.corners.size());
  for (size_t i = 0; i < first.corners.size(); ++i) {
    EXPECT_EQ(again.corners[i], first.corners[i]) << "corner " << i;
  }
}

}  // namespace
}  // namespace omni3d
