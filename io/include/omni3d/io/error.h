#pragma once
// The error rule of omni3d (docs/ARCHITECTURE.md, "Bad input, limits and exit codes"):
//
//   what went wrong                                   thrown as                exit
//   the user's input: a file, a flag, a path          InputError / FlagError   2
//   an algorithm failed on valid input                EstimationError          3
//     (degenerate geometry, too few points, no board, no convergence)
//   a scenario check missed its threshold             ChecksFailed (runner)    4
//   a capture device failed                           capture::DeviceError     5
//   a caller broke a function's contract              std::invalid_argument,   1
//     (options failing their invalid_reason(),        std::logic_error         ("internal
//     mismatched sizes): a bug, never the user's                                error")
//
// User input is checked where its origin is known (the YAML reader, the flag parser, the image
// reader), so the message names the file, the line and the key, or the flag:
//
//   throw InputError("scenes/room.yaml", 12, "objects[3].size", "must be > 0, got -1");
//   // what(): "scenes/room.yaml:12: objects[3].size: must be > 0, got -1"
//   throw FlagError("--board", "expected COLSxROWS, got '9'");
//   // what(): "command line: --board: expected COLSxROWS, got '9'"
//
// The libraries check their options again (invalid_reason()) and throw std::invalid_argument:
// input that reaches such a check unchecked is a bug of the caller.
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

// A bad flag or flag combination of the command line. No file: file() is empty, key() is the flag.
class FlagError : public InputError {
 public:
  FlagError(const std::string& flag, const std::string& message);
  const std::string& flag() const { return key(); }
};

// A failure of an algorithm on valid input (degenerate geometry, too few points, no convergence).
class EstimationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace omni3d
