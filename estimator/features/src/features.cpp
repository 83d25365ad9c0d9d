#include "omni3d/features/features.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "omni3d/features/sift.h"
#include "omni3d/image/mirror_circle.h"

namespace omni3d {

const EnumNames<FeatureType>& feature_type_names() {
  static const EnumNames<FeatureType> names{
      {FeatureType::kSift, "sift"}, {FeatureType::kOrb, "orb"}, {FeatureType::kAkaze, "akaze"}};
  return names;
}

FeatureType feature_type_from_string(const std::string& name) {
  return feature_type_names().parse(name, "feature type");
}

std::string to_string(FeatureType type) { return feature_type_names().name(type); }

std::string FeatureOptions::invalid_reason() const {
  if (max_features < 8) return "max_features must be >= 8";
  if (!(sift_contrast > 0.0 && sift_contrast < 1.0)) return "sift_contrast must be in (0, 1)";
  if (sift_octave_layers < 1 || sift_octave_layers > 8)
    return "sift_octave_layers must be in [1, 8]";
  return "";
}

FeatureDetector::FeatureDetector(const FeatureOptions& options) : options_(options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) {
    throw std::invalid_argument("FeatureOptions: " + why);
  }
  switch (options.type) {
    case FeatureType::kSift:
      feature2d_ =
          cv::SIFT::create(options.max_features, options.sift_octave_layers, options.sift_contrast);
      break;
    case FeatureType::kOrb:
      feature2d_ = cv::ORB::create(options.max_features);
      break;
    case FeatureType::kAkaze:
      feature2d_ = cv::AKAZE::create();
      break;
  }
}

int FeatureDetector::norm_type() const {
  return options_.type == FeatureType::kSift ? cv::NORM_L2 : cv::NORM_HAMMING;
}

namespace {

// Pixels kept around the mask's bounding box: SIFT's blur and its descriptors near the rim of the
// disc see what they would see in the whole image (beyond the rim the image is dark).
constexpr int kWindowMargin = 16;

// The part of the image that is searched: the mask's bounding box and the margin, clipped to the
// image; the whole image without a mask, an empty rectangle when the mask is empty.
cv::Rect detection_window(const cv::Mat& mask, cv::Size size) {
  const cv::Rect image(cv::Point(0, 0), size);
  if (mask.empty()) return image;
  const cv::Rect box = cv::boundingRect(mask);
  if (box.empty()) return cv::Rect();
  const cv::Point margin(kWindowMargin, kWindowMargin);
  return cv::Rect(box.tl() - margin, box.br() + margin) & image;
}

bool inside_mask(const cv::Mat& mask, const cv::Point2f& pt) {
  if (mask.empty()) return true;
  // Rounded as cv::KeyPointsFilter::runByPixelsMask rounds.
  const int x = static_cast<int>(pt.x + 0.5f), y = static_cast<int>(pt.y + 0.5f);
  return x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<uchar>(y, x) != 0;
}

// SIFT with its first octave at the image's resolution. OpenCV 4.6 doubles every image first
// (bilinear, firstOctave = -1); given the image halved by 2 x 2 averaging, that doubled image is
// the original grid again (half-pixel j / 2 doubles to pixel j), blurred by about what SIFT's
// sigma assumes of a camera image. The keypoints come back at twice their coordinates and size,
// one octave up, so octave 0 is the image's resolution. The mask is halved generously (a half
// pixel counts when any of its four pixels does) and applied exactly by the caller.
void detect_sift_at_resolution(cv::Feature2D& sift, const cv::Mat& gray, const cv::Mat& mask,
                               std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors) {
  const cv::Size half(gray.cols / 2, gray.rows / 2);
  cv::Mat half_gray, half_mask;
  cv::resize(gray, half_gray, half, 0, 0, cv::INTER_AREA);
  if (!mask.empty()) {
    cv::resize(mask, half_mask, half, 0, 0, cv::INTER_AREA);
    half_mask = half_mask > 0;
  }
  sift.detectAndCompute(half_gray, half_mask, *keypoints, *descriptors);
  for (cv::KeyPoint& k : *keypoints) {
    k.pt *= 2.0f;
    k.size *= 2.0f;
    k.octave = (k.octave & ~255) | ((k.octave + 1) & 255);
  }
}

// detect_sift's parameters for the front end's options.
SiftParameters sift_parameters(const FeatureOptions& options) {
  SiftParameters p;
  p.max_features = options.max_features;
  p.octave_layers = options.sift_octave_layers;
  p.contrast_threshold = options.sift_contrast;
  p.first_octave_at_resolution = !options.sift_upsample;
  return p;
}

}  // namespace

SensorFeatures FeatureDetector::detect(const cv::Mat& gray, const cv::Mat& mask,
                                       const UnifiedCamera<double>& camera) const {
  if (!mask.empty() && (mask.size() != gray.size() || mask.type() != CV_8U)) {
    throw std::invalid_argument(
        "FeatureDetector::detect: the mask must be 8-bit, of the image's size");
  }
  // Too small to search (and cv::boundingRect would take a two-column mask for points).
  constexpr int kMinWindow = 16;
  if (std::min(gray.cols, gray.rows) < kMinWindow) return {};
  const cv::Rect window = detection_window(mask, gray.size());
  if (std::min(window.width, window.height) < kMinWindow) return {};
  const cv::Mat image = gray(window), window_mask = mask.empty() ? mask : mask(window);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  if (options_.type == FeatureType::kSift && !options_.opencv_sift) {
    SiftFeatures sift = detect_sift(image, window_mask, sift_parameters(options_));
    keypoints = std::move(sift.keypoints);
    descriptors = sift.descriptors;
  } else if (options_.type == FeatureType::kSift && !options_.sift_upsample) {
    detect_sift_at_resolution(*feature2d_, image, window_mask, &keypoints, &descriptors);
  } else {
    feature2d_->detectAndCompute(image, window_mask, keypoints, descriptors);
  }
  if (options_.type == FeatureType::kAkaze &&
      static_cast<int>(keypoints.size()) > options_.max_features) {
    cv::KeyPointsFilter::retainBest(keypoints, options_.max_features);
    feature2d_->compute(image, keypoints, descriptors);
  }
  for (cv::KeyPoint& k : keypoints) k.pt += cv::Point2f(window.tl());
  // OpenCV's parallel detection may list the same keypoints in another order from run to run:
  // a fixed order keeps everything downstream deterministic.
  std::vector<int> order(keypoints.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const cv::KeyPoint &ka = keypoints[a], &kb = keypoints[b];
    return std::tie(ka.pt.y, ka.pt.x, ka.size, ka.angle, ka.response, ka.octave) <
           std::tie(kb.pt.y, kb.pt.x, kb.size, kb.angle, kb.response, kb.octave);
  });
  SensorFeatures f;
  for (int i : order) {
    Eigen::Vector3d bearing;
    if (!inside_mask(mask, keypoints[i].pt) ||
        !camera.lift(Eigen::Vector2d(keypoints[i].pt.x, keypoints[i].pt.y), &bearing)) {
      continue;
    }
    f.keypoints.push_back(keypoints[i]);
    f.bearings.push_back(bearing.normalized());
    f.descriptors.push_back(descriptors.row(i));
  }
  return f;
}

namespace {

// to_gray_float's scaling straight to 8 bits for a one-channel integer image: the 99.5th
// percentile from a histogram (the level nth_element finds there) and a table from each level to
// its grey, one pass each instead of a float copy and a partial sort.
template <typename Level>
cv::Mat integer_gray8(const cv::Mat& image) {
  constexpr int kLevels = 1 << (8 * sizeof(Level));
  std::vector<std::size_t> histogram(kLevels, 0);
  for (int r = 0; r < image.rows; ++r) {
    const Level* row = image.ptr<Level>(r);
    for (int c = 0; c < image.cols; ++c) ++histogram[row[c]];
  }
  const auto nth = static_cast<std::size_t>(0.995 * static_cast<double>(image.total() - 1));
  int high = 0;
  for (std::size_t below = 0; below + histogram[high] <= nth; ++high) below += histogram[high];
  // As to_gray_float: a (nearly) black image is left unscaled.
  const double full = kLevels - 1, white = high > full * 1e-6 ? high : full;
  std::vector<uchar> grey(kLevels);
  for (int v = 0; v < kLevels; ++v) {
    grey[v] = cv::saturate_cast<uchar>(std::min(v / white, 1.0) * 255.0);
  }
  cv::Mat gray8(image.size(), CV_8U);
  for (int r = 0; r < image.rows; ++r) {
    const Level* row = image.ptr<Level>(r);
    uchar* out = gray8.ptr<uchar>(r);
    for (int c = 0; c < image.cols; ++c) out[c] = grey[row[c]];
  }
  return gray8;
}

}  // namespace

cv::Mat to_gray8(const cv::Mat& image) {
  if (!image.empty() && image.channels() == 1 && image.depth() == CV_16U) {
    return integer_gray8<std::uint16_t>(image);
  }
  if (!image.empty() && image.channels() == 1 && image.depth() == CV_8U) {
    return integer_gray8<std::uint8_t>(image);
  }
  cv::Mat gray8;
  to_gray_float(image).convertTo(gray8, CV_8U, 255.0);
  return gray8;
}

cv::Mat disc_mask(int width, int height, const Eigen::Vector2d& centre, double radius_px) {
  cv::Mat mask(height, width, CV_8U, cv::Scalar(0));
  cv::circle(mask, cv::Point(cvRound(centre.x()), cvRound(centre.y())), cvRound(radius_px),
             cv::Scalar(255), cv::FILLED);
  return mask;
}

}  // namespace omni3d
