// The image library (image/include/omni3d/image/mirror_circle.h): the mirror's border circle in
// a rendered image, and the gray float image every detector starts from.
#include "omni3d/image/mirror_circle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "../board/synthetic.h"
#include "../board/synthetic_image.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;
constexpr double kRimZs = -0.3;

// One 512 x 512 render of a 9 x 6 board (as tests/board/board_detect_test.cpp's samples).
cv::Mat board_render(const Camera& camera, unsigned seed) {
  const BoardSpec board{9, 6, 0.05};
  std::mt19937 rng(seed);
  for (;;) {
    const Rigid3d pose = testing::random_board_pose(rng, board, -0.15, 0.5, 0.5, 0.8, 0.6);
    std::vector<Eigen::Vector2d> corners;
    if (!testing::project_board(camera, pose, board, &corners)) continue;
    bool visible = true;
    for (const Eigen::Vector3d& p : board.points()) {
      visible = visible && (pose * p).normalized().z() > kRimZs + 0.04;
    }
    if (visible) return testing::render_board_image(camera, board, pose, 512, kRimZs);
  }
}

TEST(MirrorCircle, FindsTheRimOfARenderedImage) {
  Camera camera = Camera::ideal(0.95, 150.0, -150.5, 256.4, 255.2);
  camera.params()[Camera::kK1] = -0.03;
  std::string why;
  const auto circle = find_mirror_circle(board_render(camera, 31), &why);
  ASSERT_TRUE(circle) << why;
  // Radius of the rim: project a direction with Zs = rim_zs.
  Eigen::Vector2d rim;
  ASSERT_TRUE(camera.project(Eigen::Vector3d(std::sqrt(1 - kRimZs * kRimZs), 0, kRimZs), &rim));
  EXPECT_NEAR(circle->centre.x(), camera.u0(), 1.0);
  EXPECT_NEAR(circle->centre.y(), camera.v0(), 1.0);
  EXPECT_NEAR(circle->radius_px, (rim - Eigen::Vector2d(camera.u0(), camera.v0())).norm(), 1.5);
  EXPECT_FALSE(find_mirror_circle(cv::Mat(64, 64, CV_32F, cv::Scalar(0.5)), &why));
  EXPECT_FALSE(why.empty());
}

// to_gray_float as it was written first (a copy of every pixel, std::nth_element): the faster
// version must give the same bits.
cv::Mat reference_gray_float(const cv::Mat& image) {
  cv::Mat gray = image;
  if (image.channels() == 3) cv::cvtColor(image, gray, cv::COLOR_RGB2GRAY);
  const double scale = gray.depth() == CV_8U ? 1 / 255.0 : gray.depth() == CV_16U ? 1 / 65535.0 : 1;
  cv::Mat result;
  gray.convertTo(result, CV_32F, scale);
  std::vector<float> values(result.begin<float>(), result.end<float>());
  const size_t nth = static_cast<size_t>(0.995 * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + nth, values.end());
  if (values[nth] > 1e-6f) result = cv::min(result / values[nth], 1.0);
  return result;
}

bool same_bits(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         std::equal(a.begin<float>(), a.end<float>(), b.begin<float>(),
                    [](float x, float y) { return std::memcmp(&x, &y, sizeof x) == 0; });
}

TEST(GrayFloat, SameBitsAsSortingThePixelsAndItsOwnOutputIsLeftAsItIs) {
  cv::RNG rng(3);
  for (const int type : {CV_8UC1, CV_8UC3, CV_16UC1, CV_32FC1}) {
    for (const double high : {40.0, 255.0, 3000.0}) {
      cv::Mat image(97, 131, type);
      rng.fill(image, cv::RNG::UNIFORM, 0, high);
      image(cv::Rect(0, 0, 20, 3)).setTo(cv::Scalar::all(0));  // some dark and a few bright pixels
      image(cv::Rect(0, 5, 4, 1)).setTo(cv::Scalar::all(high));
      const cv::Mat gray = to_gray_float(image);
      EXPECT_TRUE(same_bits(gray, reference_gray_float(image))) << type << " " << high;
      // The detectors pass their gray images on (find_mirror_circle converts again).
      EXPECT_TRUE(same_bits(to_gray_float(gray), reference_gray_float(gray)))
          << type << " " << high;
      cv::Mat dimmer = gray * 0.5;  // not normalised: scaled again, as before
      EXPECT_TRUE(same_bits(to_gray_float(dimmer), reference_gray_float(dimmer)));
      EXPECT_FALSE(same_bits(to_gray_float(dimmer), dimmer));
    }
  }
  const cv::Mat black(8, 8, CV_8UC1, cv::Scalar(0));
  EXPECT_TRUE(same_bits(to_gray_float(black), reference_gray_float(black)));
  // An 8-bit image's gray image, whatever level its 99.5th percentile is (its value 1 then, or
  // just below 1 for some levels: their gray image is scaled again, as before).
  for (int level = 1; level < 256; ++level) {
    cv::Mat image(40, 50, CV_8UC1);
    rng.fill(image, cv::RNG::UNIFORM, 0, level);
    image(cv::Rect(0, 0, 50, 1)).setTo(cv::Scalar(level));
    const cv::Mat gray = to_gray_float(image);
    EXPECT_TRUE(same_bits(gray, reference_gray_float(image))) << level;
    EXPECT_TRUE(same_bits(to_gray_float(gray), reference_gray_float(gray))) << level;
  }
}

}  // namespace
}  // namespace omni3d
