#include "omni3d/features/sift.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/core/hal/hal.hpp>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace omni3d {
namespace {

// Lowe's constants, with cv::SIFT's names in brackets.
constexpr float kInputSigma = 0.5f;   // blur assumed of the input image [SIFT_INIT_SIGMA]
constexpr int kBorder = 5;            // pixels of each octave not searched [SIFT_IMG_BORDER]
constexpr int kMaxRefineSteps = 5;    // quadratic fits before giving up [SIFT_MAX_INTERP_STEPS]
constexpr int kOrientationBins = 36;  // [SIFT_ORI_HIST_BINS]
constexpr float kOrientationSigma = 1.5f;   // x the keypoint's scale [SIFT_ORI_SIG_FCTR]
constexpr float kOrientationRadius = 4.5f;  // 3 sigmas of the above [SIFT_ORI_RADIUS]
constexpr float kOrientationPeak = 0.8f;    // of the highest peak, for another keypoint
constexpr int kWidth = 4;                   // d: 4 x 4 histograms [SIFT_DESCR_WIDTH]
constexpr int kBins = 8;                    // n: of 8 orientations [SIFT_DESCR_HIST_BINS]
constexpr float kCellScale = 3.f;  // a cell is 3 keypoint scales wide [SIFT_DESCR_SCL_FCTR]
constexpr float kClip = 0.2f;      // of the norm, each value's cap [SIFT_DESCR_MAG_THR]
constexpr float kToByte = 512.f;   // [SIFT_INT_DESCR_FCTR]
constexpr int kDescriptorSize = kWidth * kWidth * kBins;
// d / 2 as cv::SIFT adds it to the rotated coordinates (a whole number: 2).
constexpr int kHalfCells = kWidth / 2;
constexpr auto kHalfWidth = static_cast<float>(kHalfCells);

// The Gaussian scale space L(x, y, sigma) and its differences D (eq 1 of Lowe 2004): per octave
// s + 3 Gaussian images and s + 2 differences, each octave half the size of the one before.
struct ScaleSpace {
  int octaves = 0, layers = 0;
  std::vector<cv::Mat> gaussian, dog;
  const cv::Mat& L(int octave, int layer) const { return gaussian[octave * (layers + 3) + layer]; }
  const cv::Mat& D(int octave, int layer) const { return dog[octave * (layers + 2) + layer]; }
};

// The first octave's first image: the input (halved first for an octave at its resolution)
// doubled, blurred up to sigma from the 2 x 0.5 the doubled image is taken to have.
cv::Mat first_image(const cv::Mat& gray, const SiftParameters& p) {
  cv::Mat source = gray;
  if (p.first_octave_at_resolution) {
    cv::resize(gray, source, cv::Size(gray.cols / 2, gray.rows / 2), 0, 0, cv::INTER_AREA);
  }
  cv::Mat values, doubled, blurred;
  source.convertTo(values, CV_32F);
  cv::resize(values, doubled, cv::Size(values.cols * 2, values.rows * 2), 0, 0, cv::INTER_LINEAR);
  const float sigma = static_cast<float>(p.sigma);
  const float blur = std::sqrt(std::max(sigma * sigma - kInputSigma * kInputSigma * 4, 0.01f));
  cv::GaussianBlur(doubled, blurred, cv::Size(), blur, blur);
  return blurred;
}

ScaleSpace scale_space(const cv::Mat& first, const SiftParameters& p) {
  ScaleSpace s;
  s.layers = p.octave_layers;
  s.octaves =
      cvRound(std::log(static_cast<double>(std::min(first.cols, first.rows))) / std::log(2.) - 2) +
      1;
  // Each image blurred from the one before by the increment to k^i sigma, k = 2^(1/s).
  std::vector<double> increment(s.layers + 3);
  increment[0] = p.sigma;
  const double k = std::pow(2., 1. / s.layers);
  for (int i = 1; i < s.layers + 3; ++i) {
    const double before = std::pow(k, i - 1) * p.sigma, after = before * k;
    increment[i] = std::sqrt(after * after - before * before);
  }
  s.gaussian.resize(static_cast<std::size_t>(s.octaves) * (s.layers + 3));
  s.dog.resize(static_cast<std::size_t>(s.octaves) * (s.layers + 2));
  for (int o = 0; o < s.octaves; ++o) {
    for (int i = 0; i < s.layers + 3; ++i) {
      cv::Mat& image = s.gaussian[o * (s.layers + 3) + i];
      if (o == 0 && i == 0) {
        image = first;
      } else if (i == 0) {  // every second pixel of the image at twice the octave's sigma
        const cv::Mat& twice = s.L(o - 1, s.layers);
        cv::resize(twice, image, cv::Size(twice.cols / 2, twice.rows / 2), 0, 0, cv::INTER_NEAREST);
      } else {
        cv::GaussianBlur(s.L(o, i - 1), image, cv::Size(), increment[i], increment[i]);
      }
    }
    for (int i = 0; i < s.layers + 2; ++i) {
      cv::subtract(s.L(o, i + 1), s.L(o, i), s.dog[o * (s.layers + 2) + i], cv::noArray(), CV_32F);
    }
  }
  return s;
}

// Three DoG images of an octave around a layer, and the derivatives of D at a sample of the
// middle one by central differences (section 4), in units of the image's range (1 / 255).
struct DogCube {
  const cv::Mat &below, &at, &above;
  float v(const cv::Mat& m, int r, int c) const { return m.at<float>(r, c); }
};
struct DogDerivatives {
  cv::Vec3f gradient;                  // dD/dx, dD/dy, dD/dsigma
  float dxx, dyy, dss, dxy, dxs, dys;  // the Hessian
};
DogDerivatives derivatives(const DogCube& q, int r, int c) {
  constexpr float scale = 1.f / 255, first = scale * 0.5f, second = scale, cross = scale * 0.25f;
  DogDerivatives d{};
  d.gradient = cv::Vec3f((q.v(q.at, r, c + 1) - q.v(q.at, r, c - 1)) * first,
                         (q.v(q.at, r + 1, c) - q.v(q.at, r - 1, c)) * first,
                         (q.v(q.above, r, c) - q.v(q.below, r, c)) * first);
  const float v2 = q.v(q.at, r, c) * 2;
  d.dxx = (q.v(q.at, r, c + 1) + q.v(q.at, r, c - 1) - v2) * second;
  d.dyy = (q.v(q.at, r + 1, c) + q.v(q.at, r - 1, c) - v2) * second;
  d.dss = (q.v(q.above, r, c) + q.v(q.below, r, c) - v2) * second;
  d.dxy = (q.v(q.at, r + 1, c + 1) - q.v(q.at, r + 1, c - 1) - q.v(q.at, r - 1, c + 1) +
           q.v(q.at, r - 1, c - 1)) *
          cross;
  d.dxs = (q.v(q.above, r, c + 1) - q.v(q.above, r, c - 1) - q.v(q.below, r, c + 1) +
           q.v(q.below, r, c - 1)) *
          cross;
  d.dys = (q.v(q.above, r + 1, c) - q.v(q.above, r - 1, c) - q.v(q.below, r + 1, c) +
           q.v(q.below, r - 1, c)) *
          cross;
  return d;
}

// The quadratic fit of section 4 (eqs 2-3) at (layer, r, c) of an octave, moved to the
// neighbouring sample while the offset exceeds half a sample in any dimension; then the
// contrast test on |D(x^)| (eq 3) and the edge test on the Hessian's trace and determinant
// (eq 4, r = edge_threshold). Fills the keypoint as cv::SIFT does.
bool refine_extremum(const ScaleSpace& s, const SiftParameters& p, int octave, int& layer, int& r,
                     int& c, cv::KeyPoint* keypoint) {
  const auto cube = [&] {
    return DogCube{s.D(octave, layer - 1), s.D(octave, layer), s.D(octave, layer + 1)};
  };
  float xi = 0, xr = 0, xc = 0;
  int step = 0;
  for (; step < kMaxRefineSteps; ++step) {
    const DogDerivatives d = derivatives(cube(), r, c);
    const cv::Matx33f H(d.dxx, d.dxy, d.dxs, d.dxy, d.dyy, d.dys, d.dxs, d.dys, d.dss);
    const cv::Vec3f X = H.solve(d.gradient, cv::DECOMP_LU);
    xi = -X[2];
    xr = -X[1];
    xc = -X[0];
    if (std::abs(xi) < 0.5f && std::abs(xr) < 0.5f && std::abs(xc) < 0.5f) break;
    constexpr float kFar = static_cast<float>(std::numeric_limits<int>::max()) / 3;
    if (std::abs(xi) > kFar || std::abs(xr) > kFar || std::abs(xc) > kFar) return false;
    c += cvRound(xc);
    r += cvRound(xr);
    layer += cvRound(xi);
    const cv::Mat& moved = s.D(octave, 0);
    if (layer < 1 || layer > s.layers || c < kBorder || c >= moved.cols - kBorder || r < kBorder ||
        r >= moved.rows - kBorder) {
      return false;
    }
  }
  if (step >= kMaxRefineSteps) return false;
  const DogCube q = cube();
  const DogDerivatives d = derivatives(q, r, c);
  const float t = d.gradient.dot(cv::Vec3f(xc, xr, xi));
  const float contrast = q.v(q.at, r, c) * (1.f / 255) + t * 0.5f;  // D(x^), eq 3
  if (std::abs(contrast) * s.layers < p.contrast_threshold) return false;
  const float trace = d.dxx + d.dyy, det = d.dxx * d.dyy - d.dxy * d.dxy;
  const auto edge = static_cast<float>(p.edge_threshold);
  if (det <= 0 || trace * trace * edge >= (edge + 1) * (edge + 1) * det) return false;
  keypoint->pt.x = (static_cast<float>(c) + xc) * static_cast<float>(1 << octave);
  keypoint->pt.y = (static_cast<float>(r) + xr) * static_cast<float>(1 << octave);
  keypoint->octave = octave + (layer << 8) + (cvRound((xi + 0.5) * 255) << 16);
  keypoint->size = static_cast<float>(p.sigma) *
                   std::pow(2.f, (static_cast<float>(layer) + xi) / static_cast<float>(s.layers)) *
                   static_cast<float>(1 << octave) * 2;
  keypoint->response = std::abs(contrast);
  return true;
}

// The central differences of row y of a Gaussian image at columns x .. x + count - 1.
void gradient_row(const cv::Mat& image, int y, int x, int count, float* __restrict dx,
                  float* __restrict dy) {
  const float* __restrict above = image.ptr<float>(y - 1) + x;
  const float* __restrict row = image.ptr<float>(y) + x;
  const float* __restrict below = image.ptr<float>(y + 1) + x;
  for (int t = 0; t < count; ++t) {
    dx[t] = row[t + 1] - row[t - 1];
    dy[t] = above[t] - below[t];
  }
}

// The gradient orientation histogram of section 5 around (r, c) of a Gaussian image: 36 bins of
// magnitude x a Gaussian weight (sigma), smoothed by [1 4 6 4 1] / 16; returns the highest bin.
float orientation_histogram(const cv::Mat& image, cv::Point pt, int radius, float sigma,
                            float* hist) {
  constexpr int n = kOrientationBins;
  const float exp_scale = -1.f / (2.f * sigma * sigma);
  const int side = 2 * radius + 1;
  thread_local std::vector<float> X, Y, W, angle, magnitude;
  for (auto* v : {&X, &Y, &W, &angle, &magnitude}) v->resize(static_cast<std::size_t>(side) * side);
  int k = 0;
  for (int i = -radius; i <= radius; ++i) {
    const int y = pt.y + i;
    if (y <= 0 || y >= image.rows - 1) continue;
    const int j_first = std::max(-radius, 1 - pt.x);
    const int count = std::min(radius, image.cols - 2 - pt.x) - j_first + 1;
    if (count <= 0) continue;
    gradient_row(image, y, pt.x + j_first, count, X.data() + k, Y.data() + k);
    for (int t = 0; t < count; ++t) {
      const int j = j_first + t;
      W[k + t] = static_cast<float>(i * i + j * j) * exp_scale;
    }
    k += count;
  }
  cv::hal::exp32f(W.data(), W.data(), k);
  cv::hal::fastAtan2(Y.data(), X.data(), angle.data(), k, true);
  cv::hal::magnitude32f(X.data(), Y.data(), magnitude.data(), k);
  float raw[n + 4] = {};
  float* bins = raw + 2;
  for (int m = 0; m < k; ++m) {
    int bin = cvRound((n / 360.f) * angle[m]);
    if (bin >= n) bin -= n;
    if (bin < 0) bin += n;
    bins[bin] += W[m] * magnitude[m];
  }
  bins[-1] = bins[n - 1];
  bins[-2] = bins[n - 2];
  bins[n] = bins[0];
  bins[n + 1] = bins[1];
  float highest = 0;
  for (int b = 0; b < n; ++b) {
    hist[b] = (bins[b - 2] + bins[b + 2]) * (1.f / 16.f) +
              (bins[b - 1] + bins[b + 1]) * (4.f / 16.f) + bins[b] * (6.f / 16.f);
    highest = b == 0 ? hist[0] : std::max(highest, hist[b]);
  }
  return highest;
}

// One keypoint per orientation peak within 80 % of the highest (section 5), the peak placed by
// a parabola through it and its neighbours; angles as cv::KeyPoint's (degrees, 0 for 360).
void add_oriented(const ScaleSpace& s, int octave, int layer, cv::Point at, cv::KeyPoint keypoint,
                  std::vector<cv::KeyPoint>* out) {
  constexpr int n = kOrientationBins;
  const float scale_in_octave = keypoint.size * 0.5f / static_cast<float>(1 << octave);
  float hist[n];
  const float highest =
      orientation_histogram(s.L(octave, layer), at, cvRound(kOrientationRadius * scale_in_octave),
                            kOrientationSigma * scale_in_octave, hist);
  const auto threshold = static_cast<float>(highest * kOrientationPeak);
  for (int j = 0; j < n; ++j) {
    const int l = j > 0 ? j - 1 : n - 1, r = j < n - 1 ? j + 1 : 0;
    if (!(hist[j] > hist[l] && hist[j] > hist[r] && hist[j] >= threshold)) continue;
    float bin =
        static_cast<float>(j) + 0.5f * (hist[l] - hist[r]) / (hist[l] - 2 * hist[j] + hist[r]);
    bin = bin < 0 ? n + bin : bin >= n ? bin - n : bin;
    keypoint.angle = 360.f - (360.f / n) * bin;
    if (std::abs(keypoint.angle - 360.f) < FLT_EPSILON) keypoint.angle = 0.f;
    out->push_back(keypoint);
  }
}

// Per column, the highest (or lowest) of three rows: of three DoG images, or of three rows of
// those. Plain loops over columns, which the compiler vectorises.
template <bool kHighest>
void extreme_of_three(const float* __restrict a, const float* __restrict b,
                      const float* __restrict c, int first, int last, float* __restrict out) {
  const auto pick = [](float x, float y) { return kHighest ? (x > y ? x : y) : (x < y ? x : y); };
  for (int k = first; k < last; ++k) out[k] = pick(pick(a[k], b[k]), c[k]);
}

// Per column, whether the sample is the highest of its 27 (and above the threshold) or the
// lowest (and below minus it): the 26 comparisons of section 3.1 as one with the extremes above.
void mark_extrema(const float* __restrict v, const float* __restrict highest,
                  const float* __restrict lowest, float threshold, int first, int last,
                  unsigned char* __restrict candidate) {
  for (int c = first; c < last; ++c) {
    const float hi = std::max(std::max(highest[c - 1], highest[c]), highest[c + 1]);
    const float lo = std::min(std::min(lowest[c - 1], lowest[c]), lowest[c + 1]);
    candidate[c] = static_cast<unsigned char>(((v[c] > threshold) & (v[c] >= hi)) |
                                              ((v[c] < -threshold) & (v[c] <= lo)));
  }
}

// The samples of DoG layer `layer` that are the highest (above the threshold) or the lowest
// (below minus it) of their 26 neighbours in space and scale (section 3.1), each refined and
// given its orientations.
void extrema_of_layer(const ScaleSpace& s, const SiftParameters& p, int octave, int layer,
                      float threshold, std::vector<cv::KeyPoint>* out) {
  const cv::Mat &below = s.D(octave, layer - 1), &at = s.D(octave, layer),
                &above = s.D(octave, layer + 1);
  if (at.rows <= 2 * kBorder || at.cols <= 2 * kBorder) return;
  // The three layers' extremes of rows r - 1, r and r + 1, in a ring of three; then those of the
  // three rows; mark_extrema takes those of three columns.
  std::vector<float> layers_high[3], layers_low[3];
  const int first = kBorder - 1, last = at.cols - kBorder + 1;
  const auto add_row = [&](int row) {
    std::vector<float>&hi = layers_high[row % 3], &lo = layers_low[row % 3];
    hi.resize(at.cols);
    lo.resize(at.cols);
    const float *b = below.ptr<float>(row), *a = at.ptr<float>(row), *u = above.ptr<float>(row);
    extreme_of_three<true>(b, a, u, first, last, hi.data());
    extreme_of_three<false>(b, a, u, first, last, lo.data());
  };
  add_row(kBorder - 1);
  add_row(kBorder);
  std::vector<float> highest(at.cols), lowest(at.cols);
  std::vector<unsigned char> candidate(at.cols);
  for (int r = kBorder; r < at.rows - kBorder; ++r) {
    add_row(r + 1);
    extreme_of_three<true>(layers_high[0].data(), layers_high[1].data(), layers_high[2].data(),
                           first, last, highest.data());
    extreme_of_three<false>(layers_low[0].data(), layers_low[1].data(), layers_low[2].data(), first,
                            last, lowest.data());
    mark_extrema(at.ptr<float>(r), highest.data(), lowest.data(), threshold, kBorder,
                 at.cols - kBorder, candidate.data());
    for (int c = kBorder; c < at.cols - kBorder; ++c) {
      if (!candidate[c]) continue;
      int l = layer, r1 = r, c1 = c;
      cv::KeyPoint keypoint;
      if (refine_extremum(s, p, octave, l, r1, c1, &keypoint)) {
        add_oriented(s, octave, l, cv::Point(c1, r1), keypoint, out);
      }
    }
  }
}

// The columns j of row i of a descriptor window whose rotated cell coordinates can fall inside
// (-1, d): a slab a j + b in (-1, d) for each of the two, widened by a sample so that the exact
// test of every sample decides.
void slab(float a, float b, int* first, int* last) {
  constexpr float lo = -1, hi = kWidth;
  if (std::abs(a) < 1e-12f) {
    if (!(b > lo - 1 && b < hi + 1)) *last = *first - 1;
    return;
  }
  // Clamped far beyond any window (radius <= the image's diagonal) so that the casts are defined.
  constexpr float kFar = 1 << 24;
  float j0 = std::clamp((lo - b) / a, -kFar, kFar), j1 = std::clamp((hi - b) / a, -kFar, kFar);
  if (j0 > j1) std::swap(j0, j1);
  *first = std::max(*first, static_cast<int>(std::floor(j0)) - 1);
  *last = std::min(*last, static_cast<int>(std::ceil(j1)) + 1);
}

// One row's samples of a descriptor window, columns j = first .. first + count - 1 of row i:
// the gradient, the rotated cell coordinates and the Gaussian weight's exponent, and whether the
// sample falls inside the 4 x 4 cells (one pass, vectorised; the outside ones are skipped later).
struct WindowSamples {
  float *dx, *dy, *weight, *row_bin, *col_bin;
  float* inside;  // 1 inside, 0 outside
};
void window_row(const cv::Mat& image, int r, int x, int i, int first, int count, float cos_t,
                float sin_t, float exp_scale, const WindowSamples& out) {
  constexpr int d = kWidth;
  gradient_row(image, r, x + first, count, out.dx, out.dy);
  const auto fi = static_cast<float>(i);
  const float fi_sin = fi * sin_t, fi_cos = fi * cos_t;
  int t = 0;
#if CV_SIMD
  constexpr int lanes = cv::v_float32::nlanes;
  const cv::v_float32 v_cos = cv::vx_setall_f32(cos_t), v_sin = cv::vx_setall_f32(sin_t);
  const cv::v_float32 v_fi_sin = cv::vx_setall_f32(fi_sin), v_fi_cos = cv::vx_setall_f32(fi_cos);
  const cv::v_float32 v_half = cv::vx_setall_f32(kHalfWidth), v_point5 = cv::vx_setall_f32(0.5f);
  const cv::v_float32 v_low = cv::vx_setall_f32(-1), v_high = cv::vx_setall_f32(d);
  const cv::v_float32 v_scale = cv::vx_setall_f32(exp_scale), v_one = cv::vx_setall_f32(1);
  int steps[lanes];
  for (int l = 0; l < lanes; ++l) steps[l] = l;
  const cv::v_int32 v_steps = cv::vx_load(steps);
  for (; t + lanes <= count; t += lanes) {
    const cv::v_float32 j = cv::v_cvt_f32(cv::vx_setall_s32(first + t) + v_steps);
    const cv::v_float32 c_rot = j * v_cos - v_fi_sin, r_rot = j * v_sin + v_fi_cos;
    const cv::v_float32 rbin = r_rot + v_half - v_point5, cbin = c_rot + v_half - v_point5;
    const cv::v_float32 in = (rbin > v_low) & (rbin < v_high) & (cbin > v_low) & (cbin < v_high);
    cv::v_store(out.inside + t, v_one & in);
    cv::v_store(out.row_bin + t, rbin);
    cv::v_store(out.col_bin + t, cbin);
    cv::v_store(out.weight + t, (c_rot * c_rot + r_rot * r_rot) * v_scale);
  }
#endif
  for (; t < count; ++t) {
    const auto j = static_cast<float>(first + t);
    const float c_rot = j * cos_t - fi_sin, r_rot = j * sin_t + fi_cos;
    const float rbin = r_rot + kHalfWidth - 0.5f, cbin = c_rot + kHalfWidth - 0.5f;
    out.inside[t] = ((rbin > -1) & (rbin < d) & (cbin > -1) & (cbin < d)) ? 1.f : 0.f;
    out.row_bin[t] = rbin;
    out.col_bin[t] = cbin;
    out.weight[t] = (c_rot * c_rot + r_rot * r_rot) * exp_scale;
  }
}

// The descriptor's histograms with a cell of margin on each side and two orientations of
// wrap-around: (d + 2) x (d + 2) x (n + 2).
constexpr int kHistogramSize = (kWidth + 2) * (kWidth + 2) * (kBins + 2);

struct Samples {
  const float *row_bin, *col_bin, *angle, *magnitude, *weight, *inside;
};

// One sample's trilinear share of `mag` among the 8 histogram bins around (rbin, cbin, obin),
// each a whole bin index (the lowest, idx) and the fractions towards the next.
struct Spread {
  int idx;
  float share[8];  // the bins idx + offsets[0..7]
};
constexpr int kSpreadOffsets[8] = {0,
                                   1,
                                   kBins + 2,
                                   kBins + 3,
                                   (kWidth + 2) * (kBins + 2),
                                   (kWidth + 2) * (kBins + 2) + 1,
                                   (kWidth + 3) * (kBins + 2),
                                   (kWidth + 3) * (kBins + 2) + 1};

void add_spread(const Spread& s, float* hist) {
  for (int b = 0; b < 8; ++b) hist[s.idx + kSpreadOffsets[b]] += s.share[b];
}

Spread spread(float rbin, float cbin, float obin, float mag) {
  constexpr int d = kWidth, n = kBins;
  const int r0 = cvFloor(rbin), c0 = cvFloor(cbin);
  int o0 = cvFloor(obin);
  rbin -= static_cast<float>(r0);
  cbin -= static_cast<float>(c0);
  obin -= static_cast<float>(o0);
  if (o0 < 0) o0 += n;
  if (o0 >= n) o0 -= n;
  Spread s{};
  const float v_r1 = mag * rbin, v_r0 = mag - v_r1;
  const float v_rc11 = v_r1 * cbin, v_rc10 = v_r1 - v_rc11;
  const float v_rc01 = v_r0 * cbin, v_rc00 = v_r0 - v_rc01;
  s.share[7] = v_rc11 * obin, s.share[6] = v_rc11 - s.share[7];
  s.share[5] = v_rc10 * obin, s.share[4] = v_rc10 - s.share[5];
  s.share[3] = v_rc01 * obin, s.share[2] = v_rc01 - s.share[3];
  s.share[1] = v_rc00 * obin, s.share[0] = v_rc00 - s.share[1];
  s.idx = ((r0 + 1) * (d + 2) + c0 + 1) * (n + 2) + o0;
  return s;
}

// Every sample inside the cells added to the histograms in order (so the sums are the same
// whatever the vector width): the shares computed several samples at a time, as spread() does,
// then added one sample after the other. A sample outside the cells adds nothing.
void accumulate(const Samples& in, int count, float ori, float* hist) {
  const float bins_per_degree = kBins / 360.f;
  int m = 0;
#if CV_SIMD
  constexpr int lanes = cv::v_float32::nlanes;
  const cv::v_float32 v_ori = cv::vx_setall_f32(ori), v_per = cv::vx_setall_f32(bins_per_degree);
  const cv::v_float32 v_zero = cv::vx_setzero_f32();
  const cv::v_int32 v_n = cv::vx_setall_s32(kBins), v_one = cv::vx_setall_s32(1);
  const cv::v_int32 v_d2 = cv::vx_setall_s32(kWidth + 2), v_n2 = cv::vx_setall_s32(kBins + 2);
  for (; m + lanes <= count; m += lanes) {
    const cv::v_float32 inside = cv::vx_load(in.inside + m) != v_zero;
    cv::v_float32 rbin = cv::v_select(inside, cv::vx_load(in.row_bin + m), v_zero);
    cv::v_float32 cbin = cv::v_select(inside, cv::vx_load(in.col_bin + m), v_zero);
    cv::v_float32 obin = (cv::vx_load(in.angle + m) - v_ori) * v_per;
    const cv::v_float32 mag =
        cv::v_select(inside, cv::vx_load(in.magnitude + m) * cv::vx_load(in.weight + m), v_zero);
    const cv::v_int32 r0 = cv::v_floor(rbin), c0 = cv::v_floor(cbin);
    cv::v_int32 o0 = cv::v_floor(obin);
    rbin = rbin - cv::v_cvt_f32(r0);
    cbin = cbin - cv::v_cvt_f32(c0);
    obin = obin - cv::v_cvt_f32(o0);
    o0 = cv::v_select(o0 < cv::vx_setzero_s32(), o0 + v_n, o0);
    o0 = cv::v_select(o0 >= v_n, o0 - v_n, o0);
    const cv::v_float32 v_r1 = mag * rbin, v_r0 = mag - v_r1;
    const cv::v_float32 v_rc11 = v_r1 * cbin, v_rc10 = v_r1 - v_rc11;
    const cv::v_float32 v_rc01 = v_r0 * cbin, v_rc00 = v_r0 - v_rc01;
    // Shares 2b and 2b + 1 go to two neighbouring orientation bins: each pair is added as one
    // 64-bit value (each bin still receives its samples in order).
    const cv::v_float32 s7 = v_rc11 * obin, s5 = v_rc10 * obin, s3 = v_rc01 * obin,
                        s1 = v_rc00 * obin;
    float pairs[4][2 * lanes];
    const auto store_pairs = [&](float* out, const cv::v_float32& even, const cv::v_float32& odd) {
      cv::v_float32 low, high;
      cv::v_zip(even, odd, low, high);
      cv::v_store(out, low);
      cv::v_store(out + lanes, high);
    };
    store_pairs(pairs[0], v_rc00 - s1, s1);
    store_pairs(pairs[1], v_rc01 - s3, s3);
    store_pairs(pairs[2], v_rc10 - s5, s5);
    store_pairs(pairs[3], v_rc11 - s7, s7);
    int idx[lanes];
    cv::v_store(idx, ((r0 + v_one) * v_d2 + c0 + v_one) * v_n2 + o0);
    for (int l = 0; l < lanes; ++l) {
      for (int b = 0; b < 4; ++b) {
        float* bins = hist + idx[l] + kSpreadOffsets[static_cast<std::size_t>(2 * b)];
        cv::v_store_low(bins, cv::v_load_low(bins) +
                                  cv::v_load_low(pairs[b] + static_cast<std::ptrdiff_t>(2 * l)));
      }
    }
  }
#endif
  for (; m < count; ++m) {
    if (in.inside[m] == 0) continue;
    add_spread(spread(in.row_bin[m], in.col_bin[m], (in.angle[m] - ori) * bins_per_degree,
                      in.magnitude[m] * in.weight[m]),
               hist);
  }
}

// The descriptor of section 6.1 at (ptf, ori degrees, scale scl in octave pixels) of a Gaussian
// image: 4 x 4 cells of 3 scl, 8 orientations, each sample spread by trilinear interpolation
// with a Gaussian weight of half the window; normalised, clipped at 0.2, normalised again and
// scaled to whole numbers 0..255.
void describe(const cv::Mat& image, cv::Point2f ptf, float ori, float scl, float* out) {
  constexpr int d = kWidth, n = kBins;
  const cv::Point pt(cvRound(ptf.x), cvRound(ptf.y));
  float cos_t = cosf(ori * static_cast<float>(CV_PI / 180));
  float sin_t = sinf(ori * static_cast<float>(CV_PI / 180));
  const float exp_scale = -1.f / (d * d * 0.5f);
  const float cell = kCellScale * scl;
  int radius = cvRound(cell * 1.4142135623730951f * (d + 1) * 0.5f);
  radius =
      std::min(radius, static_cast<int>(std::sqrt(static_cast<double>(image.cols) * image.cols +
                                                  static_cast<double>(image.rows) * image.rows)));
  cos_t /= cell;
  sin_t /= cell;
  const std::size_t side = 2 * static_cast<std::size_t>(radius) + 1;
  thread_local std::vector<float> X, Y, W, row_bin, col_bin, angle, magnitude;
  thread_local std::vector<float> inside;
  for (auto* v : {&X, &Y, &W, &row_bin, &col_bin, &angle, &magnitude}) v->resize(side * side);
  inside.resize(side * side);
  int k = 0;
  for (int i = -radius; i <= radius; ++i) {
    const int r = pt.y + i;
    if (r <= 0 || r >= image.rows - 1) continue;
    int first = std::max(-radius, 1 - pt.x), last = std::min(radius, image.cols - 2 - pt.x);
    slab(sin_t, static_cast<float>(i) * cos_t + kHalfWidth - 0.5f, &first, &last);
    slab(cos_t, -static_cast<float>(i) * sin_t + kHalfWidth - 0.5f, &first, &last);
    if (last < first) continue;
    window_row(image, r, pt.x, i, first, last - first + 1, cos_t, sin_t, exp_scale,
               WindowSamples{X.data() + k, Y.data() + k, W.data() + k, row_bin.data() + k,
                             col_bin.data() + k, inside.data() + k});
    k += last - first + 1;
  }
  cv::hal::fastAtan2(Y.data(), X.data(), angle.data(), k, true);
  cv::hal::magnitude32f(X.data(), Y.data(), magnitude.data(), k);
  cv::hal::exp32f(W.data(), W.data(), k);
  float hist[kHistogramSize] = {};
  accumulate(Samples{row_bin.data(), col_bin.data(), angle.data(), magnitude.data(), W.data(),
                     inside.data()},
             k, ori, hist);
  float raw[kDescriptorSize];
  for (int i = 0; i < d; ++i) {
    for (int j = 0; j < d; ++j) {
      const int idx = ((i + 1) * (d + 2) + (j + 1)) * (n + 2);
      hist[idx] += hist[idx + n];  // orientations wrap around
      hist[idx + 1] += hist[idx + n + 1];
      for (int o = 0; o < n; ++o) raw[(i * d + j) * n + o] = hist[idx + o];
    }
  }
  float norm2 = 0;
  for (float v : raw) norm2 += v * v;
  const float clip = std::sqrt(norm2) * kClip;
  norm2 = 0;
  for (float& v : raw) {
    v = std::min(v, clip);
    norm2 += v * v;
  }
  const float to_byte = kToByte / std::max(std::sqrt(norm2), FLT_EPSILON);
  for (int m = 0; m < kDescriptorSize; ++m) out[m] = cv::saturate_cast<uchar>(raw[m] * to_byte);
}

}  // namespace

std::string SiftParameters::invalid_reason() const {
  if (max_features < 0) return "max_features must be >= 0";
  if (octave_layers < 1 || octave_layers > 8) return "octave_layers must be in [1, 8]";
  if (!(contrast_threshold >= 0 && contrast_threshold < 1)) {
    return "contrast_threshold must be in [0, 1)";
  }
  if (!(edge_threshold > 0)) return "edge_threshold must be > 0";
  if (!(sigma > 0 && sigma < 16)) return "sigma must be in (0, 16)";
  return "";
}

SiftFeatures detect_sift(const cv::Mat& gray, const cv::Mat& mask, const SiftParameters& p) {
  if (const std::string why = p.invalid_reason(); !why.empty()) {
    throw std::invalid_argument("detect_sift: " + why);
  }
  if (gray.type() != CV_8UC1 ||
      (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != gray.size()))) {
    throw std::invalid_argument(
        "detect_sift: the image must be 8-bit grey, the mask empty or 8-bit of its size");
  }
  SiftFeatures f;
  const int smallest = p.first_octave_at_resolution ? 4 : 2;
  if (std::min(gray.cols, gray.rows) < smallest) return f;
  const ScaleSpace s = scale_space(first_image(gray, p), p);
  const auto threshold =
      static_cast<float>(cvFloor(0.5 * p.contrast_threshold / p.octave_layers * 255));
  for (int o = 0; o < s.octaves; ++o) {
    for (int i = 1; i <= s.layers; ++i) extrema_of_layer(s, p, o, i, threshold, &f.keypoints);
  }
  cv::KeyPointsFilter::removeDuplicatedSorted(f.keypoints);
  if (p.max_features > 0) cv::KeyPointsFilter::retainBest(f.keypoints, p.max_features);
  // Octave 0 is the first image's: the input's resolution, or twice it.
  const float to_input = p.first_octave_at_resolution ? 1.f : 0.5f;
  const int first_octave = p.first_octave_at_resolution ? 0 : -1;
  for (cv::KeyPoint& k : f.keypoints) {
    k.pt *= to_input;
    k.size *= to_input;
    k.octave = (k.octave & ~255) | ((k.octave + first_octave) & 255);
  }
  if (!mask.empty()) cv::KeyPointsFilter::runByPixelsMask(f.keypoints, mask);
  f.descriptors.create(static_cast<int>(f.keypoints.size()), kDescriptorSize, CV_32F);
  for (std::size_t i = 0; i < f.keypoints.size(); ++i) {
    const cv::KeyPoint& k = f.keypoints[i];
    const int byte = k.octave & 255;  // the octave as a signed byte, the layer above it
    const int octave = (byte < 128 ? byte : (-128 | byte)) - first_octave;
    const int layer = (k.octave >> 8) & 255;
    const float to_octave = 1.f / (to_input * static_cast<float>(1 << octave));
    float angle = 360.f - k.angle;
    if (std::abs(angle - 360.f) < FLT_EPSILON) angle = 0.f;
    describe(s.L(octave, layer), k.pt * to_octave, angle, k.size * to_octave * 0.5f,
             f.descriptors.ptr<float>(static_cast<int>(i)));
  }
  return f;
}

}  // namespace omni3d
