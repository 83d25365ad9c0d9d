#include "omni3d/features/stereo_matching.h"

#include <algorithm>
#include <cmath>

#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <opencv2/core/hal/hal.hpp>
#include <opencv2/features2d.hpp>

#include "omni3d/features/descriptor_distance.h"
#include "omni3d/geometry/essential.h"
#include "omni3d/geometry/triangulation.h"

namespace omni3d {
namespace {

// The nearest and second nearest train feature of one query feature (or the reverse).
struct NearestTwo {
  float first = std::numeric_limits<float>::infinity();
  float second = std::numeric_limits<float>::infinity();
  int index = -1;
  void offer(float d, int j) {
    if (d < first) {
      second = first;
      first = d;
      index = j;
    } else if (d < second) {
      second = d;
    }
  }
  // The ratio test; a single candidate passes (as cv::BFMatcher's knnMatch gives it alone).
  bool passes(double ratio) const { return index >= 0 && first < ratio * second; }
};

// OpenCV's own distance kernels (cv::BFMatcher's), one pair at a time.
float descriptor_distance(const cv::Mat& a, int i, const cv::Mat& b, int j, int norm_type) {
  if (norm_type == cv::NORM_HAMMING) {
    return static_cast<float>(cv::hal::normHamming(a.ptr<uchar>(i), b.ptr<uchar>(j), a.cols));
  }
  return std::sqrt(cv::hal::normL2Sqr_(a.ptr<float>(i), b.ptr<float>(j), a.cols));
}

// Every distance (OpenCV's batched kernel, or whole_byte_distances for SIFT's descriptors).
cv::Mat all_distances(const cv::Mat& query, const cv::Mat& train, int norm_type) {
  if (norm_type == cv::NORM_L2 && whole_byte_descriptors(query) && whole_byte_descriptors(train)) {
    return whole_byte_distances(query, train);
  }
  cv::Mat all;
  cv::batchDistance(query, train, all, norm_type == cv::NORM_HAMMING ? CV_32S : CV_32F,
                    cv::noArray(), norm_type);
  all.convertTo(all, CV_32F);
  return all;
}

// The descriptor types the matchers take: CV_32F with NORM_L2 or CV_8U with NORM_HAMMING, both
// sets of one length; std::invalid_argument naming `who` otherwise.
void check_descriptors(const cv::Mat& query, const cv::Mat& train, int norm_type,
                       const std::string& who) {
  const int depth = norm_type == cv::NORM_HAMMING ? CV_8U : CV_32F;
  if (query.type() != depth || train.type() != depth || query.cols != train.cols ||
      (norm_type != cv::NORM_HAMMING && norm_type != cv::NORM_L2)) {
    throw std::invalid_argument(who +
                                ": descriptors must be CV_32F with NORM_L2 or CV_8U with "
                                "NORM_HAMMING, of one length");
  }
}

}  // namespace

// Every allowed pair's distance is computed once and offered to both directions, so that the
// mutual check costs one pass, and a sparse mask (the epipolar band) only its candidates.
std::vector<std::pair<int, int>> mutual_ratio_matches(const cv::Mat& query, const cv::Mat& train,
                                                      int norm_type, double ratio,
                                                      const cv::Mat& mask) {
  std::vector<std::pair<int, int>> matches;
  if (query.empty() || train.empty()) return matches;
  check_descriptors(query, train, norm_type, "mutual_ratio_matches");
  // Without a mask every distance is needed: computed all at once.
  const cv::Mat all = mask.empty() ? all_distances(query, train, norm_type) : cv::Mat();
  std::vector<NearestTwo> forward(query.rows), backward(train.rows);
  for (int i = 0; i < query.rows; ++i) {
    const uchar* allowed = mask.empty() ? nullptr : mask.ptr<uchar>(i);
    const float* row = mask.empty() ? all.ptr<float>(i) : nullptr;
    for (int j = 0; j < train.rows; ++j) {
      if (allowed && !allowed[j]) continue;
      const float d = row ? row[j] : descriptor_distance(query, i, train, j, norm_type);
      forward[i].offer(d, j);
      backward[j].offer(d, i);
    }
  }
  for (int i = 0; i < query.rows; ++i) {
    const int j = forward[i].index;
    if (forward[i].passes(ratio) && backward[j].passes(ratio) && backward[j].index == i) {
      matches.emplace_back(i, j);
    }
  }
  return matches;
}

std::vector<std::pair<int, int>> mutual_ratio_matches_of(const cv::Mat& query,
                                                         const std::vector<int>& query_subset,
                                                         const cv::Mat& train, int norm_type,
                                                         double ratio) {
  std::vector<std::pair<int, int>> matches;
  if (query.empty() || train.empty() || query_subset.empty()) return matches;
  check_descriptors(query, train, norm_type, "mutual_ratio_matches_of");
  const auto rows_of = [](const cv::Mat& m, const std::vector<int>& rows) {
    cv::Mat out(static_cast<int>(rows.size()), m.cols, m.type());
    for (int r = 0; r < out.rows; ++r) m.row(rows[r]).copyTo(out.row(r));
    return out;
  };
  // Forward: each listed query feature's nearest two among all train features, in the order
  // mutual_ratio_matches offers them (train index ascending).
  const cv::Mat forward_d = all_distances(rows_of(query, query_subset), train, norm_type);
  std::vector<NearestTwo> forward(query_subset.size());
  std::vector<char> picked(train.rows, 0);
  for (int s = 0; s < forward_d.rows; ++s) {
    const float* row = forward_d.ptr<float>(s);
    for (int j = 0; j < train.rows; ++j) forward[s].offer(row[j], j);
    if (forward[s].passes(ratio)) picked[forward[s].index] = 1;
  }
  // Backward: each picked train feature's nearest two among all query features (query index
  // ascending). The distances are those of the forward pass to the bit: |a - b| is symmetric in
  // OpenCV's kernels and exact in the whole-byte product.
  std::vector<int> picked_train, slot(train.rows, -1);
  for (int j = 0; j < train.rows; ++j) {
    if (picked[j]) {
      slot[j] = static_cast<int>(picked_train.size());
      picked_train.push_back(j);
    }
  }
  if (picked_train.empty()) return matches;
  const cv::Mat backward_d = all_distances(rows_of(train, picked_train), query, norm_type);
  std::vector<NearestTwo> backward(picked_train.size());
  for (int b = 0; b < backward_d.rows; ++b) {
    const float* row = backward_d.ptr<float>(b);
    for (int i = 0; i < query.rows; ++i) backward[b].offer(row[i], i);
  }
  for (std::size_t s = 0; s < query_subset.size(); ++s) {
    if (!forward[s].passes(ratio)) continue;
    const int j = forward[s].index;
    const NearestTwo& back = backward[slot[j]];
    if (back.passes(ratio) && back.index == query_subset[s]) {
      matches.emplace_back(query_subset[s], j);
    }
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
  const double max_sin = std::sin(options.max_epipolar_angle_rad);
  for (int i = 0; i < low.size(); ++i) {
    const Eigen::Vector3d normal = (e * low.bearings[i]).normalized();  // N2 of eq 16
    auto* row = mask.ptr<unsigned char>(i);
    for (int j = 0; j < high.size(); ++j) {
      // |sin| of eq 16's angle; asin is monotonic, so compare sines.
      row[j] = std::abs(normal.dot(high.bearings[j])) <= max_sin;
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
