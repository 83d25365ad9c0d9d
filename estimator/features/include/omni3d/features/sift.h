#pragma once
// SIFT (Lowe 2004, "Distinctive image features from scale-invariant keypoints", IJCV 60(2)):
// the difference-of-Gaussian scale space, its extrema refined by the quadratic fit of section 4,
// the contrast and edge tests (4.1), the orientation histogram (5) and the 4 x 4 x 8 descriptor
// (6.1). The parameters, the keypoints' fields and the descriptors' scaling (whole numbers 0..255
// stored as floats) are those of OpenCV 4.6's cv::SIFT, against which it is checked
// (tests/features/sift_test.cpp: the same keypoints, the same descriptors but for rounding). It
// takes about three quarters of cv::SIFT's CPU (slam_bench BM_Features/0 vs /5: 97 vs 127 ms for
// both images of a frame), mostly because its descriptor visits only the samples of the rotated
// window and works a vector at a time (docs/slam.md). The reference is cv::SIFT itself
// (FeatureOptions::opencv_sift, `omni3d slam --opencv-sift`). What a user sees (issue 28): the
// facade's SLAM, 61 frames at 1024^2, `omni3d slam SEQ --out D --quiet` beside the same with
// --opencv-sift, 12.4 s against 14.2 s of CPU (user + sys): about 14 % more frames/s on two
// cores, where the run is bound by its CPU.
//
//   SiftFeatures f = detect_sift(gray8, mask, SiftParameters{});
//   f.keypoints[i] (pixel coordinates of gray8), f.descriptors.row(i) (CV_32F, 128 values)
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace omni3d {

struct SiftParameters {
  int max_features = 0;              // the strongest kept, by |D(x^)| (0: all)      [nfeatures]
  int octave_layers = 3;             // s: scales sampled per octave             [nOctaveLayers]
  double contrast_threshold = 0.04;  // |D(x^)| * s below it is dropped     [contrastThreshold]
  double edge_threshold = 10;        // r of the principal-curvature ratio test [edgeThreshold]
  double sigma = 1.6;                // blur of the first scale of each octave
  // true: the first octave at the image's resolution (the image halved by 2 x 2 means, then
  // doubled as cv::SIFT doubles every image); false: on the image doubled (Lowe's and cv::SIFT's
  // choice, 4x the pixels of the first octave, for features finer than a pixel).
  bool first_octave_at_resolution = true;
  std::string invalid_reason() const;
};

struct SiftFeatures {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;  // CV_32F, one row of 128 per keypoint
};

// gray: 8-bit, one channel; mask: empty, or 8-bit of gray's size, non-zero where keypoints may
// be (as cv::Feature2D's mask). std::invalid_argument on other input or parameters.
SiftFeatures detect_sift(const cv::Mat& gray, const cv::Mat& mask, const SiftParameters& p);

}  // namespace omni3d
