// The image library (image/include/omni3d/image/mirror_circle.h): the mirror's border circle in
// a rendered image, and the gray float image every detector starts from.
#include "omni3d/image/mirror_circle.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <tuple>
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
    if (testing::board_above_zs(pose, board, kRimZs + 0.04))
      return testing::render_board_image(camera, board, pose, 512, kRimZs);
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

// find_mirror_circle as it was written first, at full resolution (its own copy of the gray image
// blurred by 1.5 px, two samples per radius on each ray, radii 0.5 px apart, every RANSAC circle's
// inliers built; the same fit_circle): the coarse-to-fine scan at half resolution must find its
// circles as well.
float reference_sample(const cv::Mat& gray, const Eigen::Vector2d& p) {
  const int i = static_cast<int>(std::floor(p.x())), j = static_cast<int>(std::floor(p.y()));
  if (i < 0 || j < 0 || i + 1 >= gray.cols || j + 1 >= gray.rows) return -1.0f;
  const float a = static_cast<float>(p.x() - i), b = static_cast<float>(p.y() - j);
  const float* r0 = gray.ptr<float>(j);
  const float* r1 = gray.ptr<float>(j + 1);
  return (1 - b) * ((1 - a) * r0[i] + a * r0[i + 1]) + b * ((1 - a) * r1[i] + a * r1[i + 1]);
}

// The circle (its fraction of inliers; -1 where there is none).
MirrorCircle reference_circle(const cv::Mat& image) {
  cv::Mat gray = to_gray_float(image);
  cv::GaussianBlur(gray, gray, cv::Size(0, 0), 1.5);
  const Eigen::Vector2d centre((gray.cols - 1) / 2.0, (gray.rows - 1) / 2.0);
  const double r_min = 0.2 * 0.5 * std::min(gray.cols, gray.rows), r_max = centre.norm();
  std::vector<Eigen::Vector2d> edges;
  for (int ray = 0; ray < 360; ++ray) {
    const double angle = 2 * M_PI * ray / 360;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    double best_step = 0.05, best_r = -1;
    for (double r = r_min; r < r_max; r += 0.5) {
      const float a = reference_sample(gray, centre + (r - 1.5) * dir);
      const float b = reference_sample(gray, centre + (r + 1.5) * dir);
      if (a < 0 || b < 0) break;
      if (a - b > best_step) std::tie(best_step, best_r) = std::make_pair(a - b, r);
    }
    if (best_r > 0) edges.push_back(centre + best_r * dir);
  }
  MirrorCircle circle{Eigen::Vector2d::Zero(), 0, -1};
  if (edges.size() < 90) return circle;
  std::mt19937 rng(1);
  std::uniform_int_distribution<size_t> pick(0, edges.size() - 1);
  std::vector<Eigen::Vector2d> best;
  for (int iteration = 0; iteration < 300; ++iteration) {
    Eigen::Vector2d c;
    double radius;
    if (!fit_circle({edges[pick(rng)], edges[pick(rng)], edges[pick(rng)]}, &c, &radius)) {
      continue;
    }
    std::vector<Eigen::Vector2d> inliers;
    for (const Eigen::Vector2d& p : edges) {
      if (std::abs((p - c).norm() - radius) < 1.5) inliers.push_back(p);
    }
    if (inliers.size() > best.size()) best = inliers;
  }
  if (!fit_circle(best, &circle.centre, &circle.radius_px)) return circle;
  circle.inlier_fraction = static_cast<double>(best.size()) / 360;
  return circle;
}

// A render of a 9 x 6 board through `camera` with its rim at rim_zs (size x size pixels).
cv::Mat optic_render(const Camera& camera, double rim_zs, int size, unsigned seed) {
  const BoardSpec board{9, 6, 0.04};
  std::mt19937 rng(seed);
  for (;;) {
    const Rigid3d pose = testing::random_board_pose(rng, board, -0.15, 0.5, 0.5, 0.8, 0.6);
    bool visible = true;
    for (const Eigen::Vector3d& p : board.points()) {
      visible = visible && (pose * p).normalized().z() > rim_zs + 0.05;
    }
    if (visible) return testing::render_board_image(camera, board, pose, size, rim_zs);
  }
}

TEST(MirrorCircle, FindsTheRimsOfMirrorsAndCamerasUnlikeOursAsWellAsAtFullResolution) {
  // xi, gamma, the principal point's offset from the image centre, k1, the rim's Zs, the size:
  // the paper's sensor; a shallower mirror whose rim leaves the image (its circle on 55 % of the
  // rays); a parabolic one; a displaced camera; a rim at the horizon; odd sizes.
  struct Optic {
    double xi, gamma, du, dv, k1, rim_zs;
    int size;
  };
  const Optic optics[] = {
      {0.9612, 347.6, 0, 0, -0.02, -0.3, 1024}, {0.8, 140, 3.3, 2.1, 0, -0.3, 512},
      {1.0, 120, -4.6, 1.7, 0.02, -0.5, 511},   {0.7, 225, 7.25, -5.5, 0, -0.1, 767},
      {0.85, 200, 1.1, 0.6, 0, 0.0, 640},       {0.95, 248, 10.3, -8.7, -0.02, -0.35, 769}};
  double error = 0, reference_error = 0;  // sums of the centre's and the radius' errors, px
  int images = 0, both = 0;               // both: images where the reference finds the circle
  for (const Optic& o : optics) {
    const double c = (o.size - 1) / 2.0;
    Camera camera = Camera::ideal(o.xi, o.gamma, -o.gamma, c + o.du, c + o.dv);
    camera.params()[Camera::kK1] = o.k1;
    Eigen::Vector2d rim(0, 0);
    ASSERT_TRUE(
        camera.project(Eigen::Vector3d(std::sqrt(1 - o.rim_zs * o.rim_zs), 0, o.rim_zs), &rim));
    const Eigen::Vector2d truth(camera.u0(), camera.v0());
    const double truth_radius = (rim - truth).norm();
    const cv::Mat clean = optic_render(camera, o.rim_zs, o.size, 11 + images);
    cv::Mat degraded8;  // blurred, vignetted, noisy, 8 bits
    testing::degrade(clean, 1.0, 0.01, images).convertTo(degraded8, CV_8U, 255.0);
    for (const cv::Mat& image : {clean, degraded8}) {
      std::string why;
      const auto circle = find_mirror_circle(image, &why);
      ASSERT_TRUE(circle) << o.gamma << ": " << why;
      EXPECT_LT((circle->centre - truth).norm(), 0.1) << o.gamma;
      EXPECT_LT(std::abs(circle->radius_px - truth_radius), 0.2) << o.gamma;
      EXPECT_GE(circle->inlier_fraction, 0.5);
      ++images;
      // The full-resolution scan misses the shallow mirror's degraded rim (on 49.7 % of the rays).
      const MirrorCircle reference = reference_circle(image);
      if (reference.inlier_fraction < 0.5) continue;
      error += (circle->centre - truth).norm() + std::abs(circle->radius_px - truth_radius);
      reference_error +=
          (reference.centre - truth).norm() + std::abs(reference.radius_px - truth_radius);
      ++both;
    }
  }
  // As accurate as the full-resolution scan (0.069 against 0.072 px on its 11 images, the centre's
  // error and the radius' together, in the mean).
  EXPECT_GE(both, 10);
  EXPECT_LT(error / both, reference_error / both + 0.01)
      << error / both << " " << reference_error / both;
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
  if (!(values[nth] > 1e-6f)) return result;
  // convertTo then cv::min (not cv::min(result / values[nth], 1.0): a MatExpr divided by 1 adds 0,
  // turning -0 into +0, where convertTo copies).
  cv::Mat scaled;
  result.convertTo(scaled, CV_32F, 1.0 / values[nth]);
  cv::min(scaled, 1.0, scaled);
  return scaled;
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

// Images large enough for nth_value_float's bracket (a sample of the pixels, then one pass):
// the same bits as sorting the pixels, where the percentile lies among many equal pixels, on a
// render's two levels with noise, on odd sizes, where the sample misleads the bracket (its
// pixels dark, the rest light: the counting pass then gives the value), and with sparks above 1
// (0.2 % of the pixels at 1.5, above the percentile, alone in groups of dark pixels: the bracket's
// pass, which skips groups of pixels all below the bracket, must still see them and clip them).
TEST(GrayFloat, SameBitsAsSortingThePixelsOnLargeImages) {
  cv::RNG rng(5);
  for (const cv::Size size : {cv::Size(803, 601), cv::Size(1024, 768)}) {
    cv::Mat noise(size, CV_32FC1);
    rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.2);
    cv::Mat levels(size, CV_32FC1, cv::Scalar(0.1));  // a render: dark and light squares, noise
    levels(cv::Rect(0, 0, size.width / 3, size.height)).setTo(cv::Scalar(0.8));
    cv::Mat jitter(size, CV_32FC1);
    rng.fill(jitter, cv::RNG::NORMAL, 0.0, 0.01);
    levels += jitter;
    cv::Mat ties = noise * 0.5;  // 3 % of the pixels at exactly 1, above the rest
    ties(cv::Rect(0, 0, size.width, size.height * 3 / 100)).setTo(cv::Scalar(1.0));
    cv::Mat misled(size, CV_32FC1, cv::Scalar(0.7));
    for (int v = 4; v < size.height; v += 8) {
      for (int u = 4; u < size.width; u += 8) misled.at<float>(v, u) = 0.0f;
    }
    cv::Mat sparks = levels.clone();
    for (int k = 0; k < static_cast<int>(size.area() / 500); ++k) {
      sparks.at<float>(rng.uniform(0, size.height), rng.uniform(0, size.width)) = 1.5f;
    }
    cv::Mat bytes(size, CV_8UC1);
    rng.fill(bytes, cv::RNG::UNIFORM, 0, 200);
    // 8-bit images for sampled_level_below: the same scenes, and one whose sample misleads it (a
    // fifth of the sampled pixels at 255, 0.3 % of the image: the level found from the sample is
    // above the percentile's, the full histogram then gives it).
    std::vector<cv::Mat> images = {noise, levels, ties, misled, sparks, bytes};
    for (const cv::Mat& scene : {noise, levels, ties}) {
      cv::Mat scene8;
      scene.convertTo(scene8, CV_8U, 230.0);
      images.push_back(scene8);
    }
    cv::Mat misled8(size, CV_8UC1, cv::Scalar(100));
    for (int v = 4; v < size.height; v += 8) {
      for (int u = 4; u < size.width; u += 8) {
        if ((u / 8 + v / 8) % 5 == 0) misled8.at<uint8_t>(v, u) = 255;
      }
    }
    images.push_back(misled8);
    // Light squares that saturate (a real camera's: tests/data/realdata Fisheye1_): groups of
    // sixteen pixels all at 255 beside groups with some at 255, the percentile at 255 (its image
    // unscaled) or, with fewer of them, below it (scaled).
    for (const int saturated_rows : {size.height / 2, size.height / 400}) {
      cv::Mat saturated8 = bytes.clone();
      saturated8(cv::Rect(0, 0, size.width, saturated_rows)).setTo(cv::Scalar(255));
      for (int k = 0; k < static_cast<int>(size.area() / 300); ++k) {
        saturated8.at<uint8_t>(rng.uniform(0, size.height), rng.uniform(0, size.width)) = 255;
      }
      images.push_back(saturated8);
    }
    // Exactly as many pixels at 255 as put rank nth there, most of them in groups all at 255: one
    // fewer and the percentile is below 255.
    const size_t at_255 = size.area() - static_cast<size_t>(0.995 * (size.area() - 1));
    cv::Mat boundary8 = bytes.clone();
    for (size_t k = 0; k < at_255; ++k) {
      const int u = static_cast<int>(k < at_255 - 13 ? k % 512 : 600 + 7 * k % 200);
      const int v = static_cast<int>(k < at_255 - 13 ? 10 + k / 512 : 500);
      boundary8.at<uint8_t>(v, u) = 255;
    }
    images.push_back(boundary8);
    // As many (or one fewer) at 255, every one where the sample looks: the sample puts the
    // percentile at 255, the count of the pixels below 255 decides.
    for (const size_t count : {at_255, at_255 - 1}) {
      cv::Mat sampled8 = bytes.clone();
      for (size_t k = 0; k < count; ++k) {
        const int per_row = (size.width - 4 + 7) / 8;
        sampled8.at<uint8_t>(4 + 8 * static_cast<int>(k / per_row),
                             4 + 8 * static_cast<int>(k % per_row)) = 255;
      }
      images.push_back(sampled8);
    }
    // ... or every one where it does not look: the sample's level is then the one below 255, and
    // it has exactly rank nth - 1 at its top.
    cv::Mat hidden8 = bytes.clone();
    for (size_t k = 0, v = 0; k < at_255; ++v) {
      if (v % 8 == 4) continue;
      for (int u = 0; u < size.width && k < at_255; ++u, ++k) {
        hidden8.at<uint8_t>(static_cast<int>(v), u) = 255;
      }
    }
    images.push_back(hidden8);
    for (const cv::Mat& image : images) {
      EXPECT_TRUE(same_bits(to_gray_float(image), reference_gray_float(image))) << size;
    }
  }
}

// The 8-bit copy the detector makes of its gray image (board_views::to_8bit).
cv::Mat reference_8bit(const cv::Mat& gray) {
  cv::Mat out;
  gray.convertTo(out, CV_8U, 255.0);
  return out;
}

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

// to_gray_float's one pass (convertTo to float, by 1 / the percentile, cv::min and the 8-bit
// copy fused): the float image and its 8 bits the same as sorting the pixels, convertTo and
// cv::min give, on every input depth, widths with and without a tail past the SIMD loop, a
// percentile of exactly 1 with pixels above it (convertTo's copy), every 8-bit level, and values
// at the 8-bit rounding's halves, negative, -0, infinite or above 1.
TEST(GrayFloat, OnePassGivesTheBitsOfConvertToAndMin) {
  cv::RNG rng(7);
  const auto check = [](const cv::Mat& image, const std::string& what) {
    cv::Mat gray8;
    const cv::Mat gray = to_gray_float(image, &gray8);
    const cv::Mat reference = reference_gray_float(image);
    EXPECT_TRUE(same_bits(gray, reference)) << what;
    EXPECT_TRUE(same_bits(to_gray_float(image), reference)) << what;
    EXPECT_TRUE(same_bytes(gray8, reference_8bit(reference))) << what;
  };
  for (const int width : {1, 7, 8, 131, 1029}) {
    for (const int type : {CV_8UC1, CV_8UC3, CV_16UC1, CV_32FC1}) {
      for (const double high : {40.0, 255.0, 3000.0}) {
        cv::Mat image(13, width, type);
        rng.fill(image, cv::RNG::UNIFORM, 0, high);
        check(image,
              std::to_string(width) + " " + std::to_string(type) + " " + std::to_string(high));
      }
    }
  }
  for (int level = 1; level < 256; ++level) {
    cv::Mat image(9, 37, CV_8UC1);
    rng.fill(image, cv::RNG::UNIFORM, 0, level + 1);
    check(image, "level " + std::to_string(level));
  }
  // Floats at and next to each 8-bit level's half, then scaled by a percentile of 1 (a copy) or of
  // 0.9, with a few negative, -0, infinite and > 1 pixels.
  for (const float percentile : {1.0f, 0.9f}) {
    std::vector<float> values;
    for (int k = 0; k < 255; ++k) {  // (255.5 / 255 would be above the percentile)
      const float half = (static_cast<float>(k) + 0.5f) / 255.0f * percentile;
      values.insert(values.end(), {std::nextafter(half, 0.0f), half, std::nextafter(half, 2.0f)});
    }
    values.insert(values.end(), {-0.0f, -0.3f, -std::numeric_limits<float>::infinity(),
                                 std::numeric_limits<float>::infinity(), 1.7f, 1e30f});
    // Four pixels above the percentile (of about 796: the 99.5th's rank has five above it).
    values.insert(values.end(), 15, percentile);
    values.push_back(2.0f);
    // -0 in every lane of the SIMD loop's first eight pixels, shifted or not, and in its tail.
    values.insert(values.begin(), 9, -0.0f);
    values.push_back(-0.0f);
    cv::Mat image(1, static_cast<int>(values.size()), CV_32FC1, values.data());
    check(image.clone(), "halves " + std::to_string(percentile));
    check(image.colRange(1, image.cols).clone(), "halves, shifted");
    EXPECT_NEAR(to_gray_float(image).at<float>(0, 780), 1.0f, 1e-6f);  // scaled by `percentile`
  }
  // An 8-bit image whose percentile is 255 (its scaled image OpenCV's conversion alone): its 8 bits
  // the same, a copy of a one-channel input, not the input itself.
  cv::Mat saturated(31, 45, CV_8UC1);
  rng.fill(saturated, cv::RNG::UNIFORM, 0, 256);
  saturated(cv::Rect(0, 0, 45, 3)).setTo(cv::Scalar(255));
  for (const cv::Mat& input : {saturated, cv::Mat(saturated.t())}) {
    check(input, "saturated");
    cv::Mat bits;
    to_gray_float(input, &bits);
    EXPECT_NE(bits.data, input.data);
  }
  cv::Mat colour;
  cv::merge(std::vector<cv::Mat>{saturated, saturated, saturated}, colour);
  check(colour, "saturated, three channels");
  // A NaN: the image as before (convertTo, cv::min), its 8 bits from it.
  cv::Mat image(5, 40, CV_32FC1);
  rng.fill(image, cv::RNG::UNIFORM, 0.0, 2.0);
  image.at<float>(2, 3) = std::numeric_limits<float>::quiet_NaN();
  cv::Mat gray8;
  const cv::Mat gray = to_gray_float(image, &gray8);
  EXPECT_TRUE(same_bytes(gray8, reference_8bit(gray)));
}

}  // namespace
}  // namespace omni3d
