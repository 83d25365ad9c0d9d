#pragma once
// The fuzz targets: one per loader of user files, each named (--target=NAME for omni3d_fuzz, the
// first argument of omni3d_fuzz_replay, the folder of its seeds in corpus/NAME/).
//
//   const Target* target = find_target("scene");
//   run_target(*target, data, size);   // the loader's InputError is the expected answer
//
// The loaders take paths, as the commands do, so an input is written to a file of this process's
// own temporary folder first. InputError is what a loader promises for bad input and is
// swallowed; anything else (another exception, a crash, a sanitizer report, a hang, an
// allocation over the fuzzer's limit) is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace omni3d::fuzz {

struct Target {
  const char* name;
  const char* file_name;  // the input's file name (its extension picks the format)
  void (*load)(const std::filesystem::path& file);
};

const Target* find_target(std::string_view name);  // nullptr when unknown
std::vector<std::string> target_names();
void run_target(const Target& target, const std::uint8_t* data, std::size_t size);

}  // namespace omni3d::fuzz
