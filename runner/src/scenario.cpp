#include "omni3d/runner/scenario.h"

#include <algorithm>
#include <cmath>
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
  std::string name = node.as_string();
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

std::vector<std::string> simple_names(const ConfigNode& list) {
  if (!list.is_sequence()) throw list.error("expected a list of names");
  std::vector<std::string> out;
  for (const ConfigNode& item : list.items()) out.push_back(simple_name(item));
  return out;
}

std::vector<SweepVariant> load_variants(const ConfigNode& sweep);

// Every combination of the factors' variants (the first factor varies slowest): labels joined
// by '_', the keys of all factors set.
std::vector<SweepVariant> product_variants(const ConfigNode& factors) {
  if (!factors.is_sequence() || factors.size() < 2) {
    throw factors.error("expected a list of at least two factors");
  }
  using Assignments = std::vector<std::pair<std::string, ConfigNode>>;
  std::vector<std::pair<std::string, Assignments>> combinations{{"", {}}};  // label, set
  for (const ConfigNode& factor : factors.items()) {
    reject_unknown_keys(factor, {"key", "values", "labels", "variants"});
    std::vector<std::pair<std::string, Assignments>> extended;
    for (const auto& [label, set] : combinations) {
      for (const SweepVariant& v : load_variants(factor)) {
        Assignments both = set;
        for (const auto& [key, value] : v.set) {
          for (const auto& [earlier, unused] : set) {
            if (earlier == key) throw value.error("two factors of the product set '" + key + "'");
          }
          both.emplace_back(key, value);
        }
        extended.emplace_back(label.empty() ? v.label : label + "_" + v.label, std::move(both));
      }
    }
    combinations = std::move(extended);
  }
  std::vector<SweepVariant> out;  // params: filled in by load_sweep
  for (auto& [label, set] : combinations)
    out.push_back(SweepVariant{label, std::move(set), factors});
  return out;
}

// The variants of a sweep: key + values (+ labels), a list of {label, set}, or the product of
// several such factors.
std::vector<SweepVariant> load_variants(const ConfigNode& sweep) {
  std::vector<SweepVariant> variants;
  if (auto factors = sweep.find("product")) {
    if (sweep.has("key") || sweep.has("values") || sweep.has("labels") || sweep.has("variants")) {
      throw factors->error("give either a product or its factors' keys, not both");
    }
    return product_variants(*factors);
  }
  if (auto list = sweep.find("variants")) {
    if (sweep.has("key") || sweep.has("values") || sweep.has("labels")) {
      throw list->error("give either variants or key + values, not both");
    }
    if (!list->is_sequence() || list->size() == 0) throw list->error("expected a list of variants");
    for (const ConfigNode& item : list->items()) {
      reject_unknown_keys(item, {"label", "set"});
      const ConfigNode label = item.at("label");
      SweepVariant v{simple_name(label), {}, item};
      for (const SweepVariant& earlier : variants) {
        if (earlier.label == v.label) {
          throw label.error("two variants are labelled '" + v.label + "'");
        }
      }
      const ConfigNode set = item.at("set");
      if (!set.is_map() || set.keys().empty()) throw set.error("expected a mapping of params keys");
      for (const std::string& key : set.keys()) v.set.emplace_back(key, set.at(key));
      variants.push_back(std::move(v));
    }
    return variants;
  }
  const std::string key = sweep.at("key").as_string();
  const ConfigNode values = sweep.at("values");
  if (!values.is_sequence() || values.size() == 0) throw values.error("expected a list of values");
  std::vector<std::string> labels;
  if (auto given = sweep.find("labels")) {
    labels = simple_names(*given);
    if (labels.size() != values.size()) throw given->error("expected one label per value");
    for (size_t i = 0; i < labels.size(); ++i) {
      if (std::find(labels.begin(), labels.begin() + i, labels[i]) != labels.begin() + i) {
        throw given->items()[i].error("two variants are labelled '" + labels[i] + "'");
      }
    }
  }
  const std::vector<ConfigNode> items = values.items();
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string label = labels.empty() ? "v" + std::to_string(i + 1) : labels[i];
    variants.push_back(SweepVariant{label, {{key, items[i]}}, items[i]});
  }
  return variants;
}

SweepSpec load_sweep(const ConfigNode& sweep, const ConfigNode& params) {
  reject_unknown_keys(sweep, {"key", "values", "labels", "variants", "product", "table", "target"});
  SweepSpec spec;
  spec.variants = load_variants(sweep);
  if (auto target = sweep.find("target")) {
    reject_unknown_keys(*target, {"metric", "max", "min", "name"});
    SweepTarget t;
    t.metric = target->at("metric").as_string();
    t.name = target->get_or<std::string>("name", t.metric);
    if (auto max = target->find("max")) t.max = max->as_double();
    if (auto min = target->find("min")) t.min = min->as_double();
    if (!t.max && !t.min) throw target->error("a target needs max, min or both");
    spec.target = t;
  }
  for (SweepVariant& v : spec.variants) v.params = params.with_overrides(v.set);
  if (auto table = sweep.find("table")) {
    if (!table->is_sequence()) throw table->error("expected a list of metric keys");
    for (const ConfigNode& item : table->items()) spec.table_metrics.push_back(item.as_string());
  }
  return spec;
}

StageSpec load_stage(const ConfigNode& node, std::set<std::string>* names) {
  reject_unknown_keys(node, {"name", "type", "params", "sweep"});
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
  StageSpec spec{name, type, *params, std::nullopt};
  if (auto sweep = node.find("sweep")) spec.sweep = load_sweep(*sweep, *params);
  return spec;
}

BaselineTolerance load_tolerance(const ConfigNode& node) {
  reject_unknown_keys(node, {"relative", "absolute"});
  BaselineTolerance tolerance;
  if (auto relative = node.find("relative")) tolerance.relative = relative->as_double(0.0);
  if (auto absolute = node.find("absolute")) tolerance.absolute = absolute->as_double(0.0);
  if (!node.has("relative") && !node.has("absolute")) {
    throw node.error("a tolerance needs relative, absolute or both");
  }
  return tolerance;
}

CheckSpec load_check(const ConfigNode& node, const std::set<std::string>& stage_names,
                     const BaselineTolerance& default_tolerance) {
  reject_unknown_keys(node, {"metric", "max", "min", "why", "tolerance"});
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
  const auto tolerance = node.find("tolerance");
  check.tolerance = tolerance ? load_tolerance(*tolerance) : default_tolerance;
  return check;
}

}  // namespace

double BaselineTolerance::allowed(double baseline) const {
  return std::max(absolute, relative * std::abs(baseline));
}

Scenario load_scenario(const fs::path& file) {
  const ConfigNode root = ConfigNode::load(file);
  reject_unknown_keys(root,
                      {"name", "description", "seed", "stages", "baseline_tolerance", "checks"});
  Scenario scenario;
  scenario.file = file;
  scenario.name = simple_name(root.at("name"));
  scenario.description = root.get_or<std::string>("description", "");
  scenario.seed = static_cast<std::uint64_t>(root.at("seed").as_int(0));
  const ConfigNode stages = root.at("stages");
  if (!stages.is_sequence() || stages.size() == 0) throw stages.error("expected a list of stages");
  std::set<std::string> names;
  for (const ConfigNode& item : stages.items()) scenario.stages.push_back(load_stage(item, &names));
  BaselineTolerance default_tolerance;
  if (auto node = root.find("baseline_tolerance")) default_tolerance = load_tolerance(*node);
  if (auto checks = root.find("checks"); checks && !checks->is_null()) {
    if (!checks->is_sequence()) throw checks->error("expected a list of checks");
    for (const ConfigNode& item : checks->items()) {
      scenario.checks.push_back(load_check(item, names, default_tolerance));
    }
  }
  return scenario;
}

void apply_param_override(std::vector<Scenario>* scenarios, const std::string& assignment) {
  const size_t equals = assignment.find('=');
  const size_t dot = assignment.find('.');
  if (equals == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 >= equals) {
    throw FlagError("--set", "expected STAGE.KEY=VALUE, got '" + assignment + "'");
  }
  const std::string stage = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, equals - dot - 1);
  const ConfigNode value = ConfigNode::parse(assignment.substr(equals + 1), "--set " + assignment);
  bool found = false;
  for (Scenario& scenario : *scenarios) {
    bool here = false;
    for (StageSpec& spec : scenario.stages) {
      if (spec.name != stage) continue;
      here = true;
      spec.params = spec.params.with_overrides({{key, value}});
      if (!spec.sweep) continue;
      for (SweepVariant& v : spec.sweep->variants)
        v.params = v.params.with_overrides({{key, value}});
    }
    if (here) scenario.overrides.push_back(assignment);
    found = found || here;
  }
  if (!found) {
    throw FlagError("--set",
                    assignment + ": no scenario of this run has a stage named '" + stage + "'");
  }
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
