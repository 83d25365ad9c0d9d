// Issue 22: JSON that omni3d reads back (baselines, variant caches) gets an InputError naming the
// file and the line, never a raw nlohmann message: a syntax error, a file cut short, a number no
// double holds (1e999), nesting beyond the limit.
#include "omni3d/io/json_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "input_error_of.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/limits.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using omni3d::testing::input_error_of;
using omni3d::testing::scratch_dir;

TEST(JsonFile, ReadsAWholeFile) {
  const fs::path dir = scratch_dir("json_good");
  write_file_atomic(dir / "a.json", "{\"a\": [1, 2.5, \"x\\\"]\"], \"b\": {\"c\": null}}\n");
  const nlohmann::json value = read_json_file(dir / "a.json");
  EXPECT_EQ(value["a"][1], 2.5);
  EXPECT_EQ(value["a"][2], "x\"]");
  EXPECT_TRUE(value["b"]["c"].is_null());
  fs::remove_all(dir);
}

TEST(JsonFile, EveryFlawNamesTheFileAndLine) {
  const fs::path dir = scratch_dir("json_bad");
  const fs::path file = dir / "b.json";
  const std::string deep = std::string(limits::kMaxJsonDepth + 1, '[') + "\n";
  for (const auto& [text, expected] : {
           std::pair<std::string, std::string>{
               "{\"a\": 1,\n \"b\": 1e999}", ":2: not valid JSON: number overflow parsing '1e999'"},
           {"{\"a\": [1,\n 2", ":2: not valid JSON: syntax error while parsing array"},
           {"{\"a\": 1}\n}", ":2: not valid JSON: syntax error while parsing value"},
           {"", ":1: not valid JSON: syntax error while parsing value"},
           {"{\"a\":\n\n" + deep, ":3: not valid JSON: nested deeper than the limit of 64 levels"},
       }) {
    write_file_atomic(file, text);
    const std::string error = input_error_of([&] { read_json_file(file); });
    EXPECT_EQ(error.rfind(file.string() + expected, 0), 0u) << text << "\n" << error;
    EXPECT_EQ(error.find("json.exception"), std::string::npos) << error;
  }
  EXPECT_NE(input_error_of([&] { read_json_file(dir / "missing.json"); }), "");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace omni3d
