// omni3d_fuzz_replay TARGET PATH...: runs a fuzz target once on each file (or each file of each
// folder) named, as ctest does with the seed corpus and the regression inputs of every target.
// Built without libFuzzer, so the normal and the sanitizer builds replay them too.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

#include "fuzz_targets.h"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> input_files(const fs::path& path) {
  if (!fs::is_directory(path)) return {path};
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(path)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  const omni3d::fuzz::Target* target = argc > 1 ? omni3d::fuzz::find_target(argv[1]) : nullptr;
  if (target == nullptr) {
    std::cerr << "usage: omni3d_fuzz_replay TARGET PATH...\n";
    return 2;
  }
  int replayed = 0;
  for (int i = 2; i < argc; ++i) {
    if (!fs::exists(argv[i])) {
      std::cerr << argv[i] << ": no such file or folder\n";
      return 2;
    }
    for (const fs::path& file : input_files(argv[i])) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
      std::cout << target->name << ": " << file.filename().string() << "\n" << std::flush;
      omni3d::fuzz::run_target(*target, reinterpret_cast<const std::uint8_t*>(bytes.data()),
                               bytes.size());
      ++replayed;
    }
  }
  std::cout << target->name << ": " << replayed << " inputs, no crash\n";
  return replayed > 0 ? 0 : 2;
}
