#pragma once
// Errors in user input. Every message names the file, the line and the key at fault:
//
//   throw InputError("scenes/room.yaml", 12, "objects[3].size", "must be > 0, got -1");
//   // what(): "scenes/room.yaml:12: objects[3].size: must be > 0, got -1"
#include <stdexcept>
#include <string>

namespace omni3d {

class InputError : public std::runtime_error {
 public:
  // line <= 0 means "no line" (e.g. a missing file); an empty key means "the whole file".
  InputError(std::string file, int line, std::string key, const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

// A failure of an algorithm on valid input (degenerate geometry, too few points, no convergence).
class EstimationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace omni3d
