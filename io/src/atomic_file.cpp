#include "omni3d/io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc >= 2.28)
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/output_path.h"

namespace omni3d {
namespace fs = std::filesystem;

namespace {

const char* const kMarkerText =
    "This folder was written by omni3d. Given again as an output folder, omni3d replaces it as a "
    "whole.\n";

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  // close(2) reports a deferred write error (NFS, some full disks): false with errno set.
  bool close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0;
  }

 private:
  int fd_;
};

fs::path folder_of(const fs::path& file) {
  return file.has_parent_path() ? file.parent_path() : fs::path(".");
}

void make_folders(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw_write_error(folder, ec.value(), "cannot create the folder");
}

// Writes all of `contents`; false with errno set on failure.
bool write_all(const FileDescriptor& fd, std::string_view contents) {
  const char* data = contents.data();
  size_t left = contents.size();
  while (left > 0) {
    const ssize_t written = ::write(fd.get(), data, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    data += written;
    left -= static_cast<size_t>(written);
  }
  return true;
}

void rename_or_throw(const fs::path& tmp, const fs::path& file) {
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    throw_write_error(file, error, "cannot replace");
  }
}

fs::path temporary_name(const fs::path& file) {
  fs::path tmp = file;
  tmp += ".tmp-" + std::to_string(::getpid());
  return tmp;
}

// An unnamed file in the target's folder gets a name only once it is complete, so a kill leaves
// nothing. False when the file system cannot do that (no O_TMPFILE or no /proc).
bool write_unnamed_then_link(const fs::path& file, std::string_view contents) {
  FileDescriptor fd(::open(folder_of(file).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666));
  if (fd.get() < 0) {
    if (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL) return false;
    throw_write_error(file, errno, "cannot write");
  }
  if (!write_all(fd, contents)) throw_write_error(file, errno, "cannot write");
  // Linked under a temporary name first: linkat cannot replace an existing file, rename can.
  const std::string self = "/proc/self/fd/" + std::to_string(fd.get());
  const fs::path tmp = temporary_name(file);
  ::unlink(tmp.c_str());
  if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW) != 0) {
    if (errno == ENOENT) return false;  // no /proc
    throw_write_error(file, errno, "cannot write");
  }
  if (!fd.close()) {
    const int error = errno;
    ::unlink(tmp.c_str());
    throw_write_error(file, error, "cannot write");
  }
  rename_or_throw(tmp, file);
  return true;
}

void write_named_then_rename(const fs::path& file, std::string_view contents) {
  const fs::path tmp = temporary_name(file);
  FileDescriptor fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666));
  if (fd.get() < 0) throw_write_error(file, errno, "cannot write");
  if (!write_all(fd, contents) || !fd.close()) {
    const int error = errno;
    ::unlink(tmp.c_str());
    throw_write_error(file, error, "cannot write");
  }
  rename_or_throw(tmp, file);
}

}  // namespace

void write_file_atomic(const fs::path& file, std::string_view contents) {
  if (file.empty() || !file.has_filename()) {
    throw InputError(file.string(), 0, "", "cannot write: the path names no file");
  }
  make_folders(folder_of(file));
  if (!write_unnamed_then_link(file, contents)) write_named_then_rename(file, contents);
}

void write_json_atomic(const fs::path& file, const nlohmann::json& value) {
  write_file_atomic(file, value.dump(2) + "\n");
}

std::string read_text_file(const fs::path& file) {
  return read_input_file(file, limits::kMaxTextFileBytes);
}

namespace {

fs::path sibling(const fs::path& final, const std::string& suffix) {
  return folder_of(final) / (final.filename().string() + suffix);
}

bool process_is_running(long pid) {
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// Removes an output folder with its marker last, so that a kill part way leaves a folder that is
// still recognisably omni3d's.
void remove_output_folder(const fs::path& folder) {
  std::error_code ignored;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ignored)) {
    if (entry.path().filename() != kOutputMarker) fs::remove_all(entry.path(), ignored);
  }
  fs::remove_all(folder, ignored);
}

struct StaleStaging {
  fs::path path;
  bool is_old_output;  // NAME.old-PID (the previous output set aside) rather than NAME.partial-PID
  long pid;
};

std::optional<StaleStaging> parse_staging_name(const fs::path& entry, const fs::path& final) {
  const std::string name = entry.filename().string();
  const std::string base = final.filename().string();
  for (const bool is_old : {false, true}) {
    const std::string prefix = base + (is_old ? ".old-" : ".partial-");
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    long pid = 0;
    const char* end = name.data() + name.size();
    const auto [ptr, error] = std::from_chars(name.data() + prefix.size(), end, pid);
    if (error == std::errc() && ptr == end && pid > 0) return StaleStaging{entry, is_old, pid};
  }
  return std::nullopt;
}

// What a killed run left beside `final`: its staging folder (removed) or, when it was killed in
// the middle of a commit, the previous output set aside (put back when nothing replaced it).
void clean_up_after_killed_runs(const fs::path& final) {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder_of(final), ec)) {
    const std::optional<StaleStaging> stale =
        parse_staging_name(entry.path().lexically_normal(), final);
    if (!stale || stale->pid == ::getpid()) continue;
    if (process_is_running(stale->pid)) {
      std::cerr << "omni3d: note: " << stale->path.string() << " belongs to process " << stale->pid
                << ", which is still running; left alone\n";
    } else if (!is_omni3d_output_folder(stale->path) && !fs::is_empty(stale->path, ec)) {
      std::cerr << "omni3d: note: " << stale->path.string()
                << " is named like a staging folder but omni3d did not write it; left alone\n";
    } else if (stale->is_old_output && !fs::exists(fs::symlink_status(final, ec))) {
      fs::rename(stale->path, final, ec);
    } else {
      remove_output_folder(stale->path);
    }
  }
}

// Puts `staging` in the place of the existing `final`: atomically when the file system can
// exchange two names, else by renaming the old one aside first. The old output is then deleted.
void swap_in(const fs::path& staging, const fs::path& final) {
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, final.c_str(), RENAME_EXCHANGE) == 0) {
    remove_output_folder(staging);  // now holds the previous output
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP) {
    throw_write_error(final, errno, "cannot replace");
  }
  const fs::path aside = sibling(final, ".old-" + std::to_string(::getpid()));
  if (::rename(final.c_str(), aside.c_str()) != 0) throw_write_error(final, errno, "cannot move");
  if (::rename(staging.c_str(), final.c_str()) != 0) {
    const int error = errno;
    ::rename(aside.c_str(), final.c_str());
    throw_write_error(final, error, "cannot replace");
  }
  remove_output_folder(aside);
}

}  // namespace

StagingDir::StagingDir(fs::path final_path, std::string flag)
    : final_(output_folder_path(final_path)), flag_(std::move(flag)) {
  check_output_folder(final_, flag_);
  make_folders(folder_of(final_));
  clean_up_after_killed_runs(final_);
  staging_ = sibling(final_, ".partial-" + std::to_string(::getpid()));
  remove_output_folder(staging_);
  std::error_code ec;
  fs::create_directory(staging_, ec);
  if (ec) throw_write_error(staging_, ec.value(), "cannot create the folder");
  try {
    write_file_atomic(staging_ / kOutputMarker, kMarkerText);
  } catch (...) {
    remove_output_folder(staging_);
    throw;
  }
}

StagingDir::~StagingDir() {
  if (!committed_) remove_output_folder(staging_);
}

void StagingDir::commit() {
  // Nothing else has taken the name in the meantime (it is free, empty or omni3d's output, as
  // check_output_folder requires). Only the name: the free space was checked before the work,
  // and a disk that this very output filled needs none for the rename.
  std::error_code ec;
  const fs::file_status taken = fs::symlink_status(final_, ec);
  const bool replaceable =
      fs::is_directory(taken) && (is_omni3d_output_folder(final_) || fs::is_empty(final_, ec));
  if (fs::exists(taken) && !replaceable) {
    throw InputError(final_.string(), 0, "",
                     "cannot replace: something that omni3d did not write took this name during "
                     "the run; nothing was written");
  }
  if (!fs::exists(fs::symlink_status(final_, ec))) {
    if (::rename(staging_.c_str(), final_.c_str()) != 0) {
      throw_write_error(final_, errno, "cannot create");
    }
  } else {
    swap_in(staging_, final_);
  }
  committed_ = true;
}

void prepare_output_root(const fs::path& folder, const std::string& flag) {
  check_output_folder(folder, flag);
  make_folders(folder);
  if (!is_omni3d_output_folder(folder)) write_file_atomic(folder / kOutputMarker, kMarkerText);
}

}  // namespace omni3d
