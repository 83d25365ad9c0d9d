// The error types of the error rule (io/include/omni3d/io/error.h): what each names.
#include <gtest/gtest.h>

#include "omni3d/io/error.h"

namespace omni3d {
namespace {

TEST(InputError, NamesFileLineAndKey) {
  const InputError e("scenes/room.yaml", 12, "objects[3].size", "must be > 0, got -1");
  EXPECT_STREQ(e.what(), "scenes/room.yaml:12: objects[3].size: must be > 0, got -1");
  EXPECT_EQ(e.file(), "scenes/room.yaml");
  EXPECT_EQ(e.line(), 12);
  const InputError whole("calib.yaml", 0, "", "cannot be read");
  EXPECT_STREQ(whole.what(), "calib.yaml: cannot be read");
}

TEST(FlagError, NamesTheFlagAndNoFile) {
  const FlagError e("--board", "expected COLSxROWS, got '9'");
  EXPECT_STREQ(e.what(), "command line: --board: expected COLSxROWS, got '9'");
  EXPECT_TRUE(e.file().empty());
  EXPECT_EQ(e.flag(), "--board");
  EXPECT_EQ(e.line(), 0);
  // A flag error is bad input: code that catches InputError (exit 2) catches it too.
  const InputError& as_input = e;
  EXPECT_EQ(as_input.key(), "--board");
  const FlagError command("", "unknown command 'x'");
  EXPECT_STREQ(command.what(), "command line: unknown command 'x'");
}

}  // namespace
}  // namespace omni3d
