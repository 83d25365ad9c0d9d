#include "omni3d/runner/scenario.h"

#include <algorithm>
#include <set>

#include "omni3d/runner/stage.h"

namespace omni3d {
namespace fs = std::filesystem;
namespace {

bool is_simple_name(const std::string& name) {
  if (name.empty() || name.size() > 100) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

std::string simple_name(const ConfigNode& node) {
  const std::string name = node.as_string();
  if (!is_simple_name(name)) {
    throw node.error("'" + name + "' is not a valid name (letters, digits, '_' and '-' only)");
  }
  return name;
}

// Unknown keys are errors. (params are checked by the stage after it ran, so ConfigNode's
// recursive check_all_used() cannot be used on the whole scenario here.)
void reject_unknown_keys(const ConfigNode& node, const std::vector<std::string>& known) {
  if (!node.is_map()) throw node.error("expected a mapping");
  for (const std::string& key : node.keys()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string listed;
    for (const std::string& k : known) listed += (listed.empty() ? "" : ", ") + k;
    const std::string path = node.key_path().empty() ? key : node.key_path() + "." + key;
    throw InputError(node.file(), node.key_line(key), path,
                     "unknown key (known here: " + listed + ")");
  }
}

StageSpec load_stage(const ConfigNode& node, std::set<std::string>* names) {
  reject_unknown_keys(node, {"name", "type", "params"});
  const ConfigNode name_node = node.at("name");
  const std::string name = simple_name(name_node);
  if (!names->insert(name).second) throw name_node.error("duplicate stage name '" + name + "'");
  const ConfigNode type_node = node.at("type");
  const std::string type = type_node.as_string();
  if (!stage_registry().count(type)) {
    std::string known;
    for (const auto& [k, unused] : stage_registry()) known += (known.empty() ? "" : ", ") + k;
    throw type_node.error("unknown stage type '" + type + "' (known: " + known + ")");
  }
  std::optional<ConfigNode> params = node.find("params");
  if (params && !params->is_null()) {
    if (!params->is_map()) throw params->error("expected a mapping of stage parameters");
  } else {
    params = ConfigNode::parse("{}", node.file());
  }
  return StageSpec{name, type, *params};
}

CheckSpec load_check(const ConfigNode& node, const std::set<std::string>& stage_names) {
  reject_unknown_keys(node, {"metric", "max", "min", "why"});
  CheckSpec check;
  const ConfigNode metric = node.at("metric");
  check.metric = metric.as_string();
  const size_t dot = check.metric.find('.');
  if (dot == std::string::npos || dot + 1 == check.metric.size()) {
    throw metric.error("expected '<stage name>.<metric key>', got '" + check.metric + "'");
  }
  if (!stage_names.count(check.metric.substr(0, dot))) {
    throw metric.error("no stage named '" + check.metric.substr(0, dot) + "' in this scenario");
  }
  if (auto max = node.find("max")) check.max = max->as_double();
  if (auto min = node.find("min")) check.min = min->as_double();
  if (!check.max && !check.min) throw node.error("a check needs a threshold: max, min or both");
  if (check.max && check.min && *check.min > *check.max) {
    throw node.error("min is greater than max: no value can pass");
  }
  check.why = node.get_or<std::string>("why", "");
  return check;
}

}  // namespace

Scenario load_scenario(const fs::path& file) {
  const ConfigNode root = ConfigNode::load(file);
  reject_unknown_keys(root, {"name", "description", "seed", "stages", "checks"});
  Scenario scenario;
  scenario.file = file;
  scenario.name = simple_name(root.at("name"));
  scenario.description = root.get_or<std::string>("description", "");
  scenario.seed = static_cast<std::uint64_t>(root.at("seed").as_int(0));
  const ConfigNode stages = root.at("stages");
  if (!stages.is_sequence() || stages.size() == 0) throw stages.error("expected a list of stages");
  std::set<std::string> names;
  for (const ConfigNode& item : stages.items()) scenario.stages.push_back(load_stage(item, &names));
  if (auto checks = root.find("checks"); checks && !checks->is_null()) {
    if (!checks->is_sequence()) throw checks->error("expected a list of checks");
    for (const ConfigNode& item : checks->items()) {
      scenario.checks.push_back(load_check(item, names));
    }
  }
  return scenario;
}

std::vector<fs::path> expand_scenario_paths(const std::vector<std::string>& paths) {
  std::vector<fs::path> files;
  for (const std::string& arg : paths) {
    const fs::path path(arg);
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      std::vector<fs::path> found;
      for (const auto& entry : fs::directory_iterator(path)) {
        if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
          found.push_back(entry.path());
        }
      }
      if (found.empty()) throw InputError(arg, 0, "", "directory holds no *.yaml scenario");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(path, ec)) {
      files.push_back(path);
    } else {
      throw InputError(arg, 0, "", "no such scenario file or directory");
    }
  }
  return files;
}

}  // namespace omni3d
