#pragma once
// An enum's names written once and read both ways: the name of a value (for files, reports and
// messages), the value of a name (flags, YAML), the list of names (CLI11's IsMember, help text)
// and one error text for a name not in the list, "unknown WHAT 'NAME' (expected one of: a, b)".
//
//   const EnumNames<FeatureType>& feature_type_names() {
//     static const EnumNames<FeatureType> names{{FeatureType::kSift, "sift"},
//                                               {FeatureType::kOrb, "orb"},
//                                               {FeatureType::kAkaze, "akaze"}};
//     return names;
//   }
//   feature_type_names().name(FeatureType::kOrb);           // "orb"
//   feature_type_names().parse("surf", "feature type");     // throws std::invalid_argument
//   feature_type_names().parse(node.at("features"));        // InputError naming file, line, key
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "omni3d/io/config.h"

namespace omni3d {

// "expected one of: a, b, c"
std::string expected_one_of(const std::vector<std::string>& names);
// "unknown WHAT 'VALUE' (expected one of: a, b, c)"
std::string unknown_choice(const std::string& what, const std::string& value,
                           const std::vector<std::string>& names);

template <typename E>
class EnumNames {
 public:
  EnumNames(std::initializer_list<std::pair<E, std::string>> entries) : entries_(entries) {}

  // The value's name; "?" for a value the table does not list.
  std::string name(E value) const {
    for (const auto& [e, n] : entries_) {
      if (e == value) return n;
    }
    return "?";
  }
  std::optional<E> find(std::string_view name) const {
    for (const auto& [e, n] : entries_) {
      if (n == name) return e;
    }
    return std::nullopt;
  }
  // The value of `name`, else std::invalid_argument with unknown_choice(what, name, ...).
  E parse(const std::string& name, const std::string& what) const {
    if (std::optional<E> e = find(name)) return *e;
    throw std::invalid_argument(unknown_choice(what, name, names()));
  }
  // The value of a YAML scalar, else ConfigNode::as_choice's InputError (file, line, key).
  E parse(const ConfigNode& node) const { return *find(node.as_choice(names())); }
  // The names in the table's order.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : entries_) out.push_back(entry.second);
    return out;
  }

 private:
  std::vector<std::pair<E, std::string>> entries_;
};

}  // namespace omni3d
