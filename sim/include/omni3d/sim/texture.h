#pragma once
// Evaluation of the scene's textures: reflectance at surface coordinates (s, t) in metres.
// Deterministic (hash-based), no state beyond what the constructor precomputes, thread-safe.
//
//   TextureSampler sampler(material.texture);
//   double rho = material.albedo * sampler.reflectance(s, t);
#include <cstdint>
#include <vector>

#include "omni3d/sim/scene.h"

namespace omni3d::sim {

// A 64-bit mix (splitmix64's finaliser): the hash behind every procedural texture and noise.
// Inline: the renderer's inner loops call it several times per sample.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
// [0, 1) from the top 53 bits of a hash.
inline double unit_from_hash(std::uint64_t h) {
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}
// Uniform in [0, 1) from a hash of the three values:
// unit_from_hash(mix64(mix64(mix64(seed) ^ i) ^ j)). Callers that fix seed (and i) over many
// calls may hoist the inner mixes; the value is the same.
inline double hash_uniform(std::uint64_t seed, std::int64_t i, std::int64_t j) {
  return unit_from_hash(
      mix64(mix64(mix64(seed) ^ static_cast<std::uint64_t>(i)) ^ static_cast<std::uint64_t>(j)));
}

// Reflectance of the checkerboard at board coordinates (x, y) (board frame, metres).
double board_reflectance(const CheckerboardPattern& pattern, double x, double y);
// out[k] = board_reflectance(pattern, x[k], y[k]) for k < count, in a loop that vectorises.
void board_reflectance(const CheckerboardPattern& pattern, const double* x, const double* y,
                       int count, double* out);

// One shape of a poster, precomputed by TextureSampler.
struct PosterShape {
  int kind;                     // 0 disc, 1 rectangle, 2 triangle
  double cs, ct;                // centre
  double size;                  // extent
  double cos_angle, sin_angle;  // rotation
  double bound2;                // squared radius of a disc around the centre holding it
  double value;                 // reflectance
};

class TextureSampler {
 public:
  explicit TextureSampler(const Texture& texture);
  double reflectance(double s, double t) const;
  // out[k] = reflectance(s[k], t[k]) for k < count, the same bits, in loops that vectorise (the
  // renderer evaluates each object's texture once per tile this way).
  void reflectance(const double* s, const double* t, int count, double* out) const;

 private:
  const Texture* texture_;
  std::vector<PosterShape> shapes_;  // poster only, painted in order (later on top)
  // Value noise: mix64 of each octave's seed; bricks: mix64 of the seed.
  std::vector<std::uint64_t> octave_seeds_;
};

}  // namespace omni3d::sim
