#include "omni3d/features/features.h"

#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <tuple>

#include "omni3d/board/mirror_circle.h"

namespace omni3d {

FeatureType feature_type_from_string(const std::string& name) {
  for (FeatureType t : {FeatureType::kSift, FeatureType::kOrb, FeatureType::kAkaze}) {
    if (to_string(t) == name) return t;
  }
  throw std::invalid_argument("unknown feature type '" + name + "' (sift, orb, akaze)");
}

std::string to_string(FeatureType type) {
  switch (type) {
    case FeatureType::kSift:
      return "sift";
    case FeatureType::kOrb:
      return "orb";
    case FeatureType::kAkaze:
      return "akaze";
  }
  return "?";
}

std::string FeatureOptions::invalid_reason() const {
  if (max_features < 8) return "max_features must be >= 8";
  if (!(sift_contrast > 0.0 && sift_contrast < 1.0)) return "sift_contrast must be in (0, 1)";
  return "";
}

FeatureDetector::FeatureDetector(const FeatureOptions& options) : options_(options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) {
    throw std::invalid_argument("FeatureOptions: " + why);
  }
  switch (options.type) {
    case FeatureType::kSift:
      feature2d_ = cv::SIFT::create(options.max_features, 3, options.sift_contrast);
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

SensorFeatures FeatureDetector::detect(const cv::Mat& gray, const cv::Mat& mask,
                                       const UnifiedCamera<double>& camera) const {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  feature2d_->detectAndCompute(gray, mask, keypoints, descriptors);
  if (options_.type == FeatureType::kAkaze &&
      static_cast<int>(keypoints.size()) > options_.max_features) {
    cv::KeyPointsFilter::retainBest(keypoints, options_.max_features);
    feature2d_->compute(gray, keypoints, descriptors);
  }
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
    if (!camera.lift(Eigen::Vector2d(keypoints[i].pt.x, keypoints[i].pt.y), &bearing)) continue;
    f.keypoints.push_back(keypoints[i]);
    f.bearings.push_back(bearing.normalized());
    f.descriptors.push_back(descriptors.row(i));
  }
  return f;
}

cv::Mat to_gray8(const cv::Mat& image) {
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
