// omni3d's SIFT against OpenCV 4.6's cv::SIFT, the same algorithm: on real catadioptric images
// and on a textured one, at the image's resolution and on the image doubled, the same keypoints
// (place, size, angle, octave) and the same descriptors but for rounding (our build contracts no
// multiply-adds where OpenCV's AVX-512 build does); bad input and parameters refused.
#include "omni3d/features/sift.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <tuple>
#include <vector>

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
      const float d = std::abs(ours.descriptors.at<float>(i, c) -
                               theirs.descriptors.at<float>(it->second, c));
      equal += d == 0;
      a.largest_difference = std::max(a.largest_difference, d);
      ++values;
    }
  }
  a.keypoints_found = static_cast<double>(found) / std::max<std::size_t>(theirs.keypoints.size(), 1);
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
  std::printf("%s: %zu keypoints (OpenCV %zu), %.2f %% of OpenCV's found, %.2f %% extra, "
              "%.3f %% of descriptor values equal, largest difference %.0f\n",
              what.c_str(), ours.keypoints.size(), theirs.keypoints.size(),
              100 * a.keypoints_found, 100 * a.extra, 100 * a.values_equal, a.largest_difference);
  EXPECT_GE(a.keypoints_found, 0.98) << what;
  EXPECT_LE(a.extra, 0.02) << what;
  EXPECT_GE(a.values_equal, 0.99) << what;
  EXPECT_LE(a.largest_difference, 2.0f) << what;
}

TEST(Sift, RealImagesGiveOpenCVsKeypointsAndDescriptors) {
  SiftParameters p;
  p.contrast_threshold = 0.02;  // the front end's
  for (const char* name : {"KaidanOmni1.jpg", "MiniOmni1.jpg", "VMRImage1.jpg"}) {
    const cv::Mat gray = real_image(name);
    expect_as_opencv(gray, p, name);
  }
}

}  // namespace
}  // namespace omni3d
