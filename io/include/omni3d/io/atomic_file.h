#pragma once
// Nothing half-written is ever left behind, and nothing omni3d did not write is ever replaced.
// Files are written unnamed (O_TMPFILE) or under a temporary name beside the target and linked or
// renamed into place. Output folders are built under a staging name beside the target, with the
// marker kOutputMarker (output_path.h) in them, and swapped in on commit by rename: the previous
// output is whole until the new one has taken its name. The staging folder is new (mkdir, which
// fails on anything already there) under a name with a random part that cannot be guessed. One
// that is never committed is removed; one left by a killed run (its process is gone) is removed
// by the next StagingDir of the same folder when it holds the marker or nothing. Nothing is ever
// removed through a symbolic link: a link is unlinked, its target left alone.
//
//   StagingDir out("out/table1", "--out");   // checks; builds in out/table1.partial-<pid>-<random>
//   write_file_atomic(out.path() / "metrics.json", text);
//   out.commit();                            // replaces out/table1 as a whole
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace omni3d {

// A failed write is an InputError naming the file and the cause in words (output_path.h).
void write_file_atomic(const std::filesystem::path& file, std::string_view contents);
// Pretty-printed JSON with sorted keys and a fixed number format, so equal data give equal bytes.
void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& value);
std::string read_text_file(const std::filesystem::path& file);  // InputError when unreadable

class StagingDir {
 public:
  // Checks `final_path` with check_output_folder (an InputError names `flag`), then creates the
  // staging folder with the marker in it.
  explicit StagingDir(std::filesystem::path final_path, std::string flag = "--out");
  ~StagingDir();
  StagingDir(const StagingDir&) = delete;
  StagingDir& operator=(const StagingDir&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& final_path() const { return final_; }
  void commit();

 private:
  std::filesystem::path final_;
  std::string flag_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

// A folder that omni3d writes outputs into one by one (`run --out`: a folder per scenario and the
// combined report), created with its parents and the marker. Checked as an output folder.
void prepare_output_root(const std::filesystem::path& folder, const std::string& flag);

}  // namespace omni3d
