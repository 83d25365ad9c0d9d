#pragma once
// Checks of numeric flags, applied by CLI11 before any subcommand runs (a failure exits 2).
// CLI11's own NonNegativeNumber and PositiveNumber let NaN through (every comparison with NaN is
// false), so every floating-point flag uses one of these instead:
//
//   cmd->add_option("--huber", args->huber_px, "...")->check(FiniteNonNegative);
#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <string>

namespace omni3d::apps {

extern const CLI::Validator FiniteNumber;       // any finite value
extern const CLI::Validator FiniteNonNegative;  // finite and >= 0
extern const CLI::Validator FinitePositive;     // finite and > 0

// A pixel 'u,v' of finite numbers, else an InputError naming `flag`.
Eigen::Vector2d parse_pixel_flag(const std::string& text, const std::string& flag);

}  // namespace omni3d::apps
