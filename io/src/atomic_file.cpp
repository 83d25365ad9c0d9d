#include "omni3d/io/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc >= 2.28)
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <vector>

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
  ::unlink(tmp.c_str());  // a link of that name goes, never what it points to
  FileDescriptor fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666));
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

// The names in the open folder `dir_fd` but `.` and `..`.
std::vector<std::string> entry_names(int dir_fd) {
  std::vector<std::string> names;
  const int fd = ::dup(dir_fd);
  DIR* dir = fd < 0 ? nullptr : ::fdopendir(fd);
  if (dir == nullptr) {
    if (fd >= 0) ::close(fd);
    return names;
  }
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(dir);
  return names;
}

// Removes the entry `name` of the open folder `dir_fd`: a folder with everything in it (the
// marker last), anything else unlinked: a link goes, never what it points to (every folder is
// opened with O_NOFOLLOW). Best effort: what cannot be removed stays.
void remove_entry_at(int dir_fd, const std::string& name) {
  if (::unlinkat(dir_fd, name.c_str(), 0) == 0 || errno != EISDIR) return;
  FileDescriptor folder(
      ::openat(dir_fd, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  if (folder.get() < 0) return;
  for (const std::string& entry : entry_names(folder.get())) {
    if (entry != kOutputMarker) remove_entry_at(folder.get(), entry);
  }
  ::unlinkat(folder.get(), kOutputMarker, 0);
  ::unlinkat(dir_fd, name.c_str(), AT_REMOVEDIR);
}

// Removes an output folder with its marker last, so that a kill part way leaves a folder that is
// still recognisably omni3d's. A link of that name is unlinked; nothing is removed through one.
void remove_output_folder(const fs::path& folder) {
  FileDescriptor parent(::open(folder_of(folder).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (parent.get() >= 0) remove_entry_at(parent.get(), folder.filename().string());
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
    // NAME.partial-PID-RANDOM (make_staging_folder), or NAME.partial-PID of older versions.
    long pid = 0;
    const char* end = name.data() + name.size();
    const auto [ptr, error] = std::from_chars(name.data() + prefix.size(), end, pid);
    const bool random_part =
        !is_old && ptr != end && *ptr == '-' && ptr + 1 != end &&
        name.find_first_not_of("0123456789abcdef", ptr + 1 - name.data()) == std::string::npos;
    if (error == std::errc() && (ptr == end || random_part) && pid > 0) {
      return StaleStaging{entry, is_old, pid};
    }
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
    } else if (!fs::is_directory(fs::symlink_status(stale->path, ec)) ||
               (!is_omni3d_output_folder(stale->path) && !fs::is_empty(stale->path, ec))) {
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

// A new folder beside `final`, NAME.partial-PID-RANDOM: mkdir creates it or fails, so nothing
// that was there (a planted link, another's folder) is ever used or removed, and its name cannot
// be guessed in advance. The PID lets the next run tell whether its owner is still running.
fs::path make_staging_folder(const fs::path& final) {
  std::random_device random;
  for (int attempt = 1;; ++attempt) {
    char suffix[16];
    const unsigned long long bits =
        (static_cast<unsigned long long>(random()) << 32 | random()) & 0xffffffffffffULL;
    std::snprintf(suffix, sizeof(suffix), "%012llx", bits);
    const fs::path staging =
        sibling(final, ".partial-" + std::to_string(::getpid()) + "-" + suffix);
    if (::mkdir(staging.c_str(), 0777) == 0) return staging;
    if (errno != EEXIST || attempt == 16) {
      throw_write_error(staging, errno, "cannot create the folder");
    }
  }
}

}  // namespace

StagingDir::StagingDir(fs::path final_path, std::string flag)
    : final_(output_folder_path(final_path)), flag_(std::move(flag)) {
  check_output_folder(final_, flag_);
  make_folders(folder_of(final_));
  clean_up_after_killed_runs(final_);
  staging_ = make_staging_folder(final_);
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
  check_output_root(folder, flag);
  make_folders(folder);
  if (!is_omni3d_output_folder(folder)) write_file_atomic(folder / kOutputMarker, kMarkerText);
}

}  // namespace omni3d
