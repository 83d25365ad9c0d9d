// The textures' fast evaluation (hoisted hashes, precomputed rotations, culled shapes) against
// the plain formulas they stand for: the same values, bit for bit.
#include "omni3d/sim/texture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace omni3d::sim {
namespace {

double reference_value_noise(const ValueNoiseTexture& n, double s, double t) {
  double sum = 0.0, amplitude = 1.0, total = 0.0, spacing = n.feature_size;
  for (int octave = 0; octave < n.octaves; ++octave) {
    const double u = s / spacing, v = t / spacing;
    const double iu = std::floor(u), iv = std::floor(v);
    const auto i = static_cast<std::int64_t>(iu), j = static_cast<std::int64_t>(iv);
    auto smooth = [](double x) { return x * x * (3.0 - 2.0 * x); };
    const double wu = smooth(u - iu), wv = smooth(v - iv);
    const std::uint64_t seed = n.seed * 0x100000001b3ull + static_cast<std::uint64_t>(octave);
    const double v00 = hash_uniform(seed, i, j), v10 = hash_uniform(seed, i + 1, j);
    const double v01 = hash_uniform(seed, i, j + 1), v11 = hash_uniform(seed, i + 1, j + 1);
    const double value = (v00 * (1 - wu) + v10 * wu) * (1 - wv) + (v01 * (1 - wu) + v11 * wu) * wv;
    sum += amplitude * (2.0 * value - 1.0);
    total += amplitude;
    amplitude *= 0.5;
    spacing *= 0.5;
  }
  return std::clamp(n.mean + 0.5 * n.contrast * sum / total, 0.0, 1.0);
}

double reference_poster(const PosterTexture& poster, double s, double t) {
  for (int k = poster.shape_count - 1; k >= 0; --k) {  // the last shape is on top
    auto u = [&](int field) { return hash_uniform(poster.seed, k, field); };
    const int kind = static_cast<int>(u(0) * 3.0);
    const double cs = u(1) * poster.extent_s, ct = u(2) * poster.extent_t;
    const double size = poster.min_size + u(3) * (poster.max_size - poster.min_size);
    const double angle = u(4) * M_PI;
    double value = 0.05 + 0.9 * u(5);
    if (std::abs(value - poster.background) < 0.15) value = 1.0 - value;
    const double ds = s - cs, dt = t - ct;
    const double x = std::cos(angle) * ds + std::sin(angle) * dt;
    const double y = -std::sin(angle) * ds + std::cos(angle) * dt;
    const double h = 0.5 * size;
    const bool inside = kind == 0   ? x * x + y * y <= h * h
                        : kind == 1 ? std::abs(x) <= h && std::abs(y) <= 0.6 * h
                                    : y >= -h && y <= h && std::abs(x) <= 0.5 * (h - y);
    if (inside) return value;
  }
  return poster.background;
}

double reference_bricks(const BrickTexture& b, double s, double t) {
  const double row = std::floor(t / b.brick_height);
  const double shifted = s + (static_cast<long>(row) % 2 != 0 ? 0.5 * b.brick_width : 0.0);
  const double col = std::floor(shifted / b.brick_width);
  if (shifted - col * b.brick_width < b.mortar || t - row * b.brick_height < b.mortar) {
    return b.mortar_value;
  }
  const double u =
      hash_uniform(b.seed, static_cast<std::int64_t>(col), static_cast<std::int64_t>(row));
  return std::clamp(b.brick_value + b.variation * (2.0 * u - 1.0), 0.0, 1.0);
}

// The batch form (the renderer's: one call per object and tile, loops that vectorise) against
// the plain formula at every point, for batch sizes that leave vector remainders; the points
// spread over 4 x 3 m, or clustered in 0.3 x 0.2 m or 0.04 x 0.03 m across the origin as a tile's
// hits (the value noise's per-cell table and the posters' shape culling then apply).
void expect_batch_is_formula(const Texture& texture,
                             double (*formula)(const Texture&, double, double)) {
  const TextureSampler sampler(texture);
  for (const double size : {1.0, 0.075, 0.01}) {
    for (const int count : {1, 3, 8, 17, 1000, 4099}) {
      std::vector<double> s(count), t(count), value(count);
      for (int k = 0; k < count; ++k) {
        s[k] = size * (4.0 * hash_uniform(21, k, count) - 1.0) - 0.01;
        t[k] = size * (3.0 * hash_uniform(22, k, count) - 1.0) + 0.02;
      }
      sampler.reflectance(s.data(), t.data(), count, value.data());
      for (int k = 0; k < count; ++k) {
        ASSERT_EQ(value[k], formula(texture, s[k], t[k])) << count << " " << s[k] << " " << t[k];
      }
    }
  }
}

TEST(Texture, BatchesAreThePlainFormulas) {
  ValueNoiseTexture noise;
  noise.feature_size = 0.07;
  noise.octaves = 6;
  noise.seed = 9;
  expect_batch_is_formula(noise, [](const Texture& x, double s, double t) {
    return reference_value_noise(std::get<ValueNoiseTexture>(x), s, t);
  });
  BrickTexture bricks;
  bricks.seed = 4;
  expect_batch_is_formula(bricks, [](const Texture& x, double s, double t) {
    return reference_bricks(std::get<BrickTexture>(x), s, t);
  });
  PosterTexture poster;
  poster.shape_count = 30;
  poster.extent_s = 3.0;
  poster.extent_t = 2.0;
  poster.seed = 8;
  expect_batch_is_formula(poster, [](const Texture& x, double s, double t) {
    return reference_poster(std::get<PosterTexture>(x), s, t);
  });
  expect_batch_is_formula(ConstantTexture{0.3}, [](const Texture&, double, double) { return 0.3; });
}

// The checkerboard's batch (the renderer's, per board and tile) against its formula: margin
// outside the corners' span, dark where the square's column + row is even.
TEST(Texture, BoardBatchIsThePlainFormula) {
  CheckerboardPattern pattern;
  pattern.inner_cols = 9;
  pattern.inner_rows = 6;
  pattern.square = 0.04;
  pattern.dark = 0.05;
  pattern.light = 0.95;
  const int count = 4099;
  std::vector<double> x(count), y(count), value(count);
  for (int k = 0; k < count; ++k) {
    x[k] = 0.5 * hash_uniform(31, k, 0) - 0.08;
    y[k] = 0.4 * hash_uniform(31, k, 1) - 0.08;
  }
  board_reflectance(pattern, x.data(), y.data(), count, value.data());
  int dark = 0;
  for (int k = 0; k < count; ++k) {
    const double fx = std::floor(x[k] / pattern.square) + 1.0;
    const double fy = std::floor(y[k] / pattern.square) + 1.0;
    const bool margin = fx < 0 || fy < 0 || fx > pattern.inner_cols || fy > pattern.inner_rows;
    const bool even = (static_cast<long>(fx) + static_cast<long>(fy)) % 2 == 0;
    ASSERT_EQ(value[k], !margin && even ? pattern.dark : pattern.light) << x[k] << " " << y[k];
    ASSERT_EQ(value[k], board_reflectance(pattern, x[k], y[k]));
    dark += value[k] == pattern.dark;
  }
  EXPECT_GT(dark, count / 5);  // the points cover the board, not only its margin (~28 %)
}

TEST(Texture, ValueNoiseIsThePlainFormula) {
  ValueNoiseTexture noise;
  noise.feature_size = 0.25;
  noise.octaves = 3;
  noise.seed = 5;
  const Texture texture = noise;
  const TextureSampler sampler(texture);
  for (int k = 0; k < 20000; ++k) {
    const double s = 6.0 * hash_uniform(11, k, 0) - 3.0, t = 6.0 * hash_uniform(11, k, 1) - 3.0;
    ASSERT_EQ(sampler.reflectance(s, t), reference_value_noise(noise, s, t)) << s << " " << t;
  }
  // Runs of nearby points, across cells.
  for (int k = 0; k < 20000; ++k) {
    const double s = 0.3 + 1e-4 * k, t = -0.2 + 3e-5 * k;
    ASSERT_EQ(sampler.reflectance(s, t), reference_value_noise(noise, s, t)) << s << " " << t;
  }
}

TEST(Texture, PosterIsThePlainFormula) {
  PosterTexture poster;
  poster.shape_count = 25;
  poster.min_size = 0.08;
  poster.max_size = 0.3;
  poster.seed = 3;
  poster.extent_s = 1.6;
  poster.extent_t = 1.0;
  const Texture texture = poster;
  const TextureSampler sampler(texture);
  int on_shapes = 0;
  for (int k = 0; k < 20000; ++k) {
    const double s = 1.8 * hash_uniform(12, k, 0) - 0.1, t = 1.2 * hash_uniform(12, k, 1) - 0.1;
    const double expected = reference_poster(poster, s, t);
    ASSERT_EQ(sampler.reflectance(s, t), expected) << s << " " << t;
    on_shapes += expected != poster.background;
  }
  EXPECT_GT(on_shapes, 2000);
}

}  // namespace
}  // namespace omni3d::sim
