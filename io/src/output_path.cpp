#include "omni3d/io/output_path.h"

#include <fcntl.h>
#include <pwd.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <vector>

#include "omni3d/io/config.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace fs = std::filesystem;

namespace {

// Room left in PATH_MAX and NAME_MAX for the suffix of a temporary name
// (".partial-4194304-0123456789ab", atomic_file.cpp).
constexpr size_t kSuffixRoom = 32;
constexpr size_t kMaxPathLength = PATH_MAX - 1 - kSuffixRoom;
constexpr size_t kMaxNameLength = NAME_MAX - kSuffixRoom;

std::string quoted(const fs::path& path) {
  const std::string text = path.string();
  return "'" + (text.size() <= 80 ? text : text.substr(0, 60) + "...") + "'";
}

[[noreturn]] void refuse(const std::string& flag, const std::string& sentence) {
  throw FlagError(flag, sentence);
}

fs::path parent_of(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

fs::file_status status_of(const fs::path& path, bool follow_links) {
  std::error_code ignored;
  return follow_links ? fs::status(path, ignored) : fs::symlink_status(path, ignored);
}

void check_length(const fs::path& path, const std::string& flag) {
  const size_t length = path.string().size();
  if (length > kMaxPathLength) {
    refuse(flag, quoted(path) + " is too long (" + std::to_string(length) +
                     " characters; at most " + std::to_string(kMaxPathLength) +
                     "); choose a shorter path");
  }
  for (const fs::path& part : path) {
    const size_t part_length = part.string().size();
    if (part_length > kMaxNameLength) {
      refuse(flag, quoted(path) + " has a name of " + std::to_string(part_length) +
                       " characters (at most " + std::to_string(kMaxNameLength) +
                       "); choose a shorter name");
    }
  }
}

fs::path canonical_or_self(const fs::path& path) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? path : canonical;
}

// `ancestor` equals `path` or is one of the folders above it.
bool contains(const fs::path& ancestor, const fs::path& path) {
  auto ancestor_end = ancestor.end();
  if (!ancestor.empty() && !ancestor.has_filename()) --ancestor_end;  // a trailing separator
  return std::mismatch(ancestor.begin(), ancestor_end, path.begin(), path.end()).first ==
         ancestor_end;
}

// The user's home folder in the password database, empty when unknown. getpwuid_r, not getpwuid
// (a static buffer): the variants of a sweep check their output folders on several threads.
fs::path home_in_passwd() {
  std::vector<char> buffer(16384);
  passwd entry{};
  passwd* user = nullptr;
  int error = 0;
  while ((error = ::getpwuid_r(::getuid(), &entry, buffer.data(), buffer.size(), &user)) ==
             ERANGE &&
         buffer.size() < (1u << 20)) {
    buffer.resize(2 * buffer.size());
  }
  if (error != 0 || user == nullptr || user->pw_dir == nullptr) return {};
  return user->pw_dir;
}

bool is_home_folder(const fs::path& canonical) {
  std::vector<fs::path> homes;
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    homes.emplace_back(home);
  }
  if (fs::path home = home_in_passwd(); !home.empty()) homes.push_back(std::move(home));
  return std::any_of(homes.begin(), homes.end(),
                     [&](const fs::path& home) { return canonical_or_self(home) == canonical; });
}

void check_free_space(const fs::path& target, const fs::path& folder, const std::string& flag) {
  struct statvfs disk {};
  if (::statvfs(folder.c_str(), &disk) != 0) return;  // unknown: the write itself will tell
  // Some file systems (btrfs) have no inode count: f_files == 0 there.
  if (disk.f_bavail == 0 || (disk.f_files > 0 && disk.f_favail == 0)) {
    refuse(flag, quoted(target) + " cannot be written: the disk holding " + quoted(folder) +
                     " is full; free some space or choose another path");
  }
}

// The folder that will hold `target` must be a writable folder with free space. A missing one is
// an error unless `create_missing` (then the nearest existing folder above it is checked).
void check_parent(const fs::path& target, fs::path parent, bool create_missing,
                  const std::string& flag) {
  if (!fs::exists(status_of(parent, true))) {
    if (!create_missing) {
      refuse(flag, quoted(target) + " cannot be written: its folder " + quoted(parent) +
                       " does not exist; create it first or choose another path");
    }
    while (!fs::exists(status_of(parent, true)) && parent.has_parent_path() &&
           parent.parent_path() != parent) {
      parent = parent.parent_path();
    }
    if (!fs::exists(status_of(parent, true))) parent = ".";
  }
  if (!fs::is_directory(status_of(parent, true))) {
    refuse(flag, quoted(target) + " cannot be written: " + quoted(parent) +
                     " is a file, not a folder; choose another path");
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    const std::string why = errno == EROFS
                                ? "is on a read-only file system"
                                : std::string("is not writable (") + std::strerror(errno) + ")";
    refuse(flag, quoted(target) + " cannot be written: the folder " + quoted(parent) + " " + why +
                     "; choose another path");
  }
  check_free_space(target, parent, flag);
}

}  // namespace

fs::path output_folder_path(const fs::path& folder) {
  fs::path path = folder.lexically_normal();
  if (!path.empty() && !path.has_filename() && path.has_relative_path()) {
    path = path.parent_path();
  }
  // `link/../x` is where the kernel goes (above the link's target), not the text's `x`.
  fs::path as_given;  // without `.` parts and a trailing separator, `..` kept
  bool has_dot_dot = false;
  for (const fs::path& part : folder) {
    if (part.empty() || part == ".") continue;
    has_dot_dot = has_dot_dot || part == "..";
    as_given /= part;
  }
  if (has_dot_dot && canonical_or_self(as_given) != canonical_or_self(path)) {
    return canonical_or_self(as_given);
  }
  return path;
}

bool is_mount_point(const fs::path& path) {
  struct stat self {};
  struct stat parent {};
  if (::stat(path.c_str(), &self) != 0 || !S_ISDIR(self.st_mode)) return false;
  const fs::path canonical = canonical_or_self(path);
  if (::stat(parent_of(canonical).c_str(), &parent) == 0 && parent.st_dev != self.st_dev) {
    return true;
  }
#ifdef STATX_ATTR_MOUNT_ROOT
  // A bind mount of the same file system: same device, but the kernel knows (Linux >= 5.8).
  struct statx x {};
  if (::statx(AT_FDCWD, path.c_str(), 0, STATX_BASIC_STATS, &x) == 0 &&
      (x.stx_attributes_mask & STATX_ATTR_MOUNT_ROOT) != 0) {
    return (x.stx_attributes & STATX_ATTR_MOUNT_ROOT) != 0;
  }
#endif
  return false;
}

bool is_omni3d_output_folder(const fs::path& folder) {
  return fs::is_directory(status_of(folder, false)) &&
         fs::is_regular_file(status_of(folder / kOutputMarker, false));
}

void check_output_file(const fs::path& file, const std::string& flag) {
  if (file.empty()) refuse(flag, "the path is empty; give the name of a file to write");
  check_length(file, flag);
  const std::string name = file.filename().string();
  if (name.empty() || name == "." || name == "..") {
    refuse(flag, quoted(file) + " names a folder; give the name of a file to write");
  }
  const fs::file_status status = status_of(file, true);
  if (fs::is_directory(status)) {
    refuse(flag, quoted(file) + " is a folder; give the name of a file to write");
  }
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    refuse(flag, quoted(file) +
                     " is not a regular file (a device, pipe or socket); give the name of a file "
                     "to write");
  }
  check_parent(file, parent_of(file), /*create_missing=*/false, flag);
}

void check_distinct_outputs(const FlagPaths& outputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (canonical_or_self(outputs[i].second) == canonical_or_self(outputs[j].second)) {
        refuse(outputs[i].first, quoted(outputs[i].second) + " is also given to " +
                                     outputs[j].first + "; give each output its own file");
      }
    }
  }
}

namespace {

// check_output_folder, and when `replaced` (a StagingDir's target) no mount point either.
void check_folder(const fs::path& folder, const std::string& flag, bool replaced) {
  if (folder.empty()) refuse(flag, "the path is empty; give the name of a folder to write");
  const fs::path path = output_folder_path(folder);
  check_length(path, flag);
  const fs::path canonical = canonical_or_self(path);
  if (contains(canonical, canonical_or_self(fs::current_path()))) {
    refuse(flag, quoted(folder) +
                     " is the working directory or a folder above it; omni3d replaces an output "
                     "folder as a whole, so give a new folder, e.g. 'out'");
  }
  if (is_home_folder(canonical)) {
    refuse(flag, quoted(folder) +
                     " is the home folder; omni3d replaces an output folder as a whole, so give "
                     "a new folder in it");
  }
  const fs::file_status status = status_of(path, false);
  if (fs::is_symlink(status)) {
    refuse(flag, quoted(folder) + " is a symbolic link; give a new folder or the real one");
  }
  if (fs::exists(status) && !fs::is_directory(status)) {
    refuse(flag, quoted(folder) + " is a file, not a folder; remove it or choose another path");
  }
  if (replaced && fs::exists(status) && is_mount_point(path)) {
    refuse(flag, quoted(folder) +
                     " is a mount point, which omni3d cannot replace (it swaps a finished folder "
                     "in by renaming); give a new folder in it, e.g. " +
                     quoted(path / "out"));
  }
  std::error_code ec;
  if (fs::exists(status) && !is_omni3d_output_folder(path) && !fs::is_empty(path, ec)) {
    refuse(flag, quoted(folder) + " holds files that omni3d did not write (no " + kOutputMarker +
                     " in it); omni3d replaces an output folder as a whole, so give a new or "
                     "empty folder");
  }
  check_parent(path, parent_of(path), /*create_missing=*/true, flag);
}

// How `output` and `input` (both resolved) overlap, as the words of a sentence; empty when not.
std::string overlap(const fs::path& output, const fs::path& input) {
  if (output == input) return "is the input";
  if (contains(input, output)) return "lies inside the input folder";
  if (contains(output, input)) return "holds the input";
  return "";
}

}  // namespace

void check_output_folder(const fs::path& folder, const std::string& flag) {
  check_folder(folder, flag, /*replaced=*/true);
}

void check_output_root(const fs::path& folder, const std::string& flag) {
  check_folder(folder, flag, /*replaced=*/false);
}

void check_outputs_against_inputs(const FlagPaths& outputs, const FlagPaths& inputs) {
  std::vector<fs::path> resolved_inputs;
  for (const auto& input : inputs) resolved_inputs.push_back(canonical_or_self(input.second));
  for (const auto& [flag, output] : outputs) {
    if (output.empty()) continue;
    const fs::path resolved = canonical_or_self(output_folder_path(output));
    for (size_t i = 0; i < inputs.size(); ++i) {
      if (inputs[i].second.empty()) continue;
      const std::string how = overlap(resolved, resolved_inputs[i]);
      if (!how.empty()) {
        refuse(flag, quoted(output) + " " + how + " " + quoted(inputs[i].second) + " (" +
                         inputs[i].first +
                         "); omni3d never writes over or beside what it reads, so choose an "
                         "output outside every input");
      }
    }
  }
}

namespace {

void add_named_files(const nlohmann::json& value, const fs::path& base_dir, const std::string& flag,
                     FlagPaths* inputs) {
  if (value.is_structured()) {
    for (const nlohmann::json& item : value) add_named_files(item, base_dir, flag, inputs);
    return;
  }
  if (!value.is_string() || value.get_ref<const std::string&>().empty()) return;
  const fs::path named(value.get<std::string>());
  const fs::path file = named.is_absolute() ? named : base_dir / named;
  if (fs::is_regular_file(status_of(file, true))) inputs->emplace_back(flag, file);
}

}  // namespace

void add_files_named_in(const ConfigNode& node, const fs::path& base_dir, const std::string& flag,
                        FlagPaths* inputs) {
  add_named_files(node.to_json(), base_dir, flag, inputs);
}

void add_files_named_in(const fs::path& yaml, const std::string& flag, FlagPaths* inputs) {
  try {
    add_files_named_in(ConfigNode::load(yaml), parent_of(yaml), flag, inputs);
  } catch (const InputError&) {
    // Its loader says what is wrong with it, where it reads it.
  }
}

void throw_write_error(const fs::path& path, int error_number, const std::string& action) {
  std::string what;
  switch (error_number) {
    case ENOSPC:
    case EDQUOT:
      what = "the disk is full; free some space or choose another path";
      break;
    case EROFS:
      what = "the file system is read-only; choose another path";
      break;
    case EACCES:
    case EPERM:
      what = "permission denied; choose another path or change the folder's permissions";
      break;
    case ENAMETOOLONG:
      what = "the path is too long; choose a shorter one";
      break;
    case EISDIR:
    case ENOTEMPTY:
    case EEXIST:
      what = "a folder has that name; choose another path";
      break;
    default:
      what = std::string(std::strerror(error_number)) + "; check the path";
  }
  throw InputError(path.string(), 0, "", action + ": " + what);
}

}  // namespace omni3d
