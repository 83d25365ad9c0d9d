// Thresholds of a scenario against its metrics, and their JUnit XML.
#include <cmath>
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

// The comparison of one check's value with its stored baseline: fills "baseline" and "tolerance"
// (the allowed worsening) and returns "" when it passes, else why not.
std::string compare_with_baseline(const CheckSpec& spec, double v, const json& baseline,
                                  json* result) {
  const json& values = baseline["values"];
  if (!values.contains(spec.metric) || !values[spec.metric].is_number()) {
    return "no stored baseline for " + spec.metric + " (write it with --update-baseline)";
  }
  const double base = values[spec.metric].get<double>();
  const double allowed = spec.tolerance.allowed(base);
  (*result)["baseline"] = values[spec.metric];
  (*result)["tolerance"] = allowed;
  // Worse means larger for a max, smaller for a min, either way for a range.
  const double worse_by = spec.max && spec.min ? std::abs(v - base)
                          : spec.max           ? v - base
                                               : base - v;
  if (worse_by <= allowed) return "";
  return "worse than its baseline " + reports::format_number(base) + " by " +
         reports::format_number(worse_by) + ", more than the tolerance " +
         reports::format_number(allowed) + " (relative " +
         reports::format_number(spec.tolerance.relative) + ", absolute " +
         reports::format_number(spec.tolerance.absolute) + ")";
}

}  // namespace

json evaluate_checks(const std::vector<CheckSpec>& checks, const json& metrics,
                     const json* baseline) {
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
      if (baseline != nullptr) {
        const std::string regression = compare_with_baseline(spec, v, *baseline, &result);
        if (regression.empty()) {
          message +=
              ", within the tolerance of its baseline " + reports::format_cell(result["baseline"]);
        } else {
          passed = false;
          message += "; " + regression;
        }
      }
    }
    result["passed"] = passed;
    result["message"] = message;
    out.push_back(std::move(result));
  }
  return out;
}

namespace {

// One <testcase>'s properties: the value, the threshold and the baseline (when compared).
void junit_properties(const json& check, std::ostringstream& xml) {
  auto property = [&](const std::string& name, const std::string& value) {
    xml << "        <property name=\"" << name << "\" value=\"" << reports::escape_markup(value)
        << "\"/>\n";
  };
  xml << "      <properties>\n";
  property("value", check.contains("value") ? reports::format_cell(check["value"]) : "missing");
  property("threshold", threshold_text(check));
  if (check.contains("baseline")) {
    property("baseline", reports::format_cell(check["baseline"]));
    property("tolerance", reports::format_cell(check["tolerance"]));
  }
  xml << "      </properties>\n";
}

}  // namespace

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
          << reports::escape_markup(name) << "\">\n";
      junit_properties(c, xml);
      if (!c["passed"].get<bool>()) {
        xml << "      <failure message=\""
            << reports::escape_markup(c["message"].get<std::string>()) << "\">"
            << reports::escape_markup(c.value("why", std::string())) << "</failure>\n";
      }
      xml << "      <system-out>" << reports::escape_markup(c["message"].get<std::string>())
          << "</system-out>\n    </testcase>\n";
    }
    xml << "  </testsuite>\n";
  }
  xml << "</testsuites>\n";
  return xml.str();
}

}  // namespace omni3d
