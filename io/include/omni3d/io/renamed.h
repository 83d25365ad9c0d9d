#pragma once
// Old spellings of renamed keys, flags and files (issue 28: the sensor design and the stereo
// calibration got names of their own, docs/ARCHITECTURE.md "Names"). An old spelling still works,
// as a deprecated alias: it is read in place of the new one, and one warning line on stderr names
// the new spelling (once per place, however often the place is read: a sweep reads its stage's
// params once per variant). Giving both spellings is an error naming both.
//
//   std::optional<ConfigNode> d = find_renamed(params, "design", "rig");  // `rig:` still read
//   fs::path f = renamed_file_in(seq, "stereo_calib.yaml", "rig.yaml");  // either, or empty
//   warn_renamed("--rig", "--design");   // "omni3d: warning: --rig is deprecated, use --design"
#include <filesystem>
#include <optional>
#include <string>

#include "omni3d/io/config.h"

namespace omni3d {

// The warning line (without its newline): "omni3d: warning: WHERE is deprecated, use NEW".
std::string renamed_warning(const std::string& where, const std::string& new_name);
// Prints renamed_warning() to stderr unless this `where` was warned about before in this process.
void warn_renamed(const std::string& where, const std::string& new_name);

// node.find(key), else node.find(old_key) with a warning naming the file, line and both keys.
// Both present: an InputError at the old key.
std::optional<ConfigNode> find_renamed(const ConfigNode& node, const std::string& key,
                                       const std::string& old_key);
// find_renamed(), required: absent under both names is the InputError of node.at(key).
ConfigNode at_renamed(const ConfigNode& node, const std::string& key, const std::string& old_key);
// Whether either spelling is present (marks nothing as read, warns about nothing).
bool has_renamed(const ConfigNode& node, const std::string& key, const std::string& old_key);

// dir/name when it is a file, else dir/old_name (a folder written before the file was renamed)
// with a warning, else an empty path.
std::filesystem::path renamed_file_in(const std::filesystem::path& dir, const std::string& name,
                                      const std::string& old_name);

}  // namespace omni3d
