#include "omni3d/io/atomic_file.h"

#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"

namespace omni3d {
namespace fs = std::filesystem;

void write_file_atomic(const fs::path& file, const std::string& contents) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  fs::path tmp = file;
  tmp += ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(file.string(), 0, "", "cannot open for writing");
    out << contents;
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp);
      throw InputError(file.string(), 0, "", "write failed");
    }
  }
  fs::rename(tmp, file);
}

void write_json_atomic(const fs::path& file, const nlohmann::json& value) {
  write_file_atomic(file, value.dump(2) + "\n");
}

std::string read_text_file(const fs::path& file) {
  return read_input_file(file, limits::kMaxTextFileBytes);
}

StagingDir::StagingDir(fs::path final_path) : final_(std::move(final_path)) {
  staging_ = final_;
  staging_ += ".partial-" + std::to_string(::getpid());
  fs::remove_all(staging_);
  fs::create_directories(staging_);
}

StagingDir::~StagingDir() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

void StagingDir::commit() {
  std::error_code ignored;
  fs::remove_all(final_, ignored);
  if (final_.has_parent_path()) fs::create_directories(final_.parent_path());
  fs::rename(staging_, final_);
  committed_ = true;
}

}  // namespace omni3d
