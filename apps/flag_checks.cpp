#include "flag_checks.h"

#include <cmath>
#include <stdexcept>

#include "omni3d/io/error.h"

namespace omni3d::apps {
namespace {

// The number `text` holds in full, or an exception.
double parse_number(const std::string& text) {
  size_t used = 0;
  const double value = std::stod(text, &used);
  if (used != text.size()) throw std::invalid_argument("junk after the number");
  return value;
}

// "" when `text` is a finite number above `lower` (or equal to it, when `lower_allowed`).
CLI::Validator finite_above(const std::string& name, double lower, bool lower_allowed) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0;
        try {
          value = parse_number(text);
        } catch (const std::exception&) {
          return "'" + text + "' is not a number";
        }
        if (!std::isfinite(value)) return "'" + text + "' is not a finite number";
        if (value < lower || (value == lower && !lower_allowed)) {
          return "must be " + std::string(lower_allowed ? ">= " : "> ") +
                 CLI::detail::to_string(lower) + ", got " + text;
        }
        return "";
      },
      name);
}

}  // namespace

const CLI::Validator FiniteNumber = finite_above("FINITE", -HUGE_VAL, true);
const CLI::Validator FiniteNonNegative = finite_above("FINITE >= 0", 0.0, true);
const CLI::Validator FinitePositive = finite_above("FINITE > 0", 0.0, false);

Eigen::Vector2d parse_pixel_flag(const std::string& text, const std::string& flag) {
  const size_t comma = text.find(',');
  try {
    if (comma == std::string::npos) throw std::invalid_argument("no comma");
    const Eigen::Vector2d pixel(parse_number(text.substr(0, comma)),
                                parse_number(text.substr(comma + 1)));
    if (!pixel.allFinite()) throw std::invalid_argument("not finite");
    return pixel;
  } catch (const std::exception&) {
    throw FlagError(flag, "expected a pixel 'u,v' of two finite numbers, got '" + text + "'");
  }
}

}  // namespace omni3d::apps
