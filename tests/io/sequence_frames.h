#pragma once
// The frame pairs that sequence_test.cpp and its child program (sequence_writer_child.cpp) agree
// on.
#include <cstdint>

#include <opencv2/core.hpp>

namespace omni3d::test_support {

// A 48 x 40 image whose every pixel says which frame and camera it is.
inline cv::Mat frame_image(int index, int camera) {
  cv::Mat image(40, 48, CV_8U);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      image.at<std::uint8_t>(r, c) =
          static_cast<std::uint8_t>((index * 7 + camera * 101 + r + c) % 256);
    }
  }
  return image;
}

inline std::int64_t time_of(int index) { return 1'000'000'000'000 + index * 33'333'333LL; }

}  // namespace omni3d::test_support
