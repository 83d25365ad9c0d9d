// Thresholds of a scenario against its metrics, and their JUnit XML.
#include <sstream>

#include "omni3d/reports/format.h"
#include "omni3d/runner/run.h"

namespace omni3d {
using nlohmann::json;
namespace {

// "<stage>.<key>[.<sub>...]" -> metrics["stages"][stage]["metrics"][key][sub]...; null if absent.
const json* find_metric(const json& metrics, const std::string& name) {
  const size_t dot = name.find('.');
  if (dot == std::string::npos || !metrics.contains("stages")) return nullptr;
  const json& stages = metrics["stages"];
  const std::string stage = name.substr(0, dot);
  if (!stages.contains(stage) || !stages[stage].contains("metrics")) return nullptr;
  const json* node = &stages[stage]["metrics"];
  size_t begin = dot + 1;
  while (true) {
    const size_t end = name.find('.', begin);
    const std::string key = name.substr(begin, end == std::string::npos ? end : end - begin);
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
    if (end == std::string::npos) return node;
    begin = end + 1;
  }
}

std::string threshold_text(const json& check) {
  std::string out;
  if (check.contains("min")) out += "min " + reports::format_cell(check["min"]);
  if (check.contains("max")) {
    out += (out.empty() ? "" : ", ") + ("max " + reports::format_cell(check["max"]));
  }
  return out;
}

}  // namespace

json evaluate_checks(const std::vector<CheckSpec>& checks, const json& metrics) {
  json out = json::array();
  for (const CheckSpec& spec : checks) {
    json result = {{"metric", spec.metric}, {"why", spec.why}};
    if (spec.max) result["max"] = *spec.max;
    if (spec.min) result["min"] = *spec.min;
    const json* value = find_metric(metrics, spec.metric);
    bool passed = false;
    std::string message;
    if (value == nullptr) {
      message = "metric " + spec.metric + " is missing";
    } else if (!value->is_number()) {
      message = "metric " + spec.metric + " is not a number: " + value->dump();
      result["value"] = *value;
    } else {
      const double v = value->get<double>();
      result["value"] = *value;
      passed = (!spec.max || v <= *spec.max) && (!spec.min || v >= *spec.min);
      message = spec.metric + " = " + reports::format_number(v) +
                (passed ? " meets " : " misses ") + threshold_text(result);
    }
    result["passed"] = passed;
    result["message"] = message;
    out.push_back(std::move(result));
  }
  return out;
}

std::string junit_xml(const std::vector<json>& all_metrics) {
  std::ostringstream xml;
  int tests = 0, failures = 0;
  for (const json& m : all_metrics) {
    for (const json& c : m.value("checks", json::array())) {
      ++tests;
      if (!c["passed"].get<bool>()) ++failures;
    }
  }
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml << "<testsuites name=\"omni3d\" tests=\"" << tests << "\" failures=\"" << failures << "\">\n";
  for (const json& m : all_metrics) {
    const std::string scenario = m.value("scenario", std::string("?"));
    const json checks = m.value("checks", json::array());
    int suite_failures = 0;
    for (const json& c : checks) suite_failures += c["passed"].get<bool>() ? 0 : 1;
    xml << "  <testsuite name=\"" << reports::escape_markup(scenario) << "\" tests=\""
        << checks.size() << "\" failures=\"" << suite_failures << "\" errors=\"0\">\n";
    for (const json& c : checks) {
      const std::string name = c["metric"].get<std::string>() + " (" + threshold_text(c) + ")";
      xml << "    <testcase classname=\"" << reports::escape_markup(scenario) << "\" name=\""
          << reports::escape_markup(name) << "\"";
      if (c["passed"].get<bool>()) {
        xml << "/>\n";
        continue;
      }
      std::string why = c.value("why", std::string());
      xml << ">\n      <failure message=\""
          << reports::escape_markup(c["message"].get<std::string>()) << "\">"
          << reports::escape_markup(why) << "</failure>\n    </testcase>\n";
    }
    xml << "  </testsuite>\n";
  }
  xml << "</testsuites>\n";
  return xml.str();
}

}  // namespace omni3d
