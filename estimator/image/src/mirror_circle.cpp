#include "omni3d/image/mirror_circle.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace omni3d {
namespace {

float sample(const cv::Mat& gray, double u, double v) {
  const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
  if (i < 0 || j < 0 || i + 1 >= gray.cols || j + 1 >= gray.rows) return -1.0f;
  const float a = static_cast<float>(u - i), b = static_cast<float>(v - j);
  const float* r0 = gray.ptr<float>(j);
  const float* r1 = gray.ptr<float>(j + 1);
  return (1 - b) * ((1 - a) * r0[i] + a * r0[i + 1]) + b * ((1 - a) * r1[i] + a * r1[i + 1]);
}

// The value of rank `nth` (0-based, ascending) among the pixels of `result`, the float image that
// convertTo made of the 8-bit `gray`: from gray's histogram (convertTo maps each 8-bit value to one
// float, in order), read back at a pixel of that value. The same value as std::nth_element over
// result's pixels, without copying and partially sorting them.
float nth_value_8bit(const cv::Mat& gray, const cv::Mat& result, size_t nth) {
  std::array<size_t, 256> count{};
  for (int v = 0; v < gray.rows; ++v) {
    const uint8_t* row = gray.ptr<uint8_t>(v);
    for (int u = 0; u < gray.cols; ++u) ++count[row[u]];
  }
  int level = 0;
  size_t below = 0;  // pixels darker than level
  while (below + count[level] <= nth) below += count[level++];
  for (int v = 0; v < gray.rows; ++v) {
    const uint8_t* row = gray.ptr<uint8_t>(v);
    for (int u = 0; u < gray.cols; ++u) {
      if (row[u] == level) return result.at<float>(v, u);
    }
  }
  return 0.0f;  // not reached: some pixel has that level
}

// A float's bits as an unsigned key in the floats' order (negative floats reversed).
uint32_t order_key(float value) {
  uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;
}

// The value of rank `nth` (0-based, ascending) among the pixels of the CV_32F image `result`:
// the same value as std::nth_element over a copy of its pixels, without the copy (a 1024 x 768
// image: 10 ms of a detection, most of it the copy's new pages). The pixels are counted by the
// upper 16 bits of their order key, and only those of the bin holding rank nth are sorted.
float nth_value_float(const cv::Mat& result, size_t nth) {
  std::vector<uint32_t> count(1 << 16, 0);  // (an image has fewer than 2^32 pixels)
  for (int v = 0; v < result.rows; ++v) {
    const float* row = result.ptr<float>(v);
    for (int u = 0; u < result.cols; ++u) ++count[order_key(row[u]) >> 16];
  }
  size_t bin = 0, below = 0;  // pixels in lower bins
  while (below + count[bin] <= nth) below += count[bin++];
  std::vector<float> in_bin;
  in_bin.reserve(count[bin]);
  for (int v = 0; v < result.rows; ++v) {
    const float* row = result.ptr<float>(v);
    for (int u = 0; u < result.cols; ++u) {
      if ((order_key(row[u]) >> 16) == bin) in_bin.push_back(row[u]);
    }
  }
  std::nth_element(in_bin.begin(), in_bin.begin() + static_cast<std::ptrdiff_t>(nth - below),
                   in_bin.end());
  return in_bin[nth - below];
}

// The value of rank `nth` (ascending) of a CV_32F image when it is 1 or the largest value below
// 1 and no pixel is above 1, from one pass; NaN otherwise (nth_value_float then). 1: the image is
// already to_gray_float's output, which maps it onto itself (x / 1, min(x, 1)). The largest value
// below 1: to_gray_float's output of an image whose 99.5th percentile x gave x * (1 / x) just
// below 1 (tests/data/realdata VMRImage), which find_mirror_circle scales again (issue 26: the
// two passes of nth_value_float saved: its mirror circle 8.7 -> 7.0 ms).
float top_rank_value(const cv::Mat& result, size_t nth) {
  constexpr float kUnknown = std::numeric_limits<float>::quiet_NaN();
  size_t ones = 0, at_below = 0;
  float below = -std::numeric_limits<float>::infinity();  // the largest value below 1
  for (int v = 0; v < result.rows; ++v) {
    const float* row = result.ptr<float>(v);
    for (int u = 0; u < result.cols; ++u) {
      const float x = row[u];
      if (!(x <= 1.0f)) return kUnknown;
      if (x == 1.0f) {
        ++ones;
      } else if (x >= below) {
        at_below = x == below ? at_below + 1 : 1;
        below = x;
      }
    }
  }
  const size_t from_top = result.total() - nth;  // pixels of rank nth and above
  if (ones >= from_top) return 1.0f;
  return ones + at_below >= from_top ? below : kUnknown;
}

// On each ray from the image centre, the strongest bright-to-dark step outward between radii
// r_min and r_max of the blurred image (samples 1.5 px inside and outside each radius, radii 0.5 px
// apart): a sample outside one radius is the inside one of the radius 3 px on, where their
// positions are the same bits, and is sampled once (issue 26: half the samples, the same edges).
std::vector<Eigen::Vector2d> ray_edges(const cv::Mat& gray, const Eigen::Vector2d& image_centre,
                                       double r_min, double r_max,
                                       const MirrorCircleOptions& options) {
  std::vector<double> radii;
  for (double r = r_min; r < r_max; r += 0.5) radii.push_back(r);
  constexpr size_t kOn = 6;  // radii 3 px apart
  std::vector<bool> shared(radii.size(), false);
  for (size_t k = kOn; k < radii.size(); ++k) shared[k] = radii[k] - 1.5 == radii[k - kOn] + 1.5;
  std::vector<float> inner(radii.size());
  std::vector<Eigen::Vector2d> edges;
  for (int ray = 0; ray < options.rays; ++ray) {
    const double angle = 2 * M_PI * ray / options.rays;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    const auto at = [&](double r) {
      const Eigen::Vector2d p = image_centre + r * dir;
      return sample(gray, p.x(), p.y());
    };
    double best_step = 0.05, best_r = -1;  // a step of 5 % of full scale at least
    for (size_t k = 0; k < radii.size(); ++k) {
      const double r = radii[k];
      const float a = shared[k] ? inner[k] : at(r - 1.5), b = at(r + 1.5);
      if (k + kOn < radii.size()) inner[k + kOn] = b;
      if (a < 0 || b < 0) break;
      if (a - b > best_step) std::tie(best_step, best_r) = std::make_pair(a - b, r);
    }
    if (best_r > 0) edges.push_back(image_centre + best_r * dir);
  }
  return edges;
}

// The edge points within 1.5 px of the RANSAC circle (fixed seed, 300 triples) that most lie
// near; of circles as good, the first.
std::vector<Eigen::Vector2d> ransac_inliers(const std::vector<Eigen::Vector2d>& edges) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<size_t> pick(0, edges.size() - 1);
  const auto near = [](const Eigen::Vector2d& p, const Eigen::Vector2d& centre, double radius) {
    return std::abs((p - centre).norm() - radius) < 1.5;
  };
  size_t best_count = 0;
  Eigen::Vector2d best_centre = Eigen::Vector2d::Zero();
  double best_radius = 0;
  for (int iteration = 0; iteration < 300; ++iteration) {
    Eigen::Vector2d centre;
    double radius;
    if (!fit_circle({edges[pick(rng)], edges[pick(rng)], edges[pick(rng)]}, &centre, &radius))
      continue;
    const auto count = static_cast<size_t>(
        std::count_if(edges.begin(), edges.end(),
                      [&](const Eigen::Vector2d& p) { return near(p, centre, radius); }));
    if (count > best_count)
      std::tie(best_count, best_centre, best_radius) = std::tuple(count, centre, radius);
  }
  std::vector<Eigen::Vector2d> inliers;
  if (best_count == 0) return inliers;
  for (const Eigen::Vector2d& p : edges) {
    if (near(p, best_centre, best_radius)) inliers.push_back(p);
  }
  return inliers;
}

// One channel of the image (the image itself when it has one).
cv::Mat one_channel(const cv::Mat& image) {
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_RGB2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, gray, cv::COLOR_RGBA2GRAY);
  } else {
    gray = image;
  }
  return gray;
}

size_t percentile_rank(const cv::Mat& image) {
  return static_cast<size_t>(0.995 * static_cast<double>(image.total() - 1));
}

// to_gray_float's output, or the image itself (not a copy) when it is that already. A float
// image is scaled from itself, without a copy first (the same bits).
cv::Mat gray_float_or_same(const cv::Mat& image) {
  const cv::Mat gray = one_channel(image);
  if (gray.empty()) return cv::Mat();
  const size_t nth = percentile_rank(gray);
  cv::Mat result = gray;  // the float pixels to scale by their 99.5th percentile
  float high = 0;
  if (gray.depth() == CV_32F) {
    high = top_rank_value(gray, nth);
    if (high == 1.0f) return gray;
    if (std::isnan(high)) high = nth_value_float(gray, nth);
  } else {
    gray.convertTo(result, CV_32F,
                   gray.depth() == CV_8U    ? 1.0 / 255.0
                   : gray.depth() == CV_16U ? 1.0 / 65535.0
                                            : 1.0);
    high = gray.depth() == CV_8U ? nth_value_8bit(gray, result, nth) : nth_value_float(result, nth);
  }
  if (!(high > 1e-6f)) return result;
  // In place unless it is the input (as result / high, then the minimum: the same bits without
  // two new images).
  cv::Mat scaled = result.data == gray.data ? cv::Mat() : result;
  result.convertTo(scaled, CV_32F, 1.0 / high);
  cv::min(scaled, 1.0, scaled);
  return scaled;
}

}  // namespace

bool fit_circle(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d* centre,
                double* radius) {
  if (points.size() < 3) return false;
  Eigen::MatrixXd a(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (size_t k = 0; k < points.size(); ++k) {
    a.row(k) << points[k].x(), points[k].y(), 1.0;
    b[k] = -points[k].squaredNorm();
  }
  const Eigen::Vector3d x = a.colPivHouseholderQr().solve(b);
  *centre = Eigen::Vector2d(-x[0] / 2, -x[1] / 2);
  const double r2 = centre->squaredNorm() - x[2];
  if (!(r2 > 0) || !std::isfinite(r2)) return false;
  *radius = std::sqrt(r2);
  return true;
}

cv::Mat to_gray_float(const cv::Mat& image) {
  cv::Mat result = gray_float_or_same(image);
  return result.data == image.data ? result.clone() : result;
}

std::optional<MirrorCircle> find_mirror_circle(const cv::Mat& image, std::string* why_not,
                                               const MirrorCircleOptions& options) {
  const auto fail = [&](const std::string& reason) -> std::optional<MirrorCircle> {
    if (why_not) *why_not = reason;
    return std::nullopt;
  };
  cv::Mat gray;
  cv::GaussianBlur(gray_float_or_same(image), gray, cv::Size(0, 0), 1.5);
  const Eigen::Vector2d image_centre((gray.cols - 1) / 2.0, (gray.rows - 1) / 2.0);
  const double half = 0.5 * std::min(gray.cols, gray.rows);
  const double r_min = options.min_radius_fraction * half, r_max = image_centre.norm();
  const std::vector<Eigen::Vector2d> edges = ray_edges(gray, image_centre, r_min, r_max, options);
  if (edges.size() < static_cast<size_t>(options.rays / 4)) {
    return fail("no bright-to-dark border found on most rays from the image centre");
  }
  const std::vector<Eigen::Vector2d> best_inliers = ransac_inliers(edges);
  MirrorCircle circle;
  if (!fit_circle(best_inliers, &circle.centre, &circle.radius_px)) {
    return fail("no circle fits the border points");
  }
  circle.inlier_fraction = static_cast<double>(best_inliers.size()) / options.rays;
  if (circle.inlier_fraction < options.min_inlier_fraction) {
    return fail("the border points do not lie on one circle (" +
                std::to_string(static_cast<int>(100 * circle.inlier_fraction)) + " % of rays)");
  }
  if (circle.radius_px < r_min) return fail("the border circle found is too small");
  return circle;
}

}  // namespace omni3d
