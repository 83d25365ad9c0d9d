#pragma once
// Stereo matches between the low and high images of one frame, constrained by the rig's epipolar
// geometry on the sphere: a pair is a candidate only when eq 16's angle between the high bearing
// and the epipolar plane of the low one (E = [t]x R of the calibrated high_from_low) is small;
// among candidates the nearest descriptor wins, with the ratio test and a mutual check. Each match
// is triangulated (optimal angular triangulation) in the low sensor's frame. Rays with their own
// origins (SensorFeatures::origins, the physical model) are triangulated as two cameras at those
// origins, aligned with their sensors; the epipolar gate still takes the directions as bearings
// from the sensors' origins (off by the rays' distance from F over the point's distance: below
// a milliradian for a camera a few millimetres off F' and points beyond a metre).
//
//   StereoMatches m = match_stereo(frame_low, frame_high, rig.high_from_low, norm, {});
//   for (const StereoMatch& s : m) s.point_in_low ...
#include <vector>

#include <Eigen/Core>

#include "omni3d/features/descriptor_distance.h"
#include "omni3d/features/features.h"
#include "omni3d/model/rigid3.h"

namespace omni3d {

struct StereoMatchOptions {
  double max_epipolar_angle_rad = 3e-3;  // eq 16 gate for candidates (and the triangulation)
  double ratio = 0.8;                    // best / second best descriptor distance
  double min_parallax_rad = 2e-3;        // angle between the two rays at the point
  double max_depth_m = 60.0;             // farther points carry no depth at this baseline
};

struct StereoMatch {
  int low = -1, high = -1;  // feature indices
  Eigen::Vector3d point_in_low = Eigen::Vector3d::Zero();
};
using StereoMatches = std::vector<StereoMatch>;

// match_stereo's candidates: rows low features, columns high ones, 1 where eq 16's angle is at most
// max_angle, else 0; by `kernel`'s instructions (check_distance_kernel), the same from each.
cv::Mat epipolar_candidates(const SensorFeatures& low, const SensorFeatures& high,
                            const Rigid3d& high_from_low, double max_angle,
                            DistanceKernel kernel = best_distance_kernel());

StereoMatches match_stereo(const SensorFeatures& low, const SensorFeatures& high,
                           const Rigid3d& high_from_low, int norm_type,
                           const StereoMatchOptions& options);

// Ratio test and mutual check over a candidate mask (rows: query features, columns: train
// features; non-zero where the pair may match; an empty mask allows every pair): the matches
// (query, train) that are each other's best and pass the ratio test in both directions.
std::vector<std::pair<int, int>> mutual_ratio_matches(const cv::Mat& query, const cv::Mat& train,
                                                      int norm_type, double ratio,
                                                      const cv::Mat& mask = cv::Mat());

// Exactly the matches of mutual_ratio_matches(query, train, norm_type, ratio) whose query feature
// is listed in `query_subset` (indices, ascending), at the cost of the distances from those
// features to every train feature and from the train features that they pick to every query
// feature (the backward ratio test and mutual check still see all of `query`).
std::vector<std::pair<int, int>> mutual_ratio_matches_of(const cv::Mat& query,
                                                         const std::vector<int>& query_subset,
                                                         const cv::Mat& train, int norm_type,
                                                         double ratio);

// For each query feature, its nearest train feature when that passes the ratio test against the
// second nearest (nearest < ratio x second), else -1: cv::BFMatcher's knnMatch(query, train,
// k = 2) (the lower index of a tie); with one train row, it passes. (It was a blocked loop over
// the whole-byte distance kernels, the same verdicts to the bit, for 1.7 % of the facade's SLAM
// CPU: under the 10 % that hand-written vector code must gain, issue 28.)
std::vector<int> ratio_test_nearest(const cv::Mat& query, const cv::Mat& train, int norm_type,
                                    double ratio);

}  // namespace omni3d
