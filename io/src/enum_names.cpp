#include "omni3d/io/enum_names.h"

namespace omni3d {

std::string expected_one_of(const std::vector<std::string>& names) {
  std::string listed;
  for (const std::string& n : names) listed += (listed.empty() ? "" : ", ") + n;
  return "expected one of: " + listed;
}

std::string unknown_choice(const std::string& what, const std::string& value,
                           const std::vector<std::string>& names) {
  return "unknown " + what + " '" + value + "' (" + expected_one_of(names) + ")";
}

}  // namespace omni3d
