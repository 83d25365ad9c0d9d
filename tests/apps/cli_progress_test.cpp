// Issue 24 part 4: calibrate, stereo-calibrate, slam and render show a progress line (done /
// total, rate, time left, rewritten in place with '\r') when stderr is a terminal, and nothing of
// it when stderr is a file or with --quiet. The terminal is a pseudo-terminal made by script(1).
// Inputs: the cli_stereo fixture's renders and rig (make_inputs.sh).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using test_support::CliResult;

const fs::path& inputs() { return test_support::cli_stereo_inputs(); }

std::string images(const std::string& sensor) {
  std::string out;
  for (int i = 0; i < 3; ++i) {
    out += " " + (inputs() / test_support::rendered_frame("r", i, sensor)).string();
  }
  return out;
}

// The four commands, each writing into `dir`.
struct Command {
  const char* name;
  std::string args;
  std::string line;  // what its progress line says when it is done
};
std::vector<Command> commands(const fs::path& dir) {
  const std::string in = inputs().string();
  return {
      {"render",
       "render " + std::string(OMNI3D_SOURCE_DIR) + "/scenes/stereo_pairs_board.yaml --design " +
           in + "/design_512.yaml --trajectory " + in +
           "/poses_3.yaml --spp-axis 1 --threads 2 --out " + (dir / "r").string(),
       "render: 6/6 images"},
      {"calibrate",
       "calibrate --images" + images("low") + " --board 9x6 --square 0.04 --out " +
           (dir / "c.yaml").string(),
       "calibrate: 3/3 images searched"},
      {"stereo-calibrate",
       "stereo-calibrate --low" + images("low") + " --high" + images("high") +
           " --board 9x6 --square 0.04 --calib-low " + in + "/calib_512.yaml --calib-high " + in +
           "/calib_512.yaml --out " + (dir / "stereo_calib.yaml").string(),
       "stereo-calibrate: 3/3 pairs"},
      {"slam",
       "slam " + in + "/r --stereo-calib " + in +
           "/stereo_calib_fixture.yaml --max-features 300 --out " + (dir / "s").string(),
       "slam: 3/3 frames"},
  };
}

class CliProgress : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test_support::make_cli_stereo_inputs(); }
  void SetUp() override { dir_ = test_support::fresh_test_folder("cli_progress"); }
  // `omni3d ARGS` on a pseudo-terminal (script -q -c), what the terminal showed.
  std::string on_terminal(const std::string& args) const {
    const fs::path shown = dir_ / "terminal.txt";
    const std::string command = "script -q -e -c \"" + std::string(OMNI3D_BINARY_DIR) +
                                "/apps/omni3d " + args + "\" /dev/null </dev/null >'" +
                                shown.string() + "' 2>&1";
    std::system(command.c_str());
    return test_support::read_text(shown);
  }
  fs::path dir_;
};

TEST_F(CliProgress, ALineRewrittenInPlaceOnATerminal) {
  for (const Command& c : commands(dir_)) {
    SCOPED_TRACE(c.name);
    const std::string shown = on_terminal(c.args);
    const size_t at = shown.find("\r" + c.line);
    ASSERT_NE(at, std::string::npos) << shown;
    const std::string last = shown.substr(at, shown.find('\n', at) - at);
    EXPECT_NE(last.find("/s"), std::string::npos) << last;  // the rate
    EXPECT_NE(last.find("0:00 left"), std::string::npos) << last;
  }
}

TEST_F(CliProgress, NothingWhenStderrIsAFileOrWithQuiet) {
  for (const Command& c : commands(dir_)) {
    SCOPED_TRACE(c.name);
    const CliResult r = test_support::run_omni3d(dir_, c.args);  // stderr: a file
    EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(c.line), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(" left"), std::string::npos) << r.err;
    const std::string quiet = on_terminal(c.args + " --quiet");
    EXPECT_EQ(quiet.find(c.line), std::string::npos) << quiet;
    EXPECT_EQ(quiet.find(" left"), std::string::npos) << quiet;
  }
}

}  // namespace
}  // namespace omni3d
