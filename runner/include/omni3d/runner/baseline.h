#pragma once
// Stored baselines of a scenario's checks, for the CI gate (`omni3d run --check --baseline DIR`):
// a check fails when its metric got worse than the stored value by more than the tolerance the
// scenario declares, even while it still meets its absolute threshold.
//
// One file per scenario, DIR/<scenario name>.json, written by --update-baseline:
//   {"scenario": "table1_calibration", "file": "scenarios/paper/table1_calibration.yaml",
//    "values": {"calibration.table1.mean_px": 0.0081, ...}}    // every numeric check value
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace omni3d {

std::filesystem::path baseline_file(const std::filesystem::path& dir, const std::string& scenario);
// The stored baseline; InputError naming the file when it is missing or malformed.
nlohmann::json load_baseline(const std::filesystem::path& dir, const std::string& scenario);
// Writes (atomically) the baseline of a scenario from its metrics with evaluated "checks".
void write_baseline(const std::filesystem::path& dir, const nlohmann::json& metrics);

}  // namespace omni3d
