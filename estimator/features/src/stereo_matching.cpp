#include "omni3d/features/stereo_matching.h"

#include <algorithm>
#include <cmath>

#include <opencv2/features2d.hpp>

#include "omni3d/geometry/essential.h"
#include "omni3d/geometry/triangulation.h"

namespace omni3d {
namespace {

// best[i] = index of query i's best train feature, or -1 when the ratio test fails.
std::vector<int> best_passing_ratio(const cv::Mat& query, const cv::Mat& train, int norm_type,
                                    double ratio, const cv::Mat& mask) {
  cv::BFMatcher matcher(norm_type);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(query, train, knn, 2, mask, false);
  std::vector<int> best(query.rows, -1);
  for (const std::vector<cv::DMatch>& m : knn) {
    if (m.empty()) continue;
    if (m.size() == 1 || m[0].distance < ratio * m[1].distance) best[m[0].queryIdx] = m[0].trainIdx;
  }
  return best;
}

}  // namespace

std::vector<std::pair<int, int>> mutual_ratio_matches(const cv::Mat& query, const cv::Mat& train,
                                                      int norm_type, double ratio,
                                                      const cv::Mat& mask) {
  std::vector<std::pair<int, int>> matches;
  if (query.empty() || train.empty()) return matches;
  const std::vector<int> forward = best_passing_ratio(query, train, norm_type, ratio, mask);
  const cv::Mat mask_t = mask.empty() ? cv::Mat() : cv::Mat(mask.t());
  const std::vector<int> backward = best_passing_ratio(train, query, norm_type, ratio, mask_t);
  for (int i = 0; i < static_cast<int>(forward.size()); ++i) {
    if (forward[i] >= 0 && backward[forward[i]] == i) matches.emplace_back(i, forward[i]);
  }
  return matches;
}

StereoMatches match_stereo(const SensorFeatures& low, const SensorFeatures& high,
                           const Rigid3d& high_from_low, int norm_type,
                           const StereoMatchOptions& options) {
  StereoMatches out;
  if (low.size() == 0 || high.size() == 0) return out;
  const Eigen::Matrix3d e = essential_from_pose(high_from_low);
  cv::Mat mask(low.size(), high.size(), CV_8U, cv::Scalar(0));
  for (int i = 0; i < low.size(); ++i) {
    const Eigen::Vector3d normal = (e * low.bearings[i]).normalized();  // N2 of eq 16
    auto* row = mask.ptr<unsigned char>(i);
    for (int j = 0; j < high.size(); ++j) {
      // |sin| of eq 16's angle; asin is monotonic, so compare sines.
      row[j] = std::abs(normal.dot(high.bearings[j])) <= std::sin(options.max_epipolar_angle_rad);
    }
  }
  for (const auto& [i, j] :
       mutual_ratio_matches(low.descriptors, high.descriptors, norm_type, options.ratio, mask)) {
    const Triangulation t =
        triangulate_optimal_angular(high_from_low, low.bearings[i], high.bearings[j]);
    if (!t.in_front() || t.point_in_a.norm() > options.max_depth_m) continue;
    const Eigen::Vector3d high_centre_in_low = high_from_low.inverse().translation;
    const Eigen::Vector3d ray_high = t.point_in_a - high_centre_in_low;
    const double parallax =
        std::acos(std::clamp(t.point_in_a.normalized().dot(ray_high.normalized()), -1.0, 1.0));
    if (parallax < options.min_parallax_rad) continue;
    out.push_back({i, j, t.point_in_a});
  }
  return out;
}

}  // namespace omni3d
