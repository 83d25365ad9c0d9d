// Image degradations (degrade.h): off by default, each with a known answer.
#include "omni3d/sim/degrade.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "omni3d/io/image_io.h"
#include "omni3d/io/sequence.h"
#include "omni3d/sim/render.h"
#include "test_scenes.h"

namespace omni3d::sim {
namespace {

namespace fs = std::filesystem;

cv::Mat random_image(int size) {
  cv::Mat image(size, size, CV_32F);
  cv::RNG rng(7);
  rng.fill(image, cv::RNG::UNIFORM, 0.0, 1.0);
  return image;
}

double max_difference(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }

// The PSF's standard deviation along x at (x0, y0): an impulse there, blurred, second moment.
double psf_sigma(const Degradation& d, int size, int x0, int y0) {
  cv::Mat image = cv::Mat::zeros(size, size, CV_32F);
  image.at<float>(y0, x0) = 1.0f;
  apply_optics(d, &image);
  double sum = 0, second = 0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      sum += image.at<float>(y, x);
      second += image.at<float>(y, x) * (x - x0) * (x - x0);
    }
  }
  EXPECT_NEAR(sum, 1.0, 0.02);  // the PSF keeps the energy (a few percent: interpolation)
  return std::sqrt(second / sum);
}

TEST(Degradation, DefaultLeavesTheImageUnchanged) {
  const cv::Mat original = random_image(64);
  cv::Mat image = original.clone();
  const Degradation none;
  EXPECT_EQ(none.invalid_reason(), "");
  apply_optics(none, &image);
  apply_encoding(none, &image);
  EXPECT_EQ(max_difference(image, original), 0.0);
}

TEST(Degradation, GaussianDefocusGrowsFromCentreToEdge) {
  Degradation d;
  d.defocus = {DefocusPsf::kGaussian, 1.0, 2.5};
  // At the centre rho = 0, at (x, centre) with |x - centre| = size / 2 rho = 1.
  EXPECT_NEAR(psf_sigma(d, 101, 50, 50), 1.0, 0.03);
  EXPECT_NEAR(psf_sigma(d, 101, 100 - 12, 50), 1.0 + 1.5 * std::pow(38.0 / 50.5, 2), 0.05);
}

TEST(Degradation, DiscDefocusHasTheDiscsSecondMoment) {
  Degradation d;
  d.defocus = {DefocusPsf::kDisc, 3.0, 3.0};
  // A uniform disc of radius r: variance r^2 / 4 per axis (plus the pixel's 1/12).
  EXPECT_NEAR(psf_sigma(d, 41, 20, 20), std::sqrt(9.0 / 4 + 1.0 / 12), 0.03);
}

TEST(Degradation, VignettingFollowsCos4ToItsEdgeValue) {
  Degradation d;
  d.vignetting = 0.4;
  cv::Mat image(101, 101, CV_32F, cv::Scalar(1.0));
  apply_optics(d, &image);
  EXPECT_NEAR(image.at<float>(50, 50), 1.0, 1e-6);
  // rho = 1 at 50.5 px from the centre: interpolate between columns 100 (rho 0.990) and beyond.
  const double k = 1 / std::sqrt(0.6) - 1, rho = 50 / 50.5;
  EXPECT_NEAR(image.at<float>(50, 100), 1 / std::pow(1 + k * rho * rho, 2), 1e-6);
  EXPECT_NEAR(1 / std::pow(1 + k, 2), 0.6, 1e-12);
  EXPECT_LT(image.at<float>(0, 0), image.at<float>(50, 100));  // darker further out
}

TEST(Degradation, GammaQuantisationAndJpeg) {
  Degradation d;
  d.gamma = 2.0;
  cv::Mat image(8, 8, CV_32F, cv::Scalar(0.25));
  apply_encoding(d, &image);
  EXPECT_NEAR(image.at<float>(3, 3), 0.5, 1e-6);

  d = Degradation();
  d.quantize_bits = 8;
  image = random_image(32);
  apply_encoding(d, &image);
  for (int i = 0; i < 32 * 32; ++i) {
    const double level = image.at<float>(i / 32, i % 32) * 255.0;
    ASSERT_NEAR(level, std::round(level), 1e-4);
  }

  // JPEG: 8-bit values, and a lower quality loses more of a checkerboard's edges.
  cv::Mat board(64, 64, CV_32F);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) board.at<float>(y, x) = ((x / 8 + y / 8) % 2) ? 0.9f : 0.1f;
  }
  cv::GaussianBlur(board, board, cv::Size(0, 0), 0.7);
  double error[2];
  for (int q : {0, 1}) {
    d.jpeg_quality = q == 0 ? 95 : 50;
    cv::Mat jpeg = board.clone();
    apply_encoding(d, &jpeg);
    error[q] = cv::norm(jpeg, board, cv::NORM_L2) / 64;
    const double level = jpeg.at<float>(13, 21) * 255.0;
    EXPECT_NEAR(level, std::round(level), 1e-4);
  }
  EXPECT_GT(error[0], 0.0);
  EXPECT_GT(error[1], 1.5 * error[0]);
}

TEST(Degradation, InvalidValuesAreNamed) {
  Degradation d;
  d.vignetting = 1.0;
  EXPECT_NE(d.invalid_reason().find("vignetting"), std::string::npos);
  d = Degradation();
  d.motion.exposure_s = 0.1;
  d.motion.samples = 1;
  EXPECT_NE(d.invalid_reason().find("samples"), std::string::npos);
  d = Degradation();
  d.chromatic.lateral_px = -0.5;
  EXPECT_NE(d.invalid_reason().find("chromatic"), std::string::npos);
}

// The centroid (x) of a Gaussian spot of sigma 2 px at (x0, y0), after apply_optics.
double spot_centroid_x(const Degradation& d, int size, double x0, int y0) {
  cv::Mat image(size, size, CV_32F);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      image.at<float>(y, x) = static_cast<float>(
          std::exp(-((x - x0) * (x - x0) + (y - y0) * (y - y0)) / (2.0 * 2.0 * 2.0)));
    }
  }
  apply_optics(d, &image);
  double sum = 0, first = 0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      sum += image.at<float>(y, x);
      first += image.at<float>(y, x) * x;
    }
  }
  return first / sum;
}

// Lateral colour: red out by lateral_px * rho, blue in by as much, so the luma's centroid moves
// out by (0.299 (1 + s)^2 - 0.114 (1 - s)^2) / (0.299 (1 + s)^2 + 0.587 + 0.114 (1 - s)^2) times
// the shift, s = the magnification step (a magnified spot's energy grows with its area).
TEST(Degradation, LateralChromaticMovesTheLumaOutwardInProportionToRho) {
  Degradation d;
  d.chromatic.lateral_px = 2.0;
  const int size = 101;
  const double centre = 50.0, half_side = 50.5;
  for (const double offset : {0.0, 20.0, 40.0}) {
    const double rho = offset / half_side, s = d.chromatic.lateral_px / half_side;
    const double shift = d.chromatic.lateral_px * rho;
    const double red = 0.299 * (1 + s) * (1 + s), blue = 0.114 * (1 - s) * (1 - s);
    const double expected = (red - blue) * shift / (red + 0.587 + blue);
    EXPECT_NEAR(spot_centroid_x(d, size, centre + offset, 50) - (centre + offset), expected, 0.01)
        << "offset " << offset;
  }
}

// Axial colour: red and blue blurred by sigma + axial_px, green by sigma; the luma's PSF variance
// is the luma-weighted mean of the three variances.
TEST(Degradation, AxialChromaticBlursRedAndBlueMore) {
  Degradation d;
  d.defocus = {DefocusPsf::kGaussian, 1.0, 1.0};
  d.chromatic.axial_px = 1.0;
  EXPECT_NEAR(psf_sigma(d, 41, 20, 20), std::sqrt(0.587 * 1.0 + 0.413 * 4.0), 0.03);
  d.defocus = Defocus();  // no defocus: green stays sharp, red and blue at sigma 1
  EXPECT_NEAR(psf_sigma(d, 41, 20, 20), std::sqrt(0.413 * 1.0), 0.03);
}

// Motion blur: with 2 samples over a 4 s exposure the middle frame of a 1 fps line is the mean of
// the renders 1 s before and after it, i.e. of frames 0 and 2.
TEST(Degradation, MotionBlurAveragesRendersAlongTheTrajectory) {
  CheckerboardPattern pattern;
  pattern.inner_cols = 5;
  pattern.inner_rows = 4;
  pattern.square = 0.05;
  Scene scene;
  scene.name = "blur";
  scene.objects.push_back(testing::facing_board("board", pattern, 0.5, 0.3, -0.2));
  SensorDesign design;
  design.name = "mono";
  design.sensors.push_back({"low", testing::small_sensor(64), stacked_rig_from_sensor(0.0)});
  TrajectorySpec line;
  line.name = "line";
  line.kind = TrajectorySpec::Kind::kLine;
  line.end = Eigen::Vector2d(0.2, 0);
  line.speed = 0.1;
  RenderOptions options;
  options.samples_per_axis = 2;
  options.bits = ImageBits::kFloat;
  options.progress = false;
  const fs::path base = fs::temp_directory_path() / ("omni3d_degrade_" + std::to_string(getpid()));
  render_sequence(scene, design, line, options, base / "sharp");
  options.degradation.motion = {4.0, 2};
  render_sequence(scene, design, line, options, base / "blurred");
  const std::vector<fs::path> sharp = sequence_images(read_sequence(base / "sharp"), 0);
  const std::vector<fs::path> blurred_frames = sequence_images(read_sequence(base / "blurred"), 0);
  ASSERT_EQ(sharp.size(), 3u);
  ASSERT_EQ(blurred_frames.size(), 3u);
  const cv::Mat f0 = read_image(sharp[0]);
  const cv::Mat f1 = read_image(sharp[1]);
  const cv::Mat f2 = read_image(sharp[2]);
  const cv::Mat blurred = read_image(blurred_frames[1]);
  EXPECT_LT(max_difference(blurred, (f0 + f2) / 2), 1e-6);
  EXPECT_GT(max_difference(blurred, f1), 0.05);  // it did move
  fs::remove_all(base);
}

}  // namespace
}  // namespace omni3d::sim
