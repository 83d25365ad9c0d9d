#pragma once
// The exit codes of the README ("Exit codes"), from the type of the error in flight: the one place
// that maps errors to codes (docs/ARCHITECTURE.md, "Bad input, limits and exit codes"; the rule
// for which type to throw: io/include/omni3d/io/error.h). Call it inside a catch block:
//
//   try { ... } catch (...) { return apps::report_current_error(std::cerr); }
//
// CLI11's parse errors are main.cpp's (they print their own message and help).
#include <exception>
#include <filesystem>
#include <ostream>
#include <stdexcept>

#include "omni3d/capture/v4l2_device.h"
#include "omni3d/io/error.h"
#include "omni3d/runner/run.h"

namespace omni3d::apps {

// Prints the current exception's message and returns its exit code: 2 bad input (InputError, a
// filesystem error on a path the checks did not foresee), 3 a failed estimation, 4 a scenario
// check missed, 5 a capture device failed, 1 anything else: a std::logic_error (a library's
// contract broken by its caller: a bug of omni3d, said so) or an unknown error.
inline int report_current_error(std::ostream& err) {
  try {
    throw;
  } catch (const InputError& e) {
    err << "omni3d: error: " << e.what() << "\n";
    return 2;
  } catch (const ChecksFailed& e) {
    err << "omni3d: checks failed: " << e.what() << "\n";
    return 4;
  } catch (const capture::DeviceError& e) {
    err << "omni3d: device error: " << e.what() << "\n";
    return 5;
  } catch (const EstimationError& e) {
    err << "omni3d: estimation failed: " << e.what() << "\n";
    return 3;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that the checks before the work did not foresee.
    err << "omni3d: error: " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const std::logic_error& e) {
    // A library's contract broken by its caller (io/include/omni3d/io/error.h): user input is
    // checked before it reaches a library, so this is a bug of omni3d, not of the input.
    err << "omni3d: internal error (a bug of omni3d; please report it with the command): "
        << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "omni3d: error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    err << "omni3d: internal error (a bug of omni3d; please report it with the command): an "
           "unknown exception\n";
    return 1;
  }
}

}  // namespace omni3d::apps
