// The pipelines layer's part of the SLAM (pipelines/slam.h): the mask files a render writes are
// read for the front end, whatever their bit depth; without one, the mirror circle of the image.
#include "omni3d/pipelines/slam.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "omni3d/io/image_io.h"

namespace omni3d::pipelines {
namespace {

TEST(MirrorMask, AMaskFileIsReadAsEightBitsElseTheImageIsSearched) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("omni3d_mirror_mask_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  cv::Mat disc(32, 48, CV_16UC1, cv::Scalar(0));
  disc(cv::Rect(8, 4, 16, 20)).setTo(65535);
  write_image(dir / "mask_low.png", disc, ImageBits::k16);
  const cv::Mat mask = mirror_mask(dir / "mask_low.png", cv::Mat());
  ASSERT_EQ(mask.type(), CV_8UC1);
  EXPECT_EQ(mask.size(), disc.size());
  EXPECT_EQ(cv::countNonZero(mask == 255), 16 * 20);
  EXPECT_EQ(cv::countNonZero(mask), 16 * 20);
  // No file: no image means no mask, and a black image has no mirror circle to find.
  EXPECT_TRUE(mirror_mask(dir / "mask_high.png", cv::Mat()).empty());
  EXPECT_TRUE(mirror_mask(dir / "mask_high.png", cv::Mat(64, 64, CV_8UC1, cv::Scalar(0))).empty());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace omni3d::pipelines
