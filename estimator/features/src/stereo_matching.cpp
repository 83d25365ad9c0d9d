#include "omni3d/features/stereo_matching.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <opencv2/core/hal/hal.hpp>
#include <opencv2/features2d.hpp>

#include "omni3d/features/descriptor_distance.h"
#include "omni3d/geometry/essential.h"
#include "omni3d/geometry/triangulation.h"

#include "distance_kernels.h"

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

// The NearestTwo of each of many features at once, one array per field so that offering a row of
// distances (one to each feature) vectorises; the same result as NearestTwo::offer one by one.
struct ManyNearestTwo {
  std::vector<float> first, second;
  std::vector<int> index;
  explicit ManyNearestTwo(int n)
      : first(n, std::numeric_limits<float>::infinity()),
        second(n, std::numeric_limits<float>::infinity()),
        index(n, -1) {}
  // d[k] offered to feature k (k < size) as the distance of candidate `i`.
  void offer_to_each(const float* d, int i) {
    const int n = static_cast<int>(first.size());
    float* __restrict f = first.data();
    float* __restrict s = second.data();
    int* __restrict x = index.data();
    for (int k = 0; k < n; ++k) {
      // Written so that GCC's if-conversion takes it (a mask of all ones or none, a minimum).
      const float v = d[k], fk = f[k], sk = s[k];
      const int xk = x[k];
      const int nearer = -static_cast<int>(v < fk);
      const float nearer_of_v_and_second = v < sk ? v : sk;
      s[k] = nearer ? fk : nearer_of_v_and_second;
      f[k] = nearer ? v : fk;
      x[k] = (i & nearer) | (xk & ~nearer);
    }
  }
  NearestTwo of(int k) const { return {first[k], second[k], index[k]}; }
};

// The NearestTwo of d[0], ..., d[n - 1] offered in order, from kLanes interleaved NearestTwo (lane
// l takes d[l], d[l + kLanes], ...) merged: the nearest is the lanes' nearest (the lowest index of
// a tie, as in order), the second the nearer of its lane's second and the other lanes' nearest.
NearestTwo nearest_two_of_row(const float* d, int n) {
  constexpr int kLanes = 16;
  ManyNearestTwo lanes(kLanes);
  int j = 0;
  for (; j + kLanes <= n; j += kLanes) lanes.offer_to_each(d + j, j);
  // offer_to_each gave a whole block's start index: each lane's own is start + lane.
  NearestTwo best;
  int best_lane = -1;
  for (int l = 0; l < kLanes; ++l) {
    if (lanes.index[l] < 0) continue;
    const int index = lanes.index[l] + l;
    if (lanes.first[l] < best.first || (lanes.first[l] == best.first && index < best.index)) {
      best = {lanes.first[l], lanes.second[l], index};
      best_lane = l;
    }
  }
  for (int l = 0; l < kLanes; ++l) {
    if (l != best_lane) best.second = std::min(best.second, lanes.first[l]);
  }
  for (; j < n; ++j) best.offer(d[j], j);
  return best;
}

// The first k >= j with allowed[k] != 0, or n: eight bytes at a time over the sparse epipolar band.
int next_allowed(const uchar* allowed, int j, int n) {
  if constexpr (std::endian::native == std::endian::little) {
    for (; j + 8 <= n; j += 8) {
      std::uint64_t word;
      std::memcpy(&word, allowed + j, sizeof word);
      if (word != 0) return j + std::countr_zero(word) / 8;
    }
  }
  while (j < n && !allowed[j]) ++j;
  return j;
}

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

std::vector<int> ratio_test_nearest(const cv::Mat& query, const cv::Mat& train, int norm_type,
                                    double ratio) {
  std::vector<int> out(query.rows, -1);
  if (query.empty() || train.empty()) return out;
  check_descriptors(query, train, norm_type, "ratio_test_nearest");
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(norm_type).knnMatch(query, train, knn, 2);
  for (int i = 0; i < query.rows; ++i) {
    const std::vector<cv::DMatch>& m = knn[i];
    if (m.size() == 1 || (m.size() == 2 && m[0].distance < ratio * m[1].distance)) {
      out[i] = m[0].trainIdx;
    }
  }
  return out;
}

// Every allowed pair's distance is computed once and offered to both directions, so that the
// mutual check costs one pass, and a sparse mask (the epipolar band) only its candidates.
std::vector<std::pair<int, int>> mutual_ratio_matches(const cv::Mat& query, const cv::Mat& train,
                                                      int norm_type, double ratio,
                                                      const cv::Mat& mask) {
  std::vector<std::pair<int, int>> matches;
  if (query.empty() || train.empty()) return matches;
  check_descriptors(query, train, norm_type, "mutual_ratio_matches");
  std::vector<NearestTwo> forward(query.rows), backward(train.rows);
  if (mask.empty()) {
    // Every distance is needed: computed all at once, offered by rows.
    const cv::Mat all = all_distances(query, train, norm_type);
    ManyNearestTwo columns(train.rows);
    for (int i = 0; i < query.rows; ++i) {
      forward[i] = nearest_two_of_row(all.ptr<float>(i), train.rows);
      columns.offer_to_each(all.ptr<float>(i), i);
    }
    for (int j = 0; j < train.rows; ++j) backward[j] = columns.of(j);
  } else {
    for (int i = 0; i < query.rows; ++i) {
      const uchar* allowed = mask.ptr<uchar>(i);
      for (int j = next_allowed(allowed, 0, train.rows); j < train.rows;
           j = next_allowed(allowed, j + 1, train.rows)) {
        const float d = descriptor_distance(query, i, train, j, norm_type);
        forward[i].offer(d, j);
        backward[j].offer(d, i);
      }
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
    forward[s] = nearest_two_of_row(forward_d.ptr<float>(s), train.rows);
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
    backward[b] = nearest_two_of_row(backward_d.ptr<float>(b), query.rows);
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

// The high bearings' coordinates in one array each, so that the rows vectorise; the dot product in
// Eigen's order, (x + y) + z.
cv::Mat epipolar_candidates(const SensorFeatures& low, const SensorFeatures& high,
                            const Rigid3d& high_from_low, double max_angle, DistanceKernel kernel) {
  check_distance_kernel(kernel, "epipolar_candidates");
  const Eigen::Matrix3d e = essential_from_pose(high_from_low);
  const double max_sin = std::sin(max_angle);  // |sin| of eq 16's angle: asin is monotonic
  const int n = high.size();
  std::vector<double> x(n), y(n), z(n);
  for (int j = 0; j < n; ++j) {
    x[j] = high.bearings[j].x();
    y[j] = high.bearings[j].y();
    z[j] = high.bearings[j].z();
  }
  const bool avx512 = kernel == DistanceKernel::kAvx512 || kernel == DistanceKernel::kAvx512Vnni;
  cv::Mat mask(low.size(), n, CV_8U);
  for (int i = 0; i < low.size(); ++i) {
    const Eigen::Vector3d normal = (e * low.bearings[i]).normalized();  // N2 of eq 16
    unsigned char* __restrict row = mask.ptr<unsigned char>(i);
    if (avx512) {
      distance_kernels::plane_band_avx512(normal.data(), x.data(), y.data(), z.data(), n, max_sin,
                                          row);
      continue;
    }
    const double nx = normal.x(), ny = normal.y(), nz = normal.z();
    const double *xs = x.data(), *ys = y.data(), *zs = z.data();
    for (int j = 0; j < n; ++j) {
      row[j] = std::abs((nx * xs[j] + ny * ys[j]) + nz * zs[j]) <= max_sin;
    }
  }
  return mask;
}

namespace {

// Optimal angular triangulation of low feature i and high feature j; with their rays' own origins,
// between cameras at those origins (aligned with their sensors), the point in the low frame.
Triangulation triangulate_features(const SensorFeatures& low, int i, const SensorFeatures& high,
                                   int j, const Rigid3d& high_from_low) {
  if (low.origins.empty() && high.origins.empty()) {
    return triangulate_optimal_angular(high_from_low, low.bearings[i], high.bearings[j]);
  }
  const Eigen::Vector3d o_low = ray_origin(low, i), o_high = ray_origin(high, j);
  // x - o_high = R (y + o_low) + t - o_high for y = x_in_low - o_low
  const Rigid3d ray_high_from_ray_low(
      high_from_low.rotation, high_from_low.rotation * o_low + high_from_low.translation - o_high);
  Triangulation t =
      triangulate_optimal_angular(ray_high_from_ray_low, low.bearings[i], high.bearings[j]);
  t.point_in_a += o_low;
  return t;
}

}  // namespace

StereoMatches match_stereo(const SensorFeatures& low, const SensorFeatures& high,
                           const Rigid3d& high_from_low, int norm_type,
                           const StereoMatchOptions& options) {
  StereoMatches out;
  if (low.size() == 0 || high.size() == 0) return out;
  const cv::Mat mask =
      epipolar_candidates(low, high, high_from_low, options.max_epipolar_angle_rad);
  for (const auto& [i, j] :
       mutual_ratio_matches(low.descriptors, high.descriptors, norm_type, options.ratio, mask)) {
    const Triangulation t = triangulate_features(low, i, high, j, high_from_low);
    if (!t.in_front() || t.point_in_a.norm() > options.max_depth_m) continue;
    const Eigen::Vector3d high_centre_in_low = high.origins.empty()
                                                   ? high_from_low.inverse().translation
                                                   : high_from_low.inverse() * high.origins[j];
    const Eigen::Vector3d ray_high = t.point_in_a - high_centre_in_low;
    const double parallax =
        std::acos(std::clamp(t.point_in_a.normalized().dot(ray_high.normalized()), -1.0, 1.0));
    if (parallax < options.min_parallax_rad) continue;
    out.push_back({i, j, t.point_in_a});
  }
  return out;
}

}  // namespace omni3d
