#include "omni3d/sim/texture.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "target_clones.h"

namespace omni3d::sim {

namespace {

double smooth(double x) { return x * x * (3.0 - 2.0 * x); }

// mix64(seed) of each octave's hash_uniform(seed, i, j), hoisted out of the lookups.
std::vector<std::uint64_t> octave_seeds(const ValueNoiseTexture& n) {
  std::vector<std::uint64_t> seeds;
  seeds.reserve(static_cast<size_t>(n.octaves));
  for (int octave = 0; octave < n.octaves; ++octave) {
    seeds.push_back(mix64(n.seed * 0x100000001b3ull + static_cast<std::uint64_t>(octave)));
  }
  return seeds;
}

// The batch loops below are branch-free over the points (every test a select) so that they
// vectorise; each is compiled for AVX-512 (x86-64-v4: 64-bit multiplies and conversions in
// vectors), AVX2 and the baseline, chosen at load time. No contraction into FMA
// (-ffp-contract=off for this file), so every clone gives the bits of the scalar formula.
#define OMNI3D_TEXTURE_CLONES OMNI3D_TARGET_CLONES

// The bilinear blend of a lattice cell's corner values with smoothstep weights.
inline double blend(double v00, double v01, double v10, double v11, double wu, double wv) {
  return (v00 * (1 - wu) + v10 * wu) * (1 - wv) + (v01 * (1 - wu) + v11 * wu) * wv;
}

// One octave of value noise added to sum[k] at lattice coordinates (s, t) / feature_size (in
// `lattice_s`, `lattice_t`): lattice spacing feature_size / scale, the corner values
// hash_uniform(octave seed, i, j) with mix64(octave seed) = `mixed`, bilinear with a
// smoothstep. (s / feature_size) * 2^k has the bits of s / (feature_size / 2^k): one division
// per coordinate for all octaves.
OMNI3D_TEXTURE_CLONES void value_noise_octave(double scale, double amplitude, std::uint64_t mixed,
                                              const double* __restrict lattice_s,
                                              const double* __restrict lattice_t, int count,
                                              double* __restrict sum) {
  for (int k = 0; k < count; ++k) {
    const double u = lattice_s[k] * scale, v = lattice_t[k] * scale;
    const double iu = std::floor(u), iv = std::floor(v);
    const auto i = static_cast<std::uint64_t>(static_cast<std::int64_t>(iu));
    const auto j = static_cast<std::uint64_t>(static_cast<std::int64_t>(iv));
    const std::uint64_t hi0 = mix64(mixed ^ i), hi1 = mix64(mixed ^ (i + 1));
    const double v00 = unit_from_hash(mix64(hi0 ^ j)), v01 = unit_from_hash(mix64(hi0 ^ (j + 1)));
    const double v10 = unit_from_hash(mix64(hi1 ^ j)), v11 = unit_from_hash(mix64(hi1 ^ (j + 1)));
    sum[k] += amplitude * (2.0 * blend(v00, v01, v10, v11, smooth(u - iu), smooth(v - iv)) - 1.0);
  }
}

// The corner values of one octave over the lattice cells [i0, i0 + ni) x [j0, j0 + nj):
// table[a * nj + b] = hash_uniform(octave seed, i0 + a, j0 + b), mix64(octave seed) = `mixed`.
OMNI3D_TEXTURE_CLONES void lattice_values(std::uint64_t mixed, std::int64_t i0, int ni,
                                          std::int64_t j0, int nj, double* __restrict table) {
  for (int a = 0; a < ni; ++a) {
    const std::uint64_t hi = mix64(mixed ^ static_cast<std::uint64_t>(i0 + a));
    double* __restrict row = table + a * nj;
    for (int b = 0; b < nj; ++b) {
      row[b] = unit_from_hash(mix64(hi ^ static_cast<std::uint64_t>(j0 + b)));
    }
  }
}

// value_noise_octave with the corner values looked up in a lattice_values table of nj columns
// from cell (i0, i0) holding every point's cell and its neighbours: the same values.
OMNI3D_TEXTURE_CLONES void value_noise_octave_table(double scale, double amplitude,
                                                    const double* __restrict table, double i0,
                                                    double j0, int nj,
                                                    const double* __restrict lattice_s,
                                                    const double* __restrict lattice_t, int count,
                                                    double* __restrict sum) {
  const double columns = nj;
  for (int k = 0; k < count; ++k) {
    const double u = lattice_s[k] * scale, v = lattice_t[k] * scale;
    const double iu = std::floor(u), iv = std::floor(v);
    const int cell = static_cast<int>((iu - i0) * columns + (iv - j0));  // exact: small whole
    const double v00 = table[cell], v01 = table[cell + 1];
    const double v10 = table[cell + nj], v11 = table[cell + nj + 1];
    sum[k] += amplitude * (2.0 * blend(v00, v01, v10, v11, smooth(u - iu), smooth(v - iv)) - 1.0);
  }
}

// out[k] = in[k] / divisor.
OMNI3D_TEXTURE_CLONES void divide(const double* __restrict in, double divisor, int count,
                                  double* __restrict out) {
  for (int k = 0; k < count; ++k) out[k] = in[k] / divisor;
}

OMNI3D_TEXTURE_CLONES void scale_and_clamp(double mean, double half_contrast, double total,
                                           int count, double* __restrict value) {
  for (int k = 0; k < count; ++k) {
    value[k] = std::clamp(mean + half_contrast * value[k] / total, 0.0, 1.0);
  }
}

// The checkerboard: square column fx in [0, inner_cols] and row fy in [0, inner_rows] on the
// board (corner 0 at the origin), the light margin outside; dark where fx + fy is even.
OMNI3D_TEXTURE_CLONES void checkerboard(const CheckerboardPattern& p, const double* __restrict x,
                                        const double* __restrict y, int count,
                                        double* __restrict out) {
  const double square = p.square, dark = p.dark, light = p.light;
  const double cols = p.inner_cols, rows = p.inner_rows;
  for (int k = 0; k < count; ++k) {
    const double fx = std::floor(x[k] / square) + 1.0;
    const double fy = std::floor(y[k] / square) + 1.0;
    const bool board = (fx >= 0) & (fy >= 0) & (fx <= cols) & (fy <= rows);
    // On the board fx + fy is a whole number (at most 2 limits::kMaxBoardCornersPerSide + 2):
    // its parity in double is exact.
    const double sum = fx + fy;
    const bool even = std::floor(0.5 * sum) * 2.0 == sum;
    out[k] = board & even ? dark : light;
  }
}

// The smallest and largest of x[0, count); false when one of them is not finite. Eight running
// bounds in a vector (x[k] in lane k % 8), then those eight. With every value finite the bounds
// do not depend on the order; only the sign of a zero bound may, and the lattice cells do not
// (floor(+-0 * scale) is +-0, the cells' whole numbers and indices the same either way).
typedef double Double8 __attribute__((vector_size(64)));
typedef long long Long8 __attribute__((vector_size(64)));
OMNI3D_TEXTURE_CLONES bool lattice_bounds(const double* x, int count, double* lo, double* hi) {
  const double kInf = std::numeric_limits<double>::infinity();
  Double8 low = {kInf, kInf, kInf, kInf, kInf, kInf, kInf, kInf}, high = -low;
  Long8 bad = {0, 0, 0, 0, 0, 0, 0, 0};
  int k = 0;
  for (; k + 8 <= count; k += 8) {
    Double8 value;
    std::memcpy(&value, x + k, sizeof(value));
    low = value < low ? value : low;
    high = value > high ? value : high;
    bad |= value - value != 0.0;  // inf - inf and NaN - NaN are NaN
  }
  *lo = kInf;
  *hi = -kInf;
  bool finite = true;
  for (int j = 0; j < 8; ++j) {
    *lo = std::min(*lo, low[j]);
    *hi = std::max(*hi, high[j]);
    finite = finite && bad[j] == 0;
  }
  for (; k < count; ++k) {
    *lo = std::min(*lo, x[k]);
    *hi = std::max(*hi, x[k]);
    finite = finite && std::isfinite(x[k]);
  }
  return finite;
}

// The next octave: its amplitude halved (the total summing them), its scale doubled.
inline void continue_octave(double* amplitude, double* total, double* scale) {
  *total += *amplitude;
  *amplitude *= 0.5;
  *scale *= 2.0;
}

// Octaves summed with halving amplitudes, normalised by their total, scaled about the mean; in
// chunks whose lattice coordinates stay on the stack. A chunk's points lie close together (a
// tile's hits on one object), so an octave's corner values are hashed once per lattice cell
// of the chunk's bounding box into a table when it has fewer cells than the chunk has points
// (floor is monotonic: every point's cell and its +1 neighbours are in the box's table).
// (Tables of at most 64 values were once looked up by AVX-512 permutes, vpermt2pd, written by
// hand; they gained 3.6 % of the render's CPU on building_front, the scene with the most value
// noise, under the 10 % hand-written vector code must gain (issue 28), and were removed: the
// same bytes. `omni3d render scenes/building_front.yaml --rig designs/paper_stereo_10cm.yaml
// --trajectory scenes/trajectories/facade_drive_short.yaml --threads 1 --spp-axis 3`, three runs
// each: 5.83-5.91 s user with them, 6.01-6.16 s without.)
void value_noise(const ValueNoiseTexture& n, const std::vector<std::uint64_t>& mixed_seeds,
                 const double* s, const double* t, int count, double* out) {
  constexpr int kChunk = 512;
  double lattice_s[kChunk], lattice_t[kChunk], table[kChunk];
  for (int first = 0; first < count; first += kChunk) {
    const int m = std::min(kChunk, count - first);
    double* sum = out + first;
    divide(s + first, n.feature_size, m, lattice_s);
    divide(t + first, n.feature_size, m, lattice_t);
    double s_lo = 0, s_hi = 0, t_lo = 0, t_hi = 0;
    const bool bounded =
        lattice_bounds(lattice_s, m, &s_lo, &s_hi) && lattice_bounds(lattice_t, m, &t_lo, &t_hi);
    std::fill(sum, sum + m, 0.0);
    double amplitude = 1.0, total = 0.0, scale = 1.0;
    for (int octave = 0; octave < n.octaves; ++octave) {
      const double i0 = std::floor(s_lo * scale), j0 = std::floor(t_lo * scale);
      const double i1 = std::floor(s_hi * scale), j1 = std::floor(t_hi * scale);
      const double ni = i1 - i0 + 2, nj = j1 - j0 + 2;
      constexpr double kExact = 4503599627370496.0;  // 2^52: lattice indices exact in double
      const bool exact = std::max({-i0, -j0, i1, j1}) < kExact;
      if (bounded && exact && ni * nj <= m) {
        lattice_values(mixed_seeds[octave], static_cast<std::int64_t>(i0), static_cast<int>(ni),
                       static_cast<std::int64_t>(j0), static_cast<int>(nj), table);
        value_noise_octave_table(scale, amplitude, table, i0, j0, static_cast<int>(nj), lattice_s,
                                 lattice_t, m, sum);
      } else {
        value_noise_octave(scale, amplitude, mixed_seeds[octave], lattice_s, lattice_t, m, sum);
      }
      continue_octave(&amplitude, &total, &scale);
    }
    scale_and_clamp(n.mean, 0.5 * n.contrast, total, m, sum);
  }
}

// Running bond: odd rows shifted by half a brick; per-brick offset hash_uniform(seed, col, row)
// with mix64(seed) = `mixed`.
OMNI3D_TEXTURE_CLONES void bricks(const BrickTexture& b, std::uint64_t mixed,
                                  const double* __restrict s, const double* __restrict t, int count,
                                  double* __restrict out) {
  const double width = b.brick_width, height = b.brick_height, mortar = b.mortar;
  const double brick_value = b.brick_value, mortar_value = b.mortar_value;
  const double variation = b.variation;
  for (int k = 0; k < count; ++k) {
    const double row = std::floor(t[k] / height);
    const auto row_index = static_cast<std::int64_t>(row);
    const double shifted = s[k] + (row_index % 2 != 0 ? 0.5 * width : 0.0);
    const double col = std::floor(shifted / width);
    const auto col_index = static_cast<std::int64_t>(col);
    const double ls = shifted - col * width, lt = t[k] - row * height;
    const double uniform =
        unit_from_hash(mix64(mix64(mixed ^ static_cast<std::uint64_t>(col_index)) ^
                             static_cast<std::uint64_t>(row_index)));
    const double offset = variation * (2.0 * uniform - 1.0);
    const double brick = std::clamp(brick_value + offset, 0.0, 1.0);
    out[k] = ls < mortar || lt < mortar ? mortar_value : brick;
  }
}

double image_lookup(const ImageTexture& texture, double s, double t) {
  const cv::Mat& img = texture.image;
  // Repeat: wrap into [0, 1), then bilinear on pixel centres.
  const double u = (s / texture.width - std::floor(s / texture.width)) * img.cols - 0.5;
  const double v = (t / texture.height - std::floor(t / texture.height)) * img.rows - 0.5;
  const int i0 = static_cast<int>(std::floor(u)), j0 = static_cast<int>(std::floor(v));
  const double wu = u - i0, wv = v - j0;
  auto at = [&](int i, int j) {
    i = (i % img.cols + img.cols) % img.cols;
    j = (j % img.rows + img.rows) % img.rows;
    return static_cast<double>(img.at<float>(j, i));
  };
  return (at(i0, j0) * (1 - wu) + at(i0 + 1, j0) * wu) * (1 - wv) +
         (at(i0, j0 + 1) * (1 - wu) + at(i0 + 1, j0 + 1) * wu) * wv;
}

// Shapes painted in order over the background: a point shows the last shape that holds it.
// A shape whose bounding disc misses the points' bounding box is skipped: rounding is monotonic,
// so each point's ds^2 + dt^2 is then above bound2 too (the same bits as testing them all).
OMNI3D_TEXTURE_CLONES void paint_shapes(const PosterShape* shapes, int shape_count,
                                        double background, const double* __restrict s,
                                        const double* __restrict t, int count,
                                        double* __restrict out) {
  std::fill(out, out + count, background);
  double s_min = std::numeric_limits<double>::infinity(), s_max = -s_min, t_min = s_min,
         t_max = -s_min;
  for (int k = 0; k < count; ++k) {
    s_min = std::min(s_min, s[k]);
    s_max = std::max(s_max, s[k]);
    t_min = std::min(t_min, t[k]);
    t_max = std::max(t_max, t[k]);
  }
  for (int n = 0; n < shape_count; ++n) {
    const PosterShape& shape = shapes[n];
    const double cs = shape.cs, ct = shape.ct, bound2 = shape.bound2, value = shape.value;
    const double gap_s = std::max({s_min - cs, 0.0, cs - s_max});
    const double gap_t = std::max({t_min - ct, 0.0, ct - t_max});
    if (gap_s * gap_s + gap_t * gap_t > bound2) continue;
    const double c = shape.cos_angle, sn = shape.sin_angle;
    const double h = 0.5 * shape.size;
    const int kind = shape.kind;
    for (int k = 0; k < count; ++k) {
      const double ds = s[k] - cs, dt = t[k] - ct;
      const bool near = !(ds * ds + dt * dt > bound2);
      const double x = c * ds + sn * dt, y = -sn * ds + c * dt;  // shape frame
      const bool in_disc = x * x + y * y <= h * h;
      const bool in_rectangle = (std::abs(x) <= h) & (std::abs(y) <= 0.6 * h);
      // Isosceles triangle: apex at (0, h), base at y = -h.
      const bool in_triangle = (y >= -h) & (y <= h) & (std::abs(x) <= 0.5 * (h - y));
      const bool inside = kind == 0 ? in_disc : kind == 1 ? in_rectangle : in_triangle;
      out[k] = near & inside ? value : out[k];
    }
  }
}

}  // namespace

double board_reflectance(const CheckerboardPattern& pattern, double x, double y) {
  double value = 0.0;
  checkerboard(pattern, &x, &y, 1, &value);
  return value;
}

void board_reflectance(const CheckerboardPattern& pattern, const double* x, const double* y,
                       int count, double* out) {
  checkerboard(pattern, x, y, count, out);
}

TextureSampler::TextureSampler(const Texture& texture) : texture_(&texture) {
  if (const auto* noise = std::get_if<ValueNoiseTexture>(&texture)) {
    octave_seeds_ = octave_seeds(*noise);
  }
  if (const auto* brick = std::get_if<BrickTexture>(&texture)) {
    octave_seeds_ = {mix64(brick->seed)};
  }
  if (const auto* poster = std::get_if<PosterTexture>(&texture)) {
    for (int k = 0; k < poster->shape_count; ++k) {
      auto u = [&](int field) { return hash_uniform(poster->seed, k, field); };
      PosterShape shape{};
      shape.kind = static_cast<int>(u(0) * 3.0);
      shape.cs = u(1) * poster->extent_s;
      shape.ct = u(2) * poster->extent_t;
      shape.size = poster->min_size + u(3) * (poster->max_size - poster->min_size);
      const double angle = u(4) * M_PI;
      shape.cos_angle = std::cos(angle);
      shape.sin_angle = std::sin(angle);
      // Grey levels kept away from the background so that every shape has an edge.
      shape.value = 0.05 + 0.9 * u(5);
      if (std::abs(shape.value - poster->background) < 0.15) shape.value = 1.0 - shape.value;
      // Every point of the shape is within sqrt(2) h of its centre (h = size / 2).
      shape.bound2 = 0.5 * shape.size * shape.size * (1.0 + 1e-9);
      shapes_.push_back(shape);
    }
  }
}

double TextureSampler::reflectance(double s, double t) const {
  double value = 0.0;
  reflectance(&s, &t, 1, &value);
  return value;
}

void TextureSampler::reflectance(const double* s, const double* t, int count, double* out) const {
  if (const auto* c = std::get_if<ConstantTexture>(texture_)) {
    std::fill(out, out + count, c->value);
  } else if (const auto* n = std::get_if<ValueNoiseTexture>(texture_)) {
    value_noise(*n, octave_seeds_, s, t, count, out);
  } else if (const auto* b = std::get_if<BrickTexture>(texture_)) {
    bricks(*b, octave_seeds_[0], s, t, count, out);
  } else if (const auto* img = std::get_if<ImageTexture>(texture_)) {
    for (int k = 0; k < count; ++k) out[k] = image_lookup(*img, s[k], t[k]);
  } else {
    const auto& poster = std::get<PosterTexture>(*texture_);
    paint_shapes(shapes_.data(), static_cast<int>(shapes_.size()), poster.background, s, t, count,
                 out);
  }
}

}  // namespace omni3d::sim
