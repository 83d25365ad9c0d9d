// `omni3d epipolar` as the pipelines layer runs it (pipelines/epipolar.h): a pixel of the low
// image is crossed in red there and its epipolar curve drawn in green on the high image; a pixel
// off its image is a FlagError naming the flag, and nothing is written.
#include "omni3d/pipelines/epipolar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/pipelines/stereo_calib_file.h"
#include "temp_dir.h"

namespace omni3d::pipelines {
namespace {

// The pixels of an RGB image whose `channel` is over 100 and the others under 50.
int pixels_of(const cv::Mat& rgb, int channel) {
  int n = 0;
  for (int r = 0; r < rgb.rows; ++r) {
    for (int c = 0; c < rgb.cols; ++c) {
      const cv::Vec3b p = rgb.at<cv::Vec3b>(r, c);
      n += p[channel] > 100 && p[(channel + 1) % 3] < 50 && p[(channel + 2) % 3] < 50;
    }
  }
  return n;
}

TEST(RunEpipolarCommand, CrossesThePixelAndDrawsItsCurveOnTheOtherImage) {
  const auto dir = fresh_temp_dir("epipolar_test");
  StereoRig rig;  // the high sensor 10 cm above the low one, both looking up
  rig.low = UnifiedCamera<double>::ideal(0.9, 60.0, 60.0, 64.0, 64.0);
  rig.high = rig.low;
  rig.high_from_low = Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, -0.1));
  write_stereo_calib(dir / "stereo_calib.yaml", rig);
  const cv::Mat grey(128, 128, CV_8UC1, cv::Scalar(40));
  write_image(dir / "low.png", grey, ImageBits::k8);
  write_image(dir / "high.png", grey, ImageBits::k8);
  EpipolarCommandOptions o{(dir / "stereo_calib.yaml").string(),
                           (dir / "low.png").string(),
                           (dir / "high.png").string(),
                           {Eigen::Vector2d(96, 64)},
                           {},
                           1,
                           (dir / "out").string()};
  run_epipolar_command(o);
  const cv::Mat low = read_image(dir / "out" / "epipolar_low.png");
  const cv::Mat high = read_image(dir / "out" / "epipolar_high.png");
  ASSERT_EQ(low.type(), CV_8UC3);
  EXPECT_EQ(low.at<cv::Vec3b>(64, 96), cv::Vec3b(255, 0, 0));  // the red cross, RGB
  EXPECT_EQ(pixels_of(low, 1), 0);
  EXPECT_GT(pixels_of(high, 1), 20);  // the curve
  int top = high.rows, bottom = -1, left = high.cols;
  for (int r = 0; r < high.rows; ++r) {
    for (int c = 0; c < high.cols; ++c) {
      if (high.at<cv::Vec3b>(r, c)[1] <= 100) continue;
      top = std::min(top, r), bottom = std::max(bottom, r), left = std::min(left, c);
    }
  }
  // The high sensor on the low one's axis: the curve is the radial half-line from the pixel
  // (the point at infinity) outwards.
  EXPECT_GE(top, 63);
  EXPECT_LE(bottom, 65);
  EXPECT_GE(left, 94);
  EXPECT_EQ(pixels_of(high, 0), 0);  // no cross there

  o.out = (dir / "bad").string();
  o.pixels_high = {Eigen::Vector2d(10, 128)};  // one row below the image
  try {
    run_epipolar_command(o);
    FAIL() << "a pixel off the image";
  } catch (const FlagError& e) {
    EXPECT_NE(std::string(e.what()).find("--pixels-high"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(128 x 128 pixels)"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace omni3d::pipelines
