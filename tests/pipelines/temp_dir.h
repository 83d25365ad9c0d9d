#pragma once
// A fresh folder for one pipelines test: TMPDIR/omni3d_NAME_PID, emptied first.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace omni3d::pipelines {

inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("omni3d_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace omni3d::pipelines
