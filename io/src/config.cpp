#include "omni3d/io/config.h"

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "omni3d/io/enum_names.h"
#include "omni3d/io/limits.h"
#include "yaml_structure.h"

namespace omni3d {

struct ConfigNode::Impl {
  YAML::Node node;
};

struct ConfigNode::Overrides {
  std::map<std::string, ConfigNode> by_path;  // full key path -> the node read instead
};

// yaml-cpp's nodes are not safe to read from two threads at once (a read caches a sequence's size
// and a node's type in the tree), and the variants of a sweep, which run on several threads, read
// one document and mark its keys: every access to the tree or to used_key_positions holds `mutex`.
// Recursive because the reads call one another; never held while another document's is taken.
struct ConfigNode::Document {
  std::string file;
  std::recursive_mutex mutex;
  std::set<int> used_key_positions;  // YAML::Mark::pos of every key node that was read
};

namespace {

int line_of(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// The value of `key` in a mapping, or an invalid node; never adds the key (unlike operator[]).
YAML::Node child_by_key(const YAML::Node& map, const std::string& key) {
  if (map.IsMap()) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (it->first.as<std::string>() == key) return it->second;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

// The node at a dotted key below `node`, its full key path in *path; an invalid node, and in
// *missing the first part that is absent (relative to `node`), when there is none.
YAML::Node node_at_dotted_key(const YAML::Node& node, const std::string& dotted_key,
                              std::string* path, std::string* missing) {
  const std::string base = *path;
  YAML::Node at;
  at.reset(node);  // rebinds; operator= would write into the document
  std::stringstream parts(dotted_key);
  std::string part;
  while (std::getline(parts, part, '.')) {
    const YAML::Node child = child_by_key(at, part);
    *path = child_path(*path, part);
    if (!child) {
      *missing = path->substr(base.empty() ? 0 : base.size() + 1);
      return child;
    }
    at.reset(child);
  }
  return at;
}

}  // namespace

ConfigNode::ConfigNode(std::shared_ptr<Document> doc, std::shared_ptr<Impl> node, std::string path,
                       std::shared_ptr<const Overrides> overrides)
    : doc_(std::move(doc)),
      node_(std::move(node)),
      path_(std::move(path)),
      overrides_(std::move(overrides)) {}

ConfigNode ConfigNode::parse(const std::string& text, const std::string& name) {
  auto doc = std::make_shared<Document>();
  doc->file = name;
  try {
    detail::check_yaml_structure(text, name);  // before yaml-cpp builds (and we walk) the tree
    auto impl = std::make_shared<Impl>(Impl{YAML::Load(text)});
    return ConfigNode(doc, impl, "");
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "malformed YAML: " + e.msg);
  }
}

ConfigNode ConfigNode::load(const std::filesystem::path& file) {
  ConfigNode root = parse(read_input_file(file, limits::kMaxTextFileBytes), file.string());
  if (root.is_null()) throw InputError(file.string(), 0, "", "file is empty");
  return root;
}

bool ConfigNode::is_map() const {
  const std::lock_guard lock(doc_->mutex);
  return node_->node.IsMap();
}
bool ConfigNode::is_sequence() const {
  const std::lock_guard lock(doc_->mutex);
  return node_->node.IsSequence();
}
bool ConfigNode::is_scalar() const {
  const std::lock_guard lock(doc_->mutex);
  return node_->node.IsScalar();
}
bool ConfigNode::is_null() const {
  const std::lock_guard lock(doc_->mutex);
  return !node_->node.IsDefined() || node_->node.IsNull();
}

const std::string& ConfigNode::file() const { return doc_->file; }
int ConfigNode::line() const {
  const std::lock_guard lock(doc_->mutex);
  return line_of(node_->node);
}

InputError ConfigNode::error(const std::string& message) const {
  return InputError(doc_->file, line(), path_, message);
}

std::optional<ConfigNode> ConfigNode::find(const std::string& key) const {
  return child(key, /*mark_used=*/true);
}

std::optional<ConfigNode> ConfigNode::child(const std::string& key, bool mark_used) const {
  const std::lock_guard lock(doc_->mutex);
  if (!is_map()) throw error("expected a mapping with key '" + key + "'");
  for (auto it = node_->node.begin(); it != node_->node.end(); ++it) {
    if (it->first.as<std::string>() == key) {
      if (mark_used) doc_->used_key_positions.insert(it->first.Mark().pos);
      const std::string path = child_path(path_, key);
      if (overrides_) {
        const auto replaced = overrides_->by_path.find(path);
        if (replaced != overrides_->by_path.end()) return replaced->second;
      }
      return ConfigNode(doc_, std::make_shared<Impl>(Impl{it->second}), path, overrides_);
    }
  }
  return std::nullopt;
}

ConfigNode ConfigNode::at(const std::string& key) const {
  std::optional<ConfigNode> child = find(key);
  if (!child) {
    throw InputError(doc_->file, line(), child_path(path_, key), "required key is missing");
  }
  return *child;
}

bool ConfigNode::has(const std::string& key) const {
  const std::lock_guard lock(doc_->mutex);
  if (!is_map()) return false;
  for (auto it = node_->node.begin(); it != node_->node.end(); ++it) {
    if (it->first.as<std::string>() == key) return true;
  }
  return false;
}

std::vector<std::string> ConfigNode::keys() const {
  const std::lock_guard lock(doc_->mutex);
  std::vector<std::string> out;
  if (!is_map()) return out;
  for (auto it = node_->node.begin(); it != node_->node.end(); ++it) {
    out.push_back(it->first.as<std::string>());
  }
  return out;
}

int ConfigNode::key_line(const std::string& key) const {
  const std::lock_guard lock(doc_->mutex);
  if (!is_map()) return 0;
  for (auto it = node_->node.begin(); it != node_->node.end(); ++it) {
    if (it->first.as<std::string>() == key) return line_of(it->first);
  }
  return 0;
}

std::vector<ConfigNode> ConfigNode::items() const {
  const std::lock_guard lock(doc_->mutex);
  if (!is_sequence()) throw error("expected a sequence");
  std::vector<ConfigNode> out;
  for (size_t i = 0; i < node_->node.size(); ++i) {
    out.push_back(ConfigNode(doc_, std::make_shared<Impl>(Impl{node_->node[i]}),
                             path_ + "[" + std::to_string(i) + "]", overrides_));
  }
  return out;
}

size_t ConfigNode::size() const {
  const std::lock_guard lock(doc_->mutex);
  return node_->node.size();
}

double ConfigNode::as_double(double min, double max) const {
  const std::lock_guard lock(doc_->mutex);
  if (!is_scalar()) throw error("expected a number");
  double value = 0.0;
  try {
    value = node_->node.as<double>();
  } catch (const YAML::Exception&) {
    throw error("expected a number, got '" + node_->node.Scalar() + "'");
  }
  if (!std::isfinite(value)) throw error("must be finite, got '" + node_->node.Scalar() + "'");
  if (value < min || value > max) {
    std::ostringstream msg;
    msg << "must be in [" << min << ", " << max << "], got " << value;
    throw error(msg.str());
  }
  return value;
}

int ConfigNode::as_int(int min, int max) const {
  const std::lock_guard lock(doc_->mutex);
  if (!is_scalar()) throw error("expected an integer");
  long long value = 0;
  try {
    value = node_->node.as<long long>();
  } catch (const YAML::Exception&) {
    throw error("expected an integer, got '" + node_->node.Scalar() + "'");
  }
  if (value < min || value > max) {
    throw error("must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                std::to_string(value));
  }
  return static_cast<int>(value);
}

std::string ConfigNode::as_string() const {
  const std::lock_guard lock(doc_->mutex);
  if (!is_scalar()) throw error("expected a string");
  return node_->node.Scalar();
}

bool ConfigNode::as_bool() const {
  const std::lock_guard lock(doc_->mutex);
  if (!is_scalar()) throw error("expected true or false");
  try {
    return node_->node.as<bool>();
  } catch (const YAML::Exception&) {
    throw error("expected true or false, got '" + node_->node.Scalar() + "'");
  }
}

std::vector<double> ConfigNode::as_doubles(int expected_size, double min, double max) const {
  if (!is_sequence()) throw error("expected a list of numbers");
  if (expected_size >= 0 && static_cast<int>(size()) != expected_size) {
    throw error("expected " + std::to_string(expected_size) + " numbers, got " +
                std::to_string(size()));
  }
  std::vector<double> out;
  for (const ConfigNode& item : items()) out.push_back(item.as_double(min, max));
  return out;
}

std::string ConfigNode::as_choice(const std::vector<std::string>& choices) const {
  std::string value = as_string();
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  throw error(unknown_choice("value", value, choices));
}

template <>
double ConfigNode::get_or<double>(const std::string& key, const double& fallback) const {
  auto child = find(key);
  return child ? child->as_double() : fallback;
}
template <>
int ConfigNode::get_or<int>(const std::string& key, const int& fallback) const {
  auto child = find(key);
  return child ? child->as_int() : fallback;
}
template <>
bool ConfigNode::get_or<bool>(const std::string& key, const bool& fallback) const {
  auto child = find(key);
  return child ? child->as_bool() : fallback;
}
template <>
std::string ConfigNode::get_or<std::string>(const std::string& key,
                                            const std::string& fallback) const {
  auto child = find(key);
  return child ? child->as_string() : fallback;
}

void ConfigNode::check_all_used() const {
  const std::lock_guard lock(doc_->mutex);
  if (is_sequence()) {
    for (const ConfigNode& item : items()) item.check_all_used();
    return;
  }
  if (!is_map()) return;
  std::string read_here;
  for (auto it = node_->node.begin(); it != node_->node.end(); ++it) {
    if (doc_->used_key_positions.count(it->first.Mark().pos)) {
      read_here += (read_here.empty() ? "" : ", ") + it->first.as<std::string>();
    }
  }
  for (auto it = node_->node.begin(); it != node_->node.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (!doc_->used_key_positions.count(it->first.Mark().pos)) {
      throw InputError(
          doc_->file, line_of(it->first), child_path(path_, key),
          "unknown key" + (read_here.empty() ? std::string() : " (known here: " + read_here + ")"));
    }
    ConfigNode(doc_, std::make_shared<Impl>(Impl{it->second}), child_path(path_, key))
        .check_all_used();
  }
}

ConfigNode ConfigNode::with_overrides(
    const std::vector<std::pair<std::string, ConfigNode>>& dotted_key_values) const {
  auto overrides = std::make_shared<Overrides>();
  if (overrides_) *overrides = *overrides_;
  for (const auto& [dotted_key, value] : dotted_key_values) {
    std::string path = path_, missing;
    {
      const std::lock_guard lock(doc_->mutex);
      const YAML::Node original = node_at_dotted_key(node_->node, dotted_key, &path, &missing);
      if (missing.empty()) {
        ConfigNode(doc_, std::make_shared<Impl>(Impl{original}), path).mark_all_used();
      }
    }
    if (!missing.empty()) {  // value's document has its own lock: taken after this one's
      throw value.error("sets '" + dotted_key + "', but " +
                        (path_.empty() ? std::string("the mapping") : path_) + " has no key '" +
                        missing + "'");
    }
    overrides->by_path.insert_or_assign(path, value);
  }
  return ConfigNode(doc_, node_, path_, overrides);
}

void ConfigNode::mark_all_used() const {
  const std::lock_guard lock(doc_->mutex);
  if (is_sequence()) {
    for (const ConfigNode& item : items()) item.mark_all_used();
  } else if (is_map()) {
    for (auto it = node_->node.begin(); it != node_->node.end(); ++it) {
      doc_->used_key_positions.insert(it->first.Mark().pos);
      ConfigNode(doc_, std::make_shared<Impl>(Impl{it->second}), path_).mark_all_used();
    }
  }
}

nlohmann::json ConfigNode::to_json() const {
  if (is_map()) {
    nlohmann::json out = nlohmann::json::object();
    for (const std::string& key : keys()) out[key] = child(key, /*mark_used=*/false)->to_json();
    return out;
  }
  if (is_sequence()) {
    nlohmann::json out = nlohmann::json::array();
    for (const ConfigNode& item : items()) out.push_back(item.to_json());
    return out;
  }
  return is_null() ? nlohmann::json() : nlohmann::json(as_string());
}

}  // namespace omni3d
