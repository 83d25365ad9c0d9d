#pragma once
// The three real catadioptric sets of tests/data/realdata (board sizes from its README), shared
// by the benchmarks that run on them (realdata_detect, corner_compare).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "omni3d/calib/board.h"

namespace omni3d {

struct RealSet {
  std::string prefix;  // the set's images are PREFIX*.jpg
  BoardSpec board;
};

inline const std::vector<RealSet> kRealSets = {
    {"MiniOmni", {11, 7, 0.03}}, {"KaidanOmni", {11, 7, 0.03}}, {"VMRImage", {7, 6, 0.03}}};

// The set's images in `dir`, sorted by name.
inline std::vector<std::filesystem::path> real_set_images(const std::filesystem::path& dir,
                                                          const std::string& prefix) {
  std::vector<std::filesystem::path> images;
  for (const std::filesystem::directory_entry& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && e.path().extension() == ".jpg") images.push_back(e.path());
  }
  std::sort(images.begin(), images.end());
  return images;
}

}  // namespace omni3d
