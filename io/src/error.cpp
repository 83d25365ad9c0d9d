#include "omni3d/io/error.h"

namespace omni3d {
namespace {
std::string format_input_error(const std::string& file, int line, const std::string& key,
                               const std::string& message) {
  // Appended piece by piece: GCC 12 reports a false -Wrestrict for `":" + std::to_string(line)`.
  std::string out = file.empty() ? "command line" : file;  // a FlagError has no file
  if (line > 0) {
    out += ':';
    out += std::to_string(line);
  }
  out += ": ";
  if (!key.empty()) {
    out += key;
    out += ": ";
  }
  out += message;
  return out;
}
}  // namespace

InputError::InputError(std::string file, int line, std::string key, const std::string& message)
    : std::runtime_error(format_input_error(file, line, key, message)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

FlagError::FlagError(const std::string& flag, const std::string& message)
    : InputError("", 0, flag, message) {}

}  // namespace omni3d
