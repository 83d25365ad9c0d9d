#pragma once
// JSON files that omni3d reads back (baselines, a variant cache's key.json and result.json): any
// flaw is an InputError naming the file, and the line of a syntax error or of a number that
// overflows a double (1e999), rather than a raw nlohmann message.
//
//   const nlohmann::json baseline = read_json_file(dir / "table1.json");
#include <filesystem>

#include <nlohmann/json.hpp>

namespace omni3d {

// The whole file (check_input_file, at most limits::kMaxTextFileBytes), parsed strictly.
nlohmann::json read_json_file(const std::filesystem::path& file);

}  // namespace omni3d
