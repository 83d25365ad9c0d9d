// The README's exit codes from the error in flight (apps/exit_codes.h), one case per code,
// including 1, which no input reaches through the command line (an internal error: a bug).
#include "exit_codes.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <system_error>

namespace omni3d::apps {
namespace {

template <class Error>
int code_of(const Error& error, std::string* message) {
  std::ostringstream err;
  int code = -1;
  try {
    throw error;
  } catch (...) {
    code = report_current_error(err);
  }
  *message = err.str();
  return code;
}

TEST(ExitCodes, EachErrorTypeGetsItsReadmeCodeAndOneLine) {
  std::string message;
  EXPECT_EQ(code_of(InputError("scene.yaml", 3, "objects[0].size", "must be > 0"), &message), 2);
  EXPECT_NE(message.find("omni3d: error: scene.yaml"), std::string::npos) << message;
  EXPECT_EQ(code_of(FlagError("--board", "give COLSxROWS"), &message), 2);
  EXPECT_NE(message.find("--board"), std::string::npos) << message;
  const std::filesystem::filesystem_error denied(
      "open", "/no/such", std::make_error_code(std::errc::permission_denied));
  EXPECT_EQ(code_of(denied, &message), 2);
  EXPECT_NE(message.find("/no/such: "), std::string::npos) << message;
  EXPECT_EQ(code_of(EstimationError("too few views"), &message), 3);
  EXPECT_NE(message.find("estimation failed: too few views"), std::string::npos) << message;
  EXPECT_EQ(code_of(ChecksFailed("1 of 3 checks failed"), &message), 4);
  EXPECT_EQ(code_of(capture::DeviceError("/dev/video0", "busy"), &message), 5);
  EXPECT_NE(message.find("/dev/video0"), std::string::npos) << message;
  EXPECT_EQ(code_of(std::invalid_argument("options: threads must be >= 1"), &message), 1);
  EXPECT_NE(message.find("internal error (a bug of omni3d"), std::string::npos) << message;
  EXPECT_EQ(code_of(std::runtime_error("out of luck"), &message), 1);
  EXPECT_EQ(code_of(42, &message), 1);
  EXPECT_NE(message.find("unknown exception"), std::string::npos) << message;
  // One line each.
  EXPECT_EQ(message.find('\n'), message.size() - 1);
}

}  // namespace
}  // namespace omni3d::apps
