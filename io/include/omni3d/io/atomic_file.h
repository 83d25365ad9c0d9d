#pragma once
// Nothing half-written is ever left behind: files are written to a temporary name beside the
// target and renamed into place; output folders are built under a staging name and renamed on
// commit (a staging folder that is never committed is removed).
//
//   StagingDir out("out/table1");           // builds in out/table1.partial-<pid>
//   write_file_atomic(out.path() / "metrics.json", text);
//   out.commit();                            // replaces out/table1 as a whole
#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace omni3d {

void write_file_atomic(const std::filesystem::path& file, const std::string& contents);
// Pretty-printed JSON with sorted keys and a fixed number format, so equal data give equal bytes.
void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& value);
std::string read_text_file(const std::filesystem::path& file);  // InputError when unreadable

class StagingDir {
 public:
  explicit StagingDir(std::filesystem::path final_path);
  ~StagingDir();
  StagingDir(const StagingDir&) = delete;
  StagingDir& operator=(const StagingDir&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& final_path() const { return final_; }
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace omni3d
