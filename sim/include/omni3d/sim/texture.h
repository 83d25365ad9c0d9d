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
std::uint64_t mix64(std::uint64_t x);
// Uniform in [0, 1) from a hash of the three values.
double hash_uniform(std::uint64_t seed, std::int64_t i, std::int64_t j);

// Reflectance of the checkerboard at board coordinates (x, y) (board frame, metres).
double board_reflectance(const CheckerboardPattern& pattern, double x, double y);

class TextureSampler {
 public:
  explicit TextureSampler(const Texture& texture);
  double reflectance(double s, double t) const;

 private:
  struct PosterShape {
    int kind;       // 0 disc, 1 rectangle, 2 triangle
    double cs, ct;  // centre
    double size;    // extent
    double angle;   // rotation
    double value;   // reflectance
  };
  const Texture* texture_;
  std::vector<PosterShape> shapes_;  // poster only, painted in order (later on top)
};

}  // namespace omni3d::sim
