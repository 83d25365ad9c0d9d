#pragma once
// Helpers of the bad-input tests: the message of the InputError that a call throws, and a fresh
// scratch folder.
#include <unistd.h>

#include <filesystem>
#include <string>

#include "omni3d/io/error.h"

namespace omni3d::testing {

// The message of the InputError thrown by f, or "" when none is thrown.
template <typename F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// An empty folder under the temporary directory, named after `name` and this process.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("omni3d_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace omni3d::testing
