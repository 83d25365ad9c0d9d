// omni3d's SIFT against OpenCV 4.6's cv::SIFT, the same algorithm: on real catadioptric images,
// at the image's resolution and on the image doubled, and through the front end in a mirror disc,
// the same keypoints (place, size, angle, octave) and the same descriptors but for rounding (our
// build contracts no multiply-adds where OpenCV's AVX-512 build does); the same bytes run after
// run; blank and tiny images give nothing; bad input and parameters refused.
#include "omni3d/features/sift.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "omni3d/features/features.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;

cv::Mat real_image(const std::string& name) {
  const fs::path file = fs::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata/ocamcalib" / name;
  cv::Mat gray = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  if (gray.empty()) throw std::runtime_error("cannot read " + file.string());
  return gray;
}

// cv::SIFT as features.cpp used it: at the image's resolution, the image halved and the
// keypoints placed back on it; or on the image (which OpenCV doubles).
cv::Ptr<cv::SIFT> opencv_sift(const SiftParameters& p) {
  return cv::SIFT::create(p.max_features, p.octave_layers, p.contrast_threshold, p.edge_threshold,
                          p.sigma);
}

SiftFeatures opencv_features(const cv::Mat& gray, const SiftParameters& p) {
  SiftFeatures f;
  if (!p.first_octave_at_resolution) {
    opencv_sift(p)->detectAndCompute(gray, cv::noArray(), f.keypoints, f.descriptors);
    return f;
  }
  cv::Mat half;
  cv::resize(gray, half, cv::Size(gray.cols / 2, gray.rows / 2), 0, 0, cv::INTER_AREA);
  opencv_sift(p)->detectAndCompute(half, cv::noArray(), f.keypoints, f.descriptors);
  for (cv::KeyPoint& k : f.keypoints) {
    k.pt *= 2.0f;
    k.size *= 2.0f;
    k.octave = (k.octave & ~255) | ((k.octave + 1) & 255);
  }
  return f;
}

struct Agreement {
  double keypoints_found = 0;    // of OpenCV's, the fraction we give too (same place etc.)
  double extra = 0;              // of ours, the fraction OpenCV does not give
  double values_equal = 0;       // of the matched descriptors' values, the fraction equal
  float largest_difference = 0;  // of those values
};

Agreement agreement(const SiftFeatures& ours, const SiftFeatures& theirs) {
  using Key = std::tuple<int, int, int>;  // place and angle rounded finely
  const auto key = [](const cv::KeyPoint& k) {
    return Key(cvRound(k.pt.x * 100), cvRound(k.pt.y * 100), cvRound(k.angle * 10));
  };
  std::multimap<Key, int> index;
  for (int i = 0; i < static_cast<int>(theirs.keypoints.size()); ++i) {
    index.emplace(key(theirs.keypoints[i]), i);
  }
  Agreement a;
  int found = 0, equal = 0, values = 0;
  for (int i = 0; i < static_cast<int>(ours.keypoints.size()); ++i) {
    const cv::KeyPoint& k = ours.keypoints[i];
    const auto it = index.find(key(k));
    if (it == index.end()) continue;
    const cv::KeyPoint& t = theirs.keypoints[it->second];
    if (std::abs(k.size - t.size) > 1e-3f * t.size || k.octave != t.octave) continue;
    ++found;
    for (int c = 0; c < 128; ++c) {
      const float d =
          std::abs(ours.descriptors.at<float>(i, c) - theirs.descriptors.at<float>(it->second, c));
      equal += d == 0;
      a.largest_difference = std::max(a.largest_difference, d);
      ++values;
    }
  }
  a.keypoints_found =
      static_cast<double>(found) / std::max<std::size_t>(theirs.keypoints.size(), 1);
  a.extra = 1.0 - static_cast<double>(found) / std::max<std::size_t>(ours.keypoints.size(), 1);
  a.values_equal = static_cast<double>(equal) / std::max(values, 1);
  return a;
}

void expect_as_opencv(const cv::Mat& gray, const SiftParameters& p, const std::string& what) {
  const SiftFeatures ours = detect_sift(gray, cv::Mat(), p);
  const SiftFeatures theirs = opencv_features(gray, p);
  ASSERT_GT(theirs.keypoints.size(), 100u) << what;
  ASSERT_EQ(ours.descriptors.rows, static_cast<int>(ours.keypoints.size()));
  const Agreement a = agreement(ours, theirs);
  std::printf(
      "%s: %zu keypoints (OpenCV %zu), %.2f %% of OpenCV's found, %.2f %% extra, "
      "%.3f %% of descriptor values equal, largest difference %.0f\n",
      what.c_str(), ours.keypoints.size(), theirs.keypoints.size(), 100 * a.keypoints_found,
      100 * a.extra, 100 * a.values_equal, a.largest_difference);
  EXPECT_GE(a.keypoints_found, 0.98) << what;
  EXPECT_LE(a.extra, 0.02) << what;
  EXPECT_GE(a.values_equal, 0.99) << what;
  EXPECT_LE(a.largest_difference, 2.0f) << what;
}

TEST(Sift, RealImagesGiveOpenCVsKeypointsAndDescriptors) {
  SiftParameters p;
  p.contrast_threshold = 0.02;  // the front end's
  for (const char* name : {"KaidanOmni1.jpg", "MiniOmni1.jpg", "VMRImage1.jpg"}) {
    expect_as_opencv(real_image(name), p, name);
  }
}

TEST(Sift, OnTheImageDoubledAndWithOpenCVsDefaultsTooGivesOpenCVsFeatures) {
  SiftParameters p;  // OpenCV's defaults: contrast 0.04, no limit
  expect_as_opencv(real_image("MiniOmni2.jpg"), p, "MiniOmni2.jpg at resolution");
  p.first_octave_at_resolution = false;
  p.max_features = 300;
  expect_as_opencv(real_image("MiniOmni2.jpg"), p, "MiniOmni2.jpg doubled, 300 kept");
}

TEST(Sift, RunsGiveTheSameBytes) {
  const cv::Mat gray = real_image("KaidanOmni2.jpg");
  const SiftFeatures a = detect_sift(gray, cv::Mat(), SiftParameters{});
  const SiftFeatures b = detect_sift(gray, cv::Mat(), SiftParameters{});
  ASSERT_EQ(a.keypoints.size(), b.keypoints.size());
  for (std::size_t i = 0; i < a.keypoints.size(); ++i) {
    EXPECT_EQ(a.keypoints[i].pt, b.keypoints[i].pt);
    EXPECT_EQ(a.keypoints[i].angle, b.keypoints[i].angle);
  }
  EXPECT_EQ(cv::norm(a.descriptors, b.descriptors, cv::NORM_INF), 0.0);
}

TEST(Sift, BlankTinyAndMaskedOutImagesGiveNothing) {
  EXPECT_TRUE(
      detect_sift(cv::Mat(256, 256, CV_8U, cv::Scalar(90)), cv::Mat(), {}).keypoints.empty());
  for (int side : {0, 1, 3, 7, 12}) {
    const SiftFeatures f = detect_sift(cv::Mat(side, side, CV_8U, cv::Scalar(5)), cv::Mat(), {});
    EXPECT_TRUE(f.keypoints.empty()) << side;
    EXPECT_EQ(f.descriptors.rows, 0) << side;
  }
  const cv::Mat gray = real_image("VMRImage2.jpg");
  const cv::Mat nothing(gray.size(), CV_8U, cv::Scalar(0));
  EXPECT_TRUE(detect_sift(gray, nothing, {}).keypoints.empty());
}

TEST(Sift, BadInputAndParametersAreRefused) {
  const cv::Mat gray(64, 64, CV_8U, cv::Scalar(0));
  EXPECT_THROW(detect_sift(cv::Mat(64, 64, CV_8UC3), cv::Mat(), {}), std::invalid_argument);
  EXPECT_THROW(detect_sift(cv::Mat(64, 64, CV_32F), cv::Mat(), {}), std::invalid_argument);
  EXPECT_THROW(detect_sift(gray, cv::Mat(32, 32, CV_8U), {}), std::invalid_argument);
  EXPECT_THROW(detect_sift(gray, cv::Mat(64, 64, CV_16U), {}), std::invalid_argument);
  for (const auto& change : std::vector<void (*)(SiftParameters&)>{
           [](SiftParameters& p) { p.octave_layers = 0; },
           [](SiftParameters& p) { p.max_features = -1; },
           [](SiftParameters& p) { p.contrast_threshold = -0.1; },
           [](SiftParameters& p) { p.edge_threshold = 0; },
           [](SiftParameters& p) { p.sigma = 0; }}) {
    SiftParameters p;
    change(p);
    EXPECT_FALSE(p.invalid_reason().empty());
    EXPECT_THROW(detect_sift(gray, cv::Mat(), p), std::invalid_argument);
  }
}

// The front end (features.h) with either SIFT, in a mirror disc: the same keypoints, placed
// alike, and descriptors equal but for rounding.
TEST(Sift, TheFrontEndGivesTheSameFeaturesWithEitherSift) {
  const char* file = std::getenv("OMNI3D_SIFT_IMAGE");  // another image to compare on
  const cv::Mat gray = file ? cv::imread(file, cv::IMREAD_GRAYSCALE) : real_image("VMRImage3.jpg");
  ASSERT_FALSE(gray.empty());
  const cv::Mat mask = disc_mask(gray.cols, gray.rows, {gray.cols * 0.5, gray.rows * 0.5},
                                 std::min(gray.cols, gray.rows) * 0.45);
  const UnifiedCamera<double> camera = UnifiedCamera<double>::ideal(
      0.96, gray.cols * 0.4, -gray.cols * 0.4, (gray.cols - 1) * 0.5, (gray.rows - 1) * 0.5);
  FeatureOptions options;
  const SensorFeatures ours = FeatureDetector(options).detect(gray, mask, camera);
  options.opencv_sift = true;
  const SensorFeatures theirs = FeatureDetector(options).detect(gray, mask, camera);
  const Agreement a = agreement(SiftFeatures{ours.keypoints, ours.descriptors},
                                SiftFeatures{theirs.keypoints, theirs.descriptors});
  std::printf(
      "front end: %d keypoints (OpenCV %d), %.2f %% of OpenCV's found, %.2f %% extra, "
      "%.3f %% of descriptor values equal, largest difference %.0f\n",
      ours.size(), theirs.size(), 100 * a.keypoints_found, 100 * a.extra, 100 * a.values_equal,
      a.largest_difference);
  ASSERT_GT(theirs.size(), 100);
  EXPECT_GE(a.keypoints_found, 0.98);
  EXPECT_LE(a.extra, 0.02);
  EXPECT_GE(a.values_equal, 0.99);
  EXPECT_LE(a.largest_difference, 2.0f);
}

}  // namespace
}  // namespace omni3d
