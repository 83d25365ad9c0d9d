#include "omni3d/image/mirror_circle.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <tuple>
#include <type_traits>
#include <vector>

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

namespace omni3d {
namespace {

// The bilinear sample of the float image at (u, v) into *value; false (no sample) where a pixel
// it needs leaves the image.
bool sample(const cv::Mat& gray, double u, double v, float* value) {
  const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
  if (i < 0 || j < 0 || i + 1 >= gray.cols || j + 1 >= gray.rows) return false;
  const float a = static_cast<float>(u - i), b = static_cast<float>(v - j);
  const float* r0 = gray.ptr<float>(j);
  const float* r1 = gray.ptr<float>(j + 1);
  *value = (1 - b) * ((1 - a) * r0[i] + a * r0[i + 1]) + b * ((1 - a) * r1[i] + a * r1[i + 1]);
  return true;
}

// A float's bits as an unsigned key in the floats' order (negative floats reversed).
uint32_t order_key(float value) {
  uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;
}

// nth_value_float from a bracket: a sample of the pixels (every kSampleStride-th of every
// kSampleStride-th row) puts the value of rank nth between two of its values lo and hi, their
// ranks kBracketSigmas standard deviations of a sampled rank (and kBracketSlack) either side of
// nth's; one pass counts the pixels below lo and gathers those in [lo, hi] (bracket_pass), and
// nth_element among them gives the value when rank nth lies among them. The same value as
// nth_value_float's counting pass over 2^16 bins (the exact rank, ties and all), in a third of its
// time (a float render's gray image at 1024 x 1024: 1.85 -> 0.54 ms, the mean; the mirror
// circle's half-size image of it 0.48 -> 0.14 ms; issue 26). False (nothing known) when the
// sample is small, a pixel is NaN or the bracket misses rank nth; *at_most_one as
// nth_value_float's.
constexpr int kSampleStride = 8;
constexpr double kBracketSigmas = 8;
constexpr size_t kBracketSlack = 4;
constexpr size_t kMinSample = 256;

// The bracket's half-width in ranks of a sample of n pixels around the rank p x n: kBracketSigmas
// standard deviations of a sampled rank, and kBracketSlack (nth_value_bracketed and
// sampled_level_below).
double sampled_rank_margin(double n, double p) {
  return kBracketSigmas * std::sqrt(n * p * (1 - p)) + kBracketSlack;
}

// What bracket_pass counts and gathers.
struct BracketCounts {
  size_t below = 0;               // pixels below lo
  size_t above_one = 0, nan = 0;  // (above_one: of the pixels at or above lo, or in a tail)
  std::vector<float> between;     // the pixels in [lo, hi], in the image's order
};

// One pass over the float image for nth_value_bracketed: the pixels below lo counted, those in
// [lo, hi] gathered (in the image's order), the NaN counted and those above 1 where they decide
// whether any is. Sixteen pixels at a time, the groups whose pixels are all below lo (so not NaN:
// most of the image, the bracket being near the top) only counted; the others pixel by pixel. A
// skipped pixel may be above 1 only when lo is, and then so is every pixel at or above lo,
// which the pass counts: whether any pixel is above 1 is known either way. It was a counting pass
// over every pixel (four compares each), then a gathering pass over the rows holding one in [lo,
// hi]: realdata_detect's render0 (1024 x 1024), to_gray_float and its 8 bits 0.65-0.76 -> 0.39
// ms (thread CPU, the minimum of 500 calls; the same bits; issue 26). `expected`: the number of
// pixels in [lo, hi] the sample suggests (the buffer grows past it).
BracketCounts bracket_pass(const cv::Mat& result, float lo, float hi, size_t expected) {
  BracketCounts counts;
  std::vector<float>& between = counts.between;
  between.resize(2 * expected + 64);
  size_t gathered = 0;
  const auto take = [&](float x) {
    between[gathered] = x;
    gathered += (x >= lo) & (x <= hi);
    counts.below += x < lo;
    counts.above_one += x > 1.0f;
    counts.nan += x != x;
  };
  for (int v = 0; v < result.rows; ++v) {
    const float* row = result.ptr<float>(v);
    int u = 0;
#if CV_SIMD128
    const cv::v_float32x4 vlo = cv::v_setall_f32(lo);
    for (; u + 16 <= result.cols; u += 16) {
      const cv::v_float32x4 all_below =
          (cv::v_load(row + u) < vlo) & (cv::v_load(row + u + 4) < vlo) &
          (cv::v_load(row + u + 8) < vlo) & (cv::v_load(row + u + 12) < vlo);
      if (cv::v_check_all(all_below)) {
        counts.below += 16;
        continue;
      }
      if (between.size() < gathered + 16) between.resize(2 * between.size() + 16);
      for (int k = u; k < u + 16; ++k) take(row[k]);
    }
#endif
    for (; u < result.cols; ++u) {
      if (between.size() < gathered + 1) between.resize(2 * between.size() + 16);
      take(row[u]);
    }
  }
  between.resize(gathered);
  return counts;
}

bool nth_value_bracketed(const cv::Mat& result, size_t nth, float* value, bool* at_most_one) {
  std::vector<float> sample;
  for (int v = kSampleStride / 2; v < result.rows; v += kSampleStride) {
    const float* row = result.ptr<float>(v);
    for (int u = kSampleStride / 2; u < result.cols; u += kSampleStride) sample.push_back(row[u]);
  }
  if (sample.size() < kMinSample) return false;
  const double n = static_cast<double>(sample.size());
  const double p = static_cast<double>(nth) / static_cast<double>(result.total());
  const double margin = sampled_rank_margin(n, p);
  const auto rank_at = [&](double r) { return static_cast<size_t>(std::clamp(r, 0.0, n - 1)); };
  const size_t low_rank = rank_at(p * n - margin), high_rank = rank_at(p * n + margin);
  std::nth_element(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(low_rank),
                   sample.end());
  const float lo = sample[low_rank];
  std::nth_element(sample.begin() + static_cast<std::ptrdiff_t>(low_rank),
                   sample.begin() + static_cast<std::ptrdiff_t>(high_rank), sample.end());
  const float hi = sample[high_rank];
  const double expected =
      static_cast<double>(high_rank - low_rank + 1) / n * static_cast<double>(result.total());
  BracketCounts counts = bracket_pass(result, lo, hi, static_cast<size_t>(expected));
  std::vector<float>& between = counts.between;
  if (counts.nan || nth < counts.below || nth >= counts.below + between.size()) return false;
  std::nth_element(between.begin(),
                   between.begin() + static_cast<std::ptrdiff_t>(nth - counts.below),
                   between.end());
  *value = between[nth - counts.below];
  *at_most_one = counts.above_one == 0;
  return true;
}

// The 8-bit `gray`'s sample (every kSampleStride-th pixel of every kSampleStride-th row, as
// nth_value_bracketed's): its histogram, and in *n its size.
std::array<uint32_t, 256> sampled_histogram(const cv::Mat& gray, size_t* n) {
  std::array<uint32_t, 256> sampled{};
  *n = 0;
  for (int v = kSampleStride / 2; v < gray.rows; v += kSampleStride) {
    const uint8_t* row = gray.ptr<uint8_t>(v);
    for (int u = kSampleStride / 2; u < gray.cols; u += kSampleStride, ++*n) ++sampled[row[u]];
  }
  return sampled;
}

// The level of the sample's rank `rank` (a fraction of a rank is rounded down).
int sampled_level_of_rank(const std::array<uint32_t, 256>& sampled, double rank) {
  int level = 0;
  for (double below = 0; level < 255 && below + sampled[level] <= rank; ++level) {
    below += sampled[level];
  }
  return level;
}

// The rank nth's share of the 8-bit `gray`'s pixels.
double rank_fraction(const cv::Mat& gray, size_t nth) {
  return static_cast<double>(nth) / static_cast<double>(gray.total());
}

// A level `lo` below the level of rank nth among the 8-bit `gray`'s pixels, from its sample
// (sampled_histogram, of n pixels): kBracketSigmas standard deviations of a sampled rank (and
// kBracketSlack) below nth's. 0 where the sample is too small to bound anything
// (nth_level_at_or_above then histograms every pixel).
int sampled_level_below(const cv::Mat& gray, size_t nth, const std::array<uint32_t, 256>& sampled,
                        size_t n) {
  if (n < kMinSample) return 0;
  const double p = rank_fraction(gray, nth);
  const double margin = sampled_rank_margin(static_cast<double>(n), p);
  return sampled_level_of_rank(sampled, p * static_cast<double>(n) - margin);
}

// The 8-bit `gray`'s pixels below `level` and above it, in one pass: sixteen at a time, counted
// per lane in bytes (summed every 255 groups, before they could wrap).
struct LevelCounts {
  size_t below = 0, above = 0;
};
LevelCounts pixels_around(const cv::Mat& gray, int level) {
  LevelCounts counts;
  const auto l = static_cast<uint8_t>(level);
  for (int v = 0; v < gray.rows; ++v) {
    const uint8_t* row = gray.ptr<uint8_t>(v);
    int u = 0;
#if CV_SIMD128
    const cv::v_uint8x16 vl = cv::v_setall_u8(l);
    while (u + 16 <= gray.cols) {
      cv::v_uint8x16 below = cv::v_setzero_u8(), above = cv::v_setzero_u8();
      for (int k = 0; k < 255 && u + 16 <= gray.cols; ++k, u += 16) {
        const cv::v_uint8x16 pixels = cv::v_load(row + u);
        below = cv::v_sub_wrap(below, pixels < vl);  // (a true lane is 0xFF: -1)
        above = cv::v_sub_wrap(above, pixels > vl);
      }
      counts.below += cv::v_reduce_sum(below);
      counts.above += cv::v_reduce_sum(above);
    }
#endif
    for (; u < gray.cols; ++u) {
      counts.below += row[u] < l;
      counts.above += row[u] > l;
    }
  }
  return counts;
}

// The level of rank nth among the 8-bit `gray`'s pixels where the sample's own (at its rank p x
// n, sampled_histogram) or a level next to it is that level: each guess checked by counting the
// pixels below and above it (pixels_around), at most two. The sample's level has a rank within a
// fraction of a level's pixels of nth's on these images (its rank's standard deviation: 8 of the
// 12 000 pixels of a 1024 x 768 sample, 0.06 % of the image), so one pass of counts usually gives
// it (tests/data/realdata VMRImage3: its 99.5th percentile's level 222, 9.8 % of the pixels at
// or above it in 16.5 % of the groups of sixteen that nth_level_at_or_above histograms). False
// (nothing known) where both guesses miss or the sample (of n pixels) is small.
bool nth_level_from_sample(const cv::Mat& gray, size_t nth,
                           const std::array<uint32_t, 256>& sampled, size_t n, int* level) {
  if (n < kMinSample) return false;
  int guess = sampled_level_of_rank(sampled, rank_fraction(gray, nth) * static_cast<double>(n));
  for (int attempt = 0; attempt < 2; ++attempt) {
    const LevelCounts counts = pixels_around(gray, guess);
    if (counts.below > nth) {
      --guess;
    } else if (gray.total() - counts.above <= nth) {
      ++guess;
    } else {
      *level = guess;
      return true;
    }
  }
  return false;
}

// The level of rank nth among the 8-bit `gray`'s pixels from the histogram of those at or above
// `lo` only: one pass, sixteen pixels at a time, skips the groups with no such pixel (the bright
// pixels are few, and together in the image) and histograms the others. Four histograms, one per
// pixel of each group of four: a run of equal pixels then does not wait on one counter's increment
// (0.43-0.53 -> 0.21-0.22 ms per image for the full histogram, the mean, on tests/data/realdata
// VMRImage and Fisheye1_, about 1024 x 768; issue 26). False where rank nth is below lo (the
// sample misled); with lo = 0 it always holds.
bool nth_level_at_or_above(const cv::Mat& gray, size_t nth, int lo, int* level) {
  std::array<std::array<uint32_t, 256>, 4> counts{};  // (fewer than 2^32 pixels per level)
  size_t at_or_above = 0;  // (counted where they are histogrammed: no popcount in the baseline ISA)
  for (int v = 0; v < gray.rows; ++v) {
    const uint8_t* row = gray.ptr<uint8_t>(v);
    int u = 0;
#if CV_SIMD128
    const cv::v_uint8x16 vlo = cv::v_setall_u8(static_cast<uint8_t>(lo));
    for (; u + 16 <= gray.cols; u += 16) {
      if (!cv::v_check_any(cv::v_load(row + u) >= vlo)) continue;
      for (int k = u; k < u + 16; ++k) {
        counts[k & 3][row[k]] += row[k] >= lo;
        at_or_above += row[k] >= lo;
      }
    }
#endif
    for (; u < gray.cols; ++u) {
      counts[0][row[u]] += row[u] >= lo;
      at_or_above += row[u] >= lo;
    }
  }
  size_t below = gray.total() - at_or_above;  // pixels darker than `at`
  if (below > nth) return false;
  int at = lo;
  const auto count = [&](int l) -> size_t {
    return size_t{counts[0][l]} + counts[1][l] + counts[2][l] + counts[3][l];
  };
  while (at < 255 && below + count(at) <= nth) below += count(at++);
  *level = at;
  return true;
}

// The level of rank `nth` (0-based, ascending) among the pixels of the 8-bit `gray`: the same
// value as std::nth_element over its pixels, without copying and partially sorting them. First
// the sample's guesses, each checked by one pass of counts (nth_level_from_sample); where they
// miss, the histogram of the pixels at or above a sampled level (to_gray_float of
// tests/data/realdata VMRImage7, Fisheye1_3 and KaidanOmni1, colour JPEGs, its cvtColor included:
// 0.46-0.50 -> 0.37-0.42, 0.46 -> 0.35-0.41, 0.21 -> 0.15 ms, thread CPU, the minimum of 500
// calls; issue 26), then, where the sample misled that too, of every pixel.
int nth_level_8bit(const cv::Mat& gray, size_t nth) {
  int level = 0;
  size_t n = 0;
  const std::array<uint32_t, 256> sampled = sampled_histogram(gray, &n);
  if (nth_level_from_sample(gray, nth, sampled, n, &level)) return level;
  if (const int lo = sampled_level_below(gray, nth, sampled, n);
      lo > 0 && nth_level_at_or_above(gray, nth, lo, &level)) {
    return level;
  }
  nth_level_at_or_above(gray, nth, 0, &level);
  return level;
}

// The value of rank `nth` (0-based, ascending) among the pixels of the CV_32F image `result`:
// the same value as std::nth_element over a copy of its pixels, without the copy (a 1024 x 768
// image: 10 ms of a detection, most of it the copy's new pages), and *at_most_one: whether no
// pixel is above 1 (nor NaN). One pass counts the pixels by the upper 16 bits of their order key;
// a second sorts only those of the bin holding rank nth, unless the value is 1 or the largest
// below 1 with no pixel above 1, which the first pass finds too: to_gray_float's own output
// (which it maps onto itself: x / 1, min(x, 1)), or that of an image whose 99.5th percentile x gave
// x * (1 / x) just below 1 (tests/data/realdata VMRImage), which it scales again. (Issue 26: that
// pass was one of its own before the count; a float render's gray image 2.4 -> 2.2 ms.)
float nth_value_float(const cv::Mat& result, size_t nth, bool* at_most_one) {
  if (float value = 0; nth_value_bracketed(result, nth, &value, at_most_one)) return value;
  std::vector<uint32_t> count(1 << 16, 0);  // (an image has fewer than 2^32 pixels)
  size_t ones = 0, at_below = 0;
  float below = -std::numeric_limits<float>::infinity();  // the largest value below 1
  bool none_above = true;
  for (int v = 0; v < result.rows; ++v) {
    const float* row = result.ptr<float>(v);
    for (int u = 0; u < result.cols; ++u) {
      const float x = row[u];
      ++count[order_key(x) >> 16];
      none_above = none_above && x <= 1.0f;
      if (x == 1.0f) {
        ++ones;
      } else if (x >= below && x < 1.0f) {
        at_below = x == below ? at_below + 1 : 1;
        below = x;
      }
    }
  }
  *at_most_one = none_above;
  const size_t from_top = result.total() - nth;  // pixels of rank nth and above
  if (none_above && ones >= from_top) return 1.0f;
  if (none_above && ones + at_below >= from_top) return below;
  size_t bin = 0, below_bin = 0;  // pixels in lower bins
  while (below_bin + count[bin] <= nth) below_bin += count[bin++];
  std::vector<float> in_bin;
  in_bin.reserve(count[bin]);
  for (int v = 0; v < result.rows; ++v) {
    const float* row = result.ptr<float>(v);
    for (int u = 0; u < result.cols; ++u) {
      if ((order_key(row[u]) >> 16) == bin) in_bin.push_back(row[u]);
    }
  }
  std::nth_element(in_bin.begin(), in_bin.begin() + static_cast<std::ptrdiff_t>(nth - below_bin),
                   in_bin.end());
  return in_bin[nth - below_bin];
}

// The strongest bright-to-dark step outward on a ray (its radius; -1 where none is 5 % of full
// scale at least) and its size.
struct RayStep {
  double r = -1, size = 0.05;
};

// The strongest step on the ray from `from` along the unit `dir`, among the radii r0 + k step
// below r1 (the step between the samples `span` steps / 2 inside and outside each radius, each
// sample taken once into *samples) and at most as far as both samples lie in the image; with
// `interpolate`, its radius at the vertex of the parabola through the steps at it and at its two
// neighbours (a fraction of a step; the fine scan's).
RayStep strongest_step(const cv::Mat& gray, const Eigen::Vector2d& from, const Eigen::Vector2d& dir,
                       double r0, double r1, double step, int span, bool interpolate,
                       std::vector<float>* samples) {
  const double inside = 0.5 * span * step;
  int radii = 0;
  while (r0 + radii * step < r1) ++radii;
  // The samples first, up to the first that leaves the image, then the steps between them: the
  // same as taking each sample when the step at a radius first needs it, without growing the
  // vector sample by sample (the coarse scan: 0.37 -> 0.32 ms per image on tests/data/realdata
  // MiniOmni, 0.55 -> 0.47 on Fisheye1_, the mean; issue 26). A sample below 0 ends the steps, as
  // one that leaves the image.
  samples->resize(static_cast<size_t>(radii) + static_cast<size_t>(span));
  int taken = 0;
  for (; taken < radii + span; ++taken) {
    const Eigen::Vector2d p = from + (r0 - inside + static_cast<double>(taken) * step) * dir;
    if (!sample(gray, p.x(), p.y(), &(*samples)[taken])) break;
  }
  const float* values = samples->data();
  const auto size_at = [&](int k) { return values[k] - values[k + span]; };
  RayStep best;
  int best_k = -1, steps = 0;  // steps: the radii whose samples both lie in the image
  for (; steps < radii && steps + span < taken; ++steps) {
    const int k = steps;
    if (values[k] < 0 || values[k + span] < 0) break;
    if (size_at(k) > best.size) {
      std::tie(best, best_k) = std::pair(RayStep{r0 + k * step, size_at(k)}, k);
    }
  }
  if (interpolate && best_k > 0 && best_k + 1 < steps) {
    const double before = size_at(best_k - 1), after = size_at(best_k + 1);
    const double curvature = before - 2 * best.size + after;
    if (curvature < 0) best.r += std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5) * step;
  }
  return best;
}

Eigen::Vector2d ray_direction(int ray, int rays) {
  const double angle = 2 * M_PI * ray / rays;
  return Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

// On each ray from the image centre, the strongest step between radii r_min and r_max of the
// blurred half-size image, the samples 0.75 px inside and outside radii 1.5 px apart (the coarse
// scan: one sample per radius).
std::vector<RayStep> coarse_steps(const cv::Mat& gray, const Eigen::Vector2d& image_centre,
                                  double r_min, double r_max, int rays) {
  std::vector<float> samples;
  std::vector<RayStep> steps;
  steps.reserve(static_cast<size_t>(std::max(rays, 0)));
  for (int ray = 0; ray < rays; ++ray) {
    steps.push_back(strongest_step(gray, image_centre, ray_direction(ray, rays), r_min, r_max, 1.5,
                                   1, false, &samples));
  }
  return steps;
}

// The edge points of the rays' steps (rays evenly spread from the image centre; those with no
// step left out).
std::vector<Eigen::Vector2d> edge_points(const Eigen::Vector2d& image_centre,
                                         const std::vector<RayStep>& steps) {
  std::vector<Eigen::Vector2d> points;
  const int rays = static_cast<int>(steps.size());
  for (int ray = 0; ray < rays; ++ray) {
    if (steps[ray].r > 0) points.push_back(image_centre + steps[ray].r * ray_direction(ray, rays));
  }
  return points;
}

// The circle through three points (fit_circle's through them, in closed form: a RANSAC tries
// hundreds); false when they are (nearly) on one line.
bool circle_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    Eigen::Vector2d* centre, double* radius) {
  const Eigen::Vector2d ab = b - a, ac = c - a;
  const double ab2 = ab.squaredNorm(), ac2 = ac.squaredNorm();
  const double d = 2 * (ab.x() * ac.y() - ab.y() * ac.x());
  if (!(std::abs(d) > 1e-12 * std::sqrt(ab2 * ac2))) return false;
  const Eigen::Vector2d offset((ac.y() * ab2 - ab.y() * ac2) / d,
                               (ab.x() * ac2 - ac.x() * ab2) / d);
  *centre = a + offset;
  *radius = offset.norm();
  return std::isfinite(*radius);
}

// The edge points within `tolerance` px of the RANSAC circle (fixed seed, 300 triples) that most
// lie near; of circles as good, the first.
std::vector<size_t> ransac_inliers(const std::vector<Eigen::Vector2d>& edges, double tolerance) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<size_t> pick(0, edges.size() - 1);
  const auto near = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& centre, double radius) {
    return std::abs((p - centre).norm() - radius) < tolerance;
  };
  size_t best_count = 0;
  Eigen::Vector2d best_centre = Eigen::Vector2d::Zero();
  double best_radius = 0;
  for (int iteration = 0; iteration < 300; ++iteration) {
    Eigen::Vector2d centre;
    double radius;
    const Eigen::Vector2d& a = edges[pick(rng)];
    const Eigen::Vector2d& b = edges[pick(rng)];
    if (!circle_through(a, b, edges[pick(rng)], &centre, &radius)) continue;
    // Counted until the points left cannot lift the count above the best's (only a count above it
    // is kept: the same circle; find_mirror_circle on tests/data/realdata KaidanOmni, whose rims
    // are found, 0.97 -> 0.73 ms per image, the mean; VMRImage, where none is, 1.27 -> 1.21;
    // issue 26).
    size_t count = 0;
    for (size_t k = 0; k < edges.size() && count + (edges.size() - k) > best_count; ++k) {
      count += near(edges[k], centre, radius);
    }
    if (count > best_count) {
      std::tie(best_count, best_centre, best_radius) = std::tuple(count, centre, radius);
    }
  }
  std::vector<size_t> inliers;
  for (size_t k = 0; k < edges.size() && best_count > 0; ++k) {
    if (near(edges[k], best_centre, best_radius)) inliers.push_back(k);
  }
  return inliers;
}

// The distance from `from` along the unit `dir` to the circle (centre, radius); -1 when the ray
// misses it.
double distance_to_circle(const Eigen::Vector2d& from, const Eigen::Vector2d& dir,
                          const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d d = from - centre;
  const double b = d.dot(dir), c = d.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  return disc < 0 ? -1 : -b + std::sqrt(disc);
}

// The fine scan: on each ray that meets the coarse circle, the strongest step within 2 px of it,
// radii 0.25 px apart (the samples 0.75 px inside and outside each radius, as the coarse scan's),
// kept where it is the ray's strongest: the coarse scan's lay within those 2 px too, or was no
// stronger. The edge points (pixels of the half-size image, as the coarse scan's).
std::vector<Eigen::Vector2d> fine_edges(const cv::Mat& gray, const Eigen::Vector2d& image_centre,
                                        double r_min, const std::vector<RayStep>& coarse,
                                        const Eigen::Vector2d& centre, double radius) {
  std::vector<float> samples;
  std::vector<Eigen::Vector2d> edges;
  const int rays = static_cast<int>(coarse.size());
  for (int ray = 0; ray < rays; ++ray) {
    const Eigen::Vector2d dir = ray_direction(ray, rays);
    const double at = distance_to_circle(image_centre, dir, centre, radius);
    if (at < r_min) continue;
    const RayStep fine = strongest_step(gray, image_centre, dir, std::max(r_min, at - 2.0),
                                        at + 2.125, 0.25, 6, true, &samples);
    const bool strongest = fine.size >= coarse[ray].size || std::abs(coarse[ray].r - at) <= 2.0;
    if (fine.r > 0 && strongest) edges.push_back(image_centre + fine.r * dir);
  }
  return edges;
}

std::vector<Eigen::Vector2d> subset(const std::vector<Eigen::Vector2d>& points,
                                    const std::vector<size_t>& indices) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(indices.size());
  for (const size_t k : indices) out.push_back(points[k]);
  return out;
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

// The conversions gray_float_or_same makes, fused (scaled_row applies them).
struct GrayScaling {
  float to_unit = 1;   // an 8-bit input's convertTo to CV_32F by 1 / 255
  bool scale = false;  // convertTo by 1 / high: a copy where that is 1 (within DBL_EPSILON)
  float inv_high = 1;  // 1 / high as convertTo takes it (its double alpha cast to float)
};

GrayScaling scaling_by(float high, float to_unit) {
  const double alpha = 1.0 / high;
  return {to_unit, !(std::abs(alpha - 1) < DBL_EPSILON), static_cast<float>(alpha)};
}

#if CV_SIMD128
// Eight pixels from p as floats, in *x0 (the first four) and *x1. The 8-bit ones through
// v_load_expand (_mm_loadl_epi64: any alignment), not v_load_expand_q, whose SSE form reads its
// four bytes as an int (undefined at an address not a multiple of 4: UBSan, scripts/sanitize.sh).
void load_float8(const float* p, cv::v_float32x4* x0, cv::v_float32x4* x1) {
  *x0 = cv::v_load(p);
  *x1 = cv::v_load(p + 4);
}
void load_float8(const uint8_t* p, cv::v_float32x4* x0, cv::v_float32x4* x1) {
  cv::v_uint32x4 low, high;
  cv::v_expand(cv::v_load_expand(p), low, high);
  *x0 = cv::v_cvt_f32(cv::v_reinterpret_as_s32(low));
  *x1 = cv::v_cvt_f32(cv::v_reinterpret_as_s32(high));
}
#endif

// One row of gray_float_or_same's scaled image in one pass, eight pixels at a time: each pixel x
// as convertTo to CV_32F (an 8-bit input: x * to_unit + 0), convertTo by 1 / high (x * inv_high +
// 0, unless a copy) and cv::min(x, 1) make it, into dst, and to_8bit's convertTo(CV_8U, 255)
// (saturate(round(x * 255 + 0)), to nearest even as cvRound) into dst8 unless null. OpenCV 4's
// convertTo of and to CV_32F computes x * alpha + beta in float, each product rounded once (a
// fused multiply-add with beta 0 rounds as the product does; + 0 turns -0 into +0 as it does): the
// same bits (GrayFloat.OnePassGivesTheBitsOfConvertToAndMin proves them on every depth). One pass
// instead of three or four (a float render at 1024 x 1024: convertTo, cv::min and to_8bit's
// convertTo, each a full pass of 4 MB; issue 26). False where a pixel is NaN (cv::min keeps it
// in its scalar tail but gives 1 in its SIMD body): the caller then makes the image as before.
template <typename T>
bool scaled_row(const T* src, int cols, const GrayScaling& s, float* dst, uint8_t* dst8) {
  constexpr bool kInteger = std::is_same_v<T, uint8_t>;
  int u = 0;
  bool nan = false;
#if CV_SIMD128
  const cv::v_float32x4 unit = cv::v_setall_f32(s.to_unit), inv = cv::v_setall_f32(s.inv_high);
  const cv::v_float32x4 zero = cv::v_setzero_f32(), one = cv::v_setall_f32(1.0f);
  const cv::v_float32x4 full = cv::v_setall_f32(255.0f);
  cv::v_float32x4 nans = zero;
  for (; u + 8 <= cols; u += 8) {
    cv::v_float32x4 x0, x1;
    load_float8(src + u, &x0, &x1);
    if constexpr (kInteger) {
      x0 = x0 * unit + zero;
      x1 = x1 * unit + zero;
    }
    if (s.scale) {
      x0 = x0 * inv + zero;
      x1 = x1 * inv + zero;
    }
    if constexpr (!kInteger) nans = nans | (x0 != x0) | (x1 != x1);
    x0 = cv::v_min(x0, one);
    x1 = cv::v_min(x1, one);
    cv::v_store(dst + u, x0);
    cv::v_store(dst + u + 4, x1);
    if (dst8) {
      cv::v_pack_u_store(dst8 + u,
                         cv::v_pack(cv::v_round(x0 * full + zero), cv::v_round(x1 * full + zero)));
    }
  }
  nan = cv::v_check_any(nans);
#endif
  for (; u < cols; ++u) {
    float x = static_cast<float>(src[u]);
    if constexpr (kInteger) x = x * s.to_unit + 0.0f;
    if (s.scale) x = x * s.inv_high + 0.0f;
    nan = nan || x != x;
    x = std::min(x, 1.0f);
    dst[u] = x;
    if (dst8) dst8[u] = cv::saturate_cast<uint8_t>(x * 255.0f + 0.0f);
  }
  return !nan;
}

// gray_float_or_same's scaled image of the one-channel `src` (8-bit or float) into *dst (which may
// be src when it is float) and its 8 bits into *gray8 unless null (scaled_row); false where a
// pixel is NaN (*dst and *gray8 then partly written).
bool scaled_image(const cv::Mat& src, const GrayScaling& scaling, cv::Mat* dst, cv::Mat* gray8) {
  dst->create(src.size(), CV_32F);
  if (gray8) gray8->create(src.size(), CV_8U);
  for (int v = 0; v < src.rows; ++v) {
    float* row = dst->ptr<float>(v);
    uint8_t* row8 = gray8 ? gray8->ptr<uint8_t>(v) : nullptr;
    const bool number = src.depth() == CV_8U
                            ? scaled_row(src.ptr<uint8_t>(v), src.cols, scaling, row, row8)
                            : scaled_row(src.ptr<float>(v), src.cols, scaling, row, row8);
    if (!number) return false;
  }
  return true;
}

// The gray float image, and its 8 bits (board_views::to_8bit's convertTo(CV_8U, 255)) into
// *gray8 unless null.
cv::Mat with_8bit(const cv::Mat& gray, cv::Mat* gray8) {
  if (gray8) gray.convertTo(*gray8, CV_8U, 255.0);
  return gray;
}

// Whether every 8-bit level converted to float as convertTo(CV_32F, 1 / 255) makes it is at most
// 1 and comes back to itself under to_8bit's convertTo(CV_8U, 255): then an 8-bit image whose
// 99.5th percentile is 255 (no scale: scaling_by) has that conversion for its scaled image
// (scaled_row's cv::min leaves it) and its own levels for its 8 bits.
bool unit_levels_round_trip() {
  static const bool round_trip = [] {
    const auto to_unit = static_cast<float>(1.0 / 255.0);
    for (int level = 0; level < 256; ++level) {
      const float x = static_cast<float>(level) * to_unit + 0.0f;
      if (!(x <= 1.0f) || cv::saturate_cast<uint8_t>(x * 255.0f + 0.0f) != level) return false;
    }
    return true;
  }();
  return round_trip;
}

// The 8-bit one-channel `gray`'s scaled image when unit_levels_round_trip holds and its
// percentile is 255: OpenCV's own conversion (0.05 against the fused pass's 0.18 ms at 1032 x
// 778), and *gray8 (unless null) gray's levels, a copy when gray is the caller's `image`.
// Real images whose light squares saturate (tests/data/realdata Fisheye1_) take it.
cv::Mat unit_scaled(const cv::Mat& gray, const cv::Mat& image, cv::Mat* gray8) {
  cv::Mat scaled;
  gray.convertTo(scaled, CV_32F, 1.0 / 255.0);
  if (gray8) *gray8 = gray.data == image.data ? gray.clone() : gray;
  return scaled;
}

// to_gray_float's output, or the image itself (not a copy) when it is that already, and its 8
// bits into *gray8 unless null. A float image is scaled from itself, without a copy first; an
// 8-bit one converted and scaled in one pass (scaled_row: the same bits).
cv::Mat gray_float_or_same(const cv::Mat& image, cv::Mat* gray8) {
  const cv::Mat gray = one_channel(image);
  if (gray.empty()) return cv::Mat();
  const size_t nth = percentile_rank(gray);
  constexpr double kUnit8 = 1.0 / 255.0;
  cv::Mat result = gray;  // the float pixels to scale by their 99.5th percentile
  float high = 0;
  if (gray.depth() == CV_8U) {
    // The percentile's level as convertTo makes it (level x (float)(1 / 255) + 0).
    const float to_unit = static_cast<float>(kUnit8);
    high = static_cast<float>(nth_level_8bit(gray, nth)) * to_unit + 0.0f;
    cv::Mat scaled;
    if (high > 1e-6f && !scaling_by(high, to_unit).scale && unit_levels_round_trip()) {
      return unit_scaled(gray, image, gray8);
    }
    if (high > 1e-6f && scaled_image(gray, scaling_by(high, to_unit), &scaled, gray8)) {
      return scaled;
    }
    gray.convertTo(result, CV_32F, kUnit8);
  } else if (gray.depth() == CV_32F) {
    bool at_most_one = false;
    high = nth_value_float(gray, nth, &at_most_one);
    if (high == 1.0f && at_most_one) return with_8bit(gray, gray8);
  } else {
    gray.convertTo(result, CV_32F, gray.depth() == CV_16U ? 1.0 / 65535.0 : 1.0);
    bool at_most_one = false;
    high = nth_value_float(result, nth, &at_most_one);
  }
  if (!(high > 1e-6f)) return with_8bit(result, gray8);
  // In place unless it is the input (the same bits without a new image).
  cv::Mat scaled = result.data == gray.data ? cv::Mat() : result;
  if (scaled_image(result, scaling_by(high, 1.0f), &scaled, gray8)) return scaled;
  // A NaN (only in a float input, which scaled_image left as it was): as before.
  result.convertTo(scaled, CV_32F, 1.0 / high);
  cv::min(scaled, 1.0, scaled);
  return with_8bit(scaled, gray8);
}

// The image's even part (its last row or column left out when odd) at half resolution, each pixel
// the mean of 2 x 2 (cv::INTER_AREA's exact halving), one channel; empty when smaller than 2 x 2.
cv::Mat half_size(const cv::Mat& image) {
  if (image.cols < 4 || image.rows < 4) return cv::Mat();
  cv::Mat half;
  cv::resize(image(cv::Rect(0, 0, image.cols / 2 * 2, image.rows / 2 * 2)), half,
             cv::Size(image.cols / 2, image.rows / 2), 0, 0, cv::INTER_AREA);
  return one_channel(half);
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

cv::Mat to_gray_float(const cv::Mat& image, cv::Mat* gray8) {
  cv::Mat result = gray_float_or_same(image, gray8);
  return result.data == image.data ? result.clone() : result;
}

std::optional<MirrorCircle> find_mirror_circle(const cv::Mat& image, std::string* why_not,
                                               const MirrorCircleOptions& options) {
  const auto fail = [&](const std::string& reason) -> std::optional<MirrorCircle> {
    if (why_not) *why_not = reason;
    return std::nullopt;
  };
  // At half resolution (the image's even part averaged over 2 x 2 pixels, whose centres lie at
  // 2 x + 0.5 in the image), blurred by 0.6 of its pixels: with the averaging and its coarser
  // bilinear samples, about the 1.5 px blur of the image that the scan had at full resolution.
  // Every radius, span and tolerance below is in its pixels, half the image's. A coarse scan and
  // circle, then a fine scan near it (issue 26: 5-9 -> 1.6-2.5 ms at 1024 x 768 to 1024 x 1024;
  // the scan at full resolution sampled each ray every 0.5 px, as the fine scan does near the
  // circle, and found its circles as well: tests/image/image_test.cpp).
  const cv::Mat half = half_size(image);
  if (half.empty()) return fail("the image is too small for a mirror border");
  cv::Mat gray;
  cv::GaussianBlur(gray_float_or_same(half, nullptr), gray, cv::Size(0, 0), 0.6);
  const Eigen::Vector2d image_centre((gray.cols - 1) / 2.0, (gray.rows - 1) / 2.0);
  const double r_min = options.min_radius_fraction * 0.5 * std::min(gray.cols, gray.rows);
  const std::vector<RayStep> steps =
      coarse_steps(gray, image_centre, r_min, image_centre.norm(), options.rays);
  const std::vector<Eigen::Vector2d> coarse = edge_points(image_centre, steps);
  if (coarse.size() < static_cast<size_t>(options.rays / 4)) {
    return fail("no bright-to-dark border found on most rays from the image centre");
  }
  // The coarse edges lie within 0.75 px of the fine ones: the coarse circle's tolerance is twice
  // the fine one's.
  Eigen::Vector2d coarse_centre;
  double coarse_radius = 0;
  if (!fit_circle(subset(coarse, ransac_inliers(coarse, 1.5)), &coarse_centre, &coarse_radius)) {
    return fail("no circle fits the border points");
  }
  const std::vector<Eigen::Vector2d> fine =
      fine_edges(gray, image_centre, r_min, steps, coarse_centre, coarse_radius);
  const std::vector<Eigen::Vector2d> best_inliers =
      fine.size() < 3 ? fine : subset(fine, ransac_inliers(fine, 0.75));
  MirrorCircle circle;
  if (!fit_circle(best_inliers, &circle.centre, &circle.radius_px)) {
    return fail("no circle fits the border points");
  }
  circle.centre = 2 * circle.centre + Eigen::Vector2d(0.5, 0.5);
  circle.radius_px *= 2;
  circle.inlier_fraction = static_cast<double>(best_inliers.size()) / options.rays;
  if (circle.inlier_fraction < options.min_inlier_fraction) {
    return fail("the border points do not lie on one circle (" +
                std::to_string(static_cast<int>(100 * circle.inlier_fraction)) + " % of rays)");
  }
  if (circle.radius_px < 2 * r_min) return fail("the border circle found is too small");
  return circle;
}

}  // namespace omni3d
