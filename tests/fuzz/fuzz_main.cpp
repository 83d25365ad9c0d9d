// omni3d_fuzz: the libFuzzer executable of the fuzz build. The target is chosen by a flag that
// libFuzzer leaves to us (it ignores flags starting with "--"):
//
//   omni3d_fuzz --target=scene -max_total_time=20 NEW_CORPUS_DIR tests/fuzz/corpus/scene
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fuzz_targets.h"

namespace {
const omni3d::fuzz::Target* g_target = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  constexpr std::string_view kFlag = "--target=";
  for (int i = 1; i < *argc; ++i) {
    const std::string_view arg = (*argv)[i];
    if (arg.substr(0, kFlag.size()) == kFlag)
      g_target = omni3d::fuzz::find_target(arg.substr(kFlag.size()));
  }
  if (g_target == nullptr) {
    std::string names;
    for (const std::string& name : omni3d::fuzz::target_names()) names += " " + name;
    std::fprintf(stderr, "omni3d_fuzz: give --target=NAME, one of:%s\n", names.c_str());
    std::exit(2);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  omni3d::fuzz::run_target(*g_target, data, size);
  return 0;
}
