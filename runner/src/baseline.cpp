#include "omni3d/runner/baseline.h"

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/json_file.h"

namespace omni3d {
namespace fs = std::filesystem;
using nlohmann::json;

fs::path baseline_file(const fs::path& dir, const std::string& scenario) {
  return dir / (scenario + ".json");
}

json load_baseline(const fs::path& dir, const std::string& scenario) {
  const fs::path file = baseline_file(dir, scenario);
  if (!fs::exists(file)) {
    throw InputError(
        file.string(), 0, "",
        "no baseline for scenario '" + scenario + "' (write it with --update-baseline)");
  }
  const json baseline = read_json_file(file);
  if (!baseline.is_object() || !baseline.contains("values") || !baseline["values"].is_object()) {
    throw InputError(file.string(), 0, "values", "expected an object of metric values");
  }
  for (auto it = baseline["values"].begin(); it != baseline["values"].end(); ++it) {
    if (!it->is_number()) {
      throw InputError(file.string(), 0, "values." + it.key(),
                       "expected a number, got " + it->dump());
    }
  }
  const auto name = baseline.find("scenario");
  if (name == baseline.end() || !name->is_string() || *name != scenario) {
    throw InputError(file.string(), 0, "scenario", "expected '" + scenario + "'");
  }
  return baseline;
}

void write_baseline(const fs::path& dir, const json& metrics) {
  json values = json::object();
  for (const json& check : metrics.value("checks", json::array())) {
    if (check.contains("value") && check["value"].is_number()) {
      values[check["metric"].get<std::string>()] = check["value"];
    }
  }
  const std::string scenario = metrics["scenario"].get<std::string>();
  fs::create_directories(dir);
  write_json_atomic(
      baseline_file(dir, scenario),
      {{"scenario", scenario}, {"file", metrics.value("file", "")}, {"values", values}});
}

}  // namespace omni3d
