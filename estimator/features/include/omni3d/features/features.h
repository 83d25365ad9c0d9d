#pragma once
// Features of one image of a catadioptric sensor, inside the mirror disc, each lifted onto the
// equivalence sphere (eq 6). SIFT (Lowe 2004, the paper's choice) by default; ORB and AKAZE are
// faster options.
//
//   FeatureDetector detector(FeatureOptions{});
//   SensorFeatures f = detector.detect(gray8, mask, calibrated_low_camera);
//   f.bearings[i] is the unit bearing of f.keypoints[i], f.descriptors.row(i) its descriptor
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "omni3d/io/enum_names.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d {

enum class FeatureType { kSift, kOrb, kAkaze };
const EnumNames<FeatureType>& feature_type_names();  // "sift", "orb", "akaze"
// std::invalid_argument for a name not in the table.
FeatureType feature_type_from_string(const std::string& name);
std::string to_string(FeatureType type);

struct FeatureOptions {
  FeatureType type = FeatureType::kSift;
  int max_features = 2000;      // strongest kept (SIFT nfeatures, ORB nfeatures)
  double sift_contrast = 0.02;  // SIFT contrastThreshold (renders are low in contrast)
  // SIFT's first octave on the image doubled (OpenCV 4.6's only choice, firstOctave = -1, Lowe's
  // default) instead of at the image's own resolution: 4x the pixels of the first octave, about
  // 3x the detection time, for features finer than a pixel.
  bool sift_upsample = false;
  int sift_octave_layers = 3;  // SIFT nOctaveLayers (Lowe's 3): scales sampled per octave
  // SIFT by OpenCV's cv::SIFT instead of omni3d's detect_sift (sift.h): the same keypoints and
  // descriptors (tests/features/sift_test.cpp), ours in about three quarters of its CPU time
  // (slam_bench BM_Features/0 vs /5); kept for comparison.
  bool opencv_sift = false;
  std::string invalid_reason() const;
};

struct SensorFeatures {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;                    // one row per keypoint
  std::vector<Eigen::Vector3d> bearings;  // unit, in the sensor frame
  // Each ray's own origin in the sensor frame (a non-central model's, on the mirror: the SLAM
  // with the physical model, slam/stereo_slam.h), bearings[i] its direction; empty: every ray
  // leaves the sensor frame's origin (the unified model, central).
  std::vector<Eigen::Vector3d> origins;
  int size() const { return static_cast<int>(keypoints.size()); }
};

// The origin of feature i's ray (zero for a central model).
inline Eigen::Vector3d ray_origin(const SensorFeatures& f, int i) {
  return f.origins.empty() ? Eigen::Vector3d::Zero() : f.origins[i];
}

// Both images of one stereo frame.
struct FrameFeatures {
  SensorFeatures low, high;
};

class FeatureDetector {
 public:
  explicit FeatureDetector(const FeatureOptions& options);
  // gray: 8-bit, one channel. mask: 8-bit, non-zero where features may be (the mirror disc),
  // or empty. Keypoints whose pixel does not lift through `camera` are dropped. Only the mask's
  // bounding box (and a margin) is searched.
  SensorFeatures detect(const cv::Mat& gray, const cv::Mat& mask,
                        const UnifiedCamera<double>& camera) const;
  // Euclidean (SIFT) or Hamming (ORB, AKAZE) descriptors.
  int norm_type() const;
  const FeatureOptions& options() const { return options_; }

 private:
  FeatureOptions options_;
  cv::Ptr<cv::Feature2D> feature2d_;
};

// Any image read_image() returns -> 8-bit grey, scaled by its 99.5th percentile (so linear
// renders and 8-bit captures look alike to the detector).
cv::Mat to_gray8(const cv::Mat& image);

// 255 inside the disc (centre, radius_px), 0 elsewhere.
cv::Mat disc_mask(int width, int height, const Eigen::Vector2d& centre, double radius_px);

}  // namespace omni3d
