#include "omni3d/sim/texture.h"

#include <algorithm>
#include <cmath>

namespace omni3d::sim {

double board_reflectance(const CheckerboardPattern& p, double x, double y) {
  const double fx = std::floor(x / p.square) + 1.0;  // square column, 0 .. inner_cols
  const double fy = std::floor(y / p.square) + 1.0;
  if (fx < 0 || fy < 0 || fx > p.inner_cols || fy > p.inner_rows) return p.light;  // margin
  const long sum = static_cast<long>(fx) + static_cast<long>(fy);
  return sum % 2 == 0 ? p.dark : p.light;
}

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

// hash_uniform(seed, i, j) and (seed, i, j + 1) given mixed = mix64(seed).
inline void lattice_pair(std::uint64_t mixed, std::int64_t i, std::int64_t j, double* at_j,
                         double* at_j1) {
  const std::uint64_t hi = mix64(mixed ^ static_cast<std::uint64_t>(i));
  *at_j = unit_from_hash(mix64(hi ^ static_cast<std::uint64_t>(j)));
  *at_j1 = unit_from_hash(mix64(hi ^ static_cast<std::uint64_t>(j + 1)));
}

// The four lattice values around the last cell looked up, per octave and thread: neighbouring
// samples mostly fall in the same cell. Keyed by the values' inputs (mixed seed, cell), so it
// returns exactly what the hashes give.
struct LatticeCell {
  std::uint64_t mixed = 0;
  std::int64_t i = 0, j = 0;
  bool filled = false;
  double v00 = 0, v10 = 0, v01 = 0, v11 = 0;
};
constexpr int kCachedOctaves = 12;  // the loader's maximum
thread_local LatticeCell lattice_cache[kCachedOctaves];

void lattice_cell(int octave, std::uint64_t mixed, std::int64_t i, std::int64_t j,
                  LatticeCell* out) {
  LatticeCell* cell = octave < kCachedOctaves ? &lattice_cache[octave] : out;
  if (!(cell->filled && cell->mixed == mixed && cell->i == i && cell->j == j)) {
    lattice_pair(mixed, i, j, &cell->v00, &cell->v01);
    lattice_pair(mixed, i + 1, j, &cell->v10, &cell->v11);
    cell->mixed = mixed;
    cell->i = i;
    cell->j = j;
    cell->filled = true;
  }
  if (cell != out) *out = *cell;
}

double value_noise(const ValueNoiseTexture& n, const std::vector<std::uint64_t>& mixed_seeds,
                   double s, double t) {
  double sum = 0.0, amplitude = 1.0, total = 0.0;
  // Octave k has the lattice spacing feature_size / 2^k. Scaling by a power of two is exact, so
  // (s / feature_size) * 2^k has the same bits as s / (feature_size / 2^k): one division.
  const double s0 = s / n.feature_size, t0 = t / n.feature_size;
  double scale = 1.0;
  for (int octave = 0; octave < n.octaves; ++octave) {
    const double u = s0 * scale, v = t0 * scale;
    const double iu = std::floor(u), iv = std::floor(v);
    const auto i = static_cast<std::int64_t>(iu), j = static_cast<std::int64_t>(iv);
    const double wu = smooth(u - iu), wv = smooth(v - iv);
    LatticeCell c;  // hash_uniform(seed of the octave, lattice corner)
    lattice_cell(octave, mixed_seeds[octave], i, j, &c);
    const double v00 = c.v00, v10 = c.v10, v01 = c.v01, v11 = c.v11;
    const double value = (v00 * (1 - wu) + v10 * wu) * (1 - wv) + (v01 * (1 - wu) + v11 * wu) * wv;
    sum += amplitude * (2.0 * value - 1.0);
    total += amplitude;
    amplitude *= 0.5;
    scale *= 2.0;
  }
  return std::clamp(n.mean + 0.5 * n.contrast * sum / total, 0.0, 1.0);
}

double bricks(const BrickTexture& b, double s, double t) {
  const double row = std::floor(t / b.brick_height);
  const double shifted = s + (static_cast<long>(row) % 2 != 0 ? 0.5 * b.brick_width : 0.0);
  const double col = std::floor(shifted / b.brick_width);
  const double ls = shifted - col * b.brick_width, lt = t - row * b.brick_height;
  if (ls < b.mortar || lt < b.mortar) return b.mortar_value;
  const double offset = b.variation * (2.0 * hash_uniform(b.seed, static_cast<std::int64_t>(col),
                                                          static_cast<std::int64_t>(row)) -
                                       1.0);
  return std::clamp(b.brick_value + offset, 0.0, 1.0);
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

}  // namespace

TextureSampler::TextureSampler(const Texture& texture) : texture_(&texture) {
  if (const auto* noise = std::get_if<ValueNoiseTexture>(&texture)) {
    octave_seeds_ = octave_seeds(*noise);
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
  if (const auto* c = std::get_if<ConstantTexture>(texture_)) return c->value;
  if (const auto* n = std::get_if<ValueNoiseTexture>(texture_)) {
    return value_noise(*n, octave_seeds_, s, t);
  }
  if (const auto* b = std::get_if<BrickTexture>(texture_)) return bricks(*b, s, t);
  if (const auto* img = std::get_if<ImageTexture>(texture_)) return image_lookup(*img, s, t);
  const auto& poster = std::get<PosterTexture>(*texture_);
  for (auto it = shapes_.rbegin(); it != shapes_.rend(); ++it) {
    const double ds = s - it->cs, dt = t - it->ct;
    if (ds * ds + dt * dt > it->bound2) continue;
    const double c = it->cos_angle, sn = it->sin_angle;
    const double x = c * ds + sn * dt, y = -sn * ds + c * dt;  // shape frame
    const double h = 0.5 * it->size;
    bool inside = false;
    if (it->kind == 0) {
      inside = x * x + y * y <= h * h;
    } else if (it->kind == 1) {
      inside = std::abs(x) <= h && std::abs(y) <= 0.6 * h;
    } else {
      // Isosceles triangle: apex at (0, h), base at y = -h.
      inside = y >= -h && y <= h && std::abs(x) <= 0.5 * (h - y);
    }
    if (inside) return it->value;
  }
  return poster.background;
}

}  // namespace omni3d::sim
