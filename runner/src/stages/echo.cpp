// Stage "echo": publishes the numbers of its params as metrics and writes them to a file. It
// exercises the runner, the report and the checks without any computation (tests, examples).
//
//   - name: numbers
//     type: echo
//     params:
//       metrics: {a: 1.5, nested: {b: 2}}   # numbers, possibly nested
//       fail: "message"                      # optional: the stage throws an EstimationError
//                                            # (none when empty: a sweep can fail some variants)
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "stages.h"

namespace omni3d {
namespace {

nlohmann::json read_numbers(const ConfigNode& node) {
  if (!node.is_map()) return node.as_double();
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& key : node.keys()) out[key] = read_numbers(node.at(key));
  return out;
}

}  // namespace

nlohmann::json run_echo_stage(const ConfigNode& params, StageContext& ctx) {
  const nlohmann::json metrics = read_numbers(params.at("metrics"));
  if (!metrics.is_object()) throw params.at("metrics").error("expected a mapping of numbers");
  const auto fail = params.find("fail");
  ctx.params_read();
  if (fail && !fail->as_string().empty()) {
    write_file_atomic(ctx.out_dir / "partial.txt", "written before the failure\n");
    throw EstimationError(fail->as_string());
  }
  write_json_atomic(ctx.out_dir / "echo.json", metrics);
  nlohmann::json table = {{"title", "Echoed numbers"},
                          {"columns", {"key", "paper", "omni3d"}},
                          {"rows", nlohmann::json::array()}};
  for (auto it = metrics.begin(); it != metrics.end(); ++it) {
    table["rows"].push_back({it.key(), nullptr, it.value().is_number() ? it.value() : nullptr});
  }
  return {
      {"metrics", metrics}, {"tables", nlohmann::json::array({table})}, {"files", {"echo.json"}}};
}

}  // namespace omni3d
