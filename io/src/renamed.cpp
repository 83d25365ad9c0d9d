#include "omni3d/io/renamed.h"

#include <iostream>
#include <mutex>
#include <set>

namespace omni3d {

std::string renamed_warning(const std::string& where, const std::string& new_name) {
  return "omni3d: warning: " + where + " is deprecated, use " + new_name;
}

void warn_renamed(const std::string& where, const std::string& new_name) {
  static std::mutex mutex;
  static std::set<std::string> warned;
  const std::lock_guard<std::mutex> lock(mutex);
  if (!warned.insert(where).second) return;
  std::cerr << renamed_warning(where, new_name) + "\n" << std::flush;
}

std::optional<ConfigNode> find_renamed(const ConfigNode& node, const std::string& key,
                                       const std::string& old_key) {
  if (!node.has(old_key)) return node.find(key);
  const ConfigNode old = *node.find(old_key);
  if (node.has(key)) {
    throw old.error("give `" + key + "` only (`" + old_key + "` is its old name)");
  }
  warn_renamed(
      old.file() + ":" + std::to_string(node.key_line(old_key)) + ": key `" + old_key + "`",
      "`" + key + "`");
  return old;
}

ConfigNode at_renamed(const ConfigNode& node, const std::string& key, const std::string& old_key) {
  if (auto found = find_renamed(node, key, old_key)) return *found;
  return node.at(key);
}

bool has_renamed(const ConfigNode& node, const std::string& key, const std::string& old_key) {
  return node.has(key) || node.has(old_key);
}

std::filesystem::path renamed_file_in(const std::filesystem::path& dir, const std::string& name,
                                      const std::string& old_name) {
  const std::filesystem::path file = dir / name, old = dir / old_name;
  if (std::filesystem::is_regular_file(file)) return file;
  if (!std::filesystem::is_regular_file(old)) return {};
  warn_renamed(old.string(), file.filename().string() + " (the file's new name)");
  return old;
}

}  // namespace omni3d
