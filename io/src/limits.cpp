#include "omni3d/io/limits.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>

#include "omni3d/io/error.h"

namespace omni3d {
namespace fs = std::filesystem;

void check_limit(std::int64_t value, std::int64_t limit, const std::string& file, int line,
                 const std::string& what) {
  if (value > limit) {
    throw InputError(file, line, what,
                     std::to_string(value) + " is above the limit of " + std::to_string(limit));
  }
}

int resolved_thread_count(std::int64_t requested, const std::string& flag) {
  if (requested < 0) {
    throw FlagError(flag,
                    "must be 0 (all cores) or a positive count, got " + std::to_string(requested));
  }
  check_limit(requested, limits::kMaxThreads, "", 0, flag);  // a flag: no file
  if (requested > 0) return static_cast<int>(requested);
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u,
                                     static_cast<unsigned>(limits::kMaxThreads)));
}

void check_image_size(std::int64_t width, std::int64_t height, const std::string& file, int line,
                      const std::string& what) {
  if (width <= 0 || height <= 0) {
    throw InputError(
        file, line, what,
        "image size " + std::to_string(width) + "x" + std::to_string(height) + " is empty");
  }
  check_limit(std::max(width, height), limits::kMaxImageSide, file, line, what + " (side)");
  check_limit(width * height, limits::kMaxImagePixels, file, line, what + " (pixels)");
}

void check_input_file(const fs::path& file, std::uintmax_t max_bytes) {
  std::error_code error;
  const fs::file_status status = fs::status(file, error);
  if (error || !fs::exists(status)) throw InputError(file.string(), 0, "", "cannot open file");
  if (!fs::is_regular_file(status)) {
    throw InputError(file.string(), 0, "",
                     fs::is_directory(status) ? "is a folder, not a file"
                                              : "is not a regular file (a device or a FIFO?)");
  }
  const std::uintmax_t bytes = fs::file_size(file, error);
  if (error) throw InputError(file.string(), 0, "", "cannot read its size: " + error.message());
  if (bytes > max_bytes) {
    throw InputError(
        file.string(), 0, "",
        "is " + std::to_string(bytes) + " bytes, above the limit of " + std::to_string(max_bytes));
  }
}

void check_disk_space(const fs::path& folder, std::uintmax_t bytes) {
  fs::path existing = fs::absolute(folder);
  while (!fs::exists(existing) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  std::error_code error;
  const fs::space_info space = fs::space(existing, error);
  if (error) return;  // unknown: the writes themselves will report a full disk
  if (space.available < bytes) {
    throw InputError(folder.string(), 0, "",
                     "needs up to " + std::to_string(bytes) + " bytes, but only " +
                         std::to_string(space.available) + " are free on its disk");
  }
}

std::string read_input_file(const fs::path& file, std::uintmax_t max_bytes) {
  check_input_file(file, max_bytes);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace omni3d
