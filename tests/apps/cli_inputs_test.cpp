// Issue 22 items 1, 2 and 7, through the real binary: no output of any subcommand may be, hold or
// lie inside one of its inputs (each is refused before any work, exit status 2, with one sentence
// naming both paths, and the inputs stay byte for byte); a link planted at a staging name is never
// followed; an empty mount point as --out is refused before the work. Inputs: copies of the
// cli_stereo fixture's (make_inputs.sh) in each test's own folder, under in/, which holds omni3d's
// marker as a run's output folder would (so only the new rule keeps it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using test_support::CliResult;

const std::string kScene = std::string(OMNI3D_SOURCE_DIR) + "/scenes/stereo_pairs_board.yaml";

std::string low(int i) { return "in/" + test_support::rendered_frame("r", i, "low"); }
std::string high(int i) { return "in/" + test_support::rendered_frame("r", i, "high"); }

// FNV-1a over every name below `folder` (sorted) with its kind and its bytes or link target.
std::uint64_t checksum(const fs::path& folder) {
  std::vector<fs::path> entries;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) entries.push_back(entry);
  std::sort(entries.begin(), entries.end());
  std::uint64_t hash = 1469598103934665603ULL;
  const auto add = [&](const std::string& text) {
    for (const unsigned char c : text) hash = (hash ^ c) * 1099511628211ULL;
    hash = (hash ^ 0xff) * 1099511628211ULL;
  };
  for (const fs::path& entry : entries) {
    add(fs::relative(entry, folder).string());
    if (fs::is_symlink(fs::symlink_status(entry))) {
      add("link " + fs::read_symlink(entry).string());
    } else if (fs::is_regular_file(entry)) {
      add("file " + test_support::read_text(entry));
    } else {
      add("folder");
    }
  }
  return hash;
}

class CliInputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test_support::make_cli_stereo_inputs(); }

  // A fresh folder holding in/: the fixture's render r/, its rig, poses and calibrations, a copy
  // of the scene, a scenario naming them, two files standing for camera devices, the marker.
  void SetUp() override {
    dir_ = test_support::fresh_test_folder("cli_inputs");
    fs::create_directories(dir_ / "in");
    const fs::path& fixture = test_support::cli_stereo_inputs();
    fs::copy(fixture / "r", dir_ / "in" / "r", fs::copy_options::recursive);
    for (const char* name :
         {"design_512.yaml", "poses_3.yaml", "calib_512.yaml", "stereo_calib_fixture.yaml"}) {
      fs::copy_file(fixture / name, dir_ / "in" / name);
    }
    fs::copy_file(kScene, dir_ / "in" / "scene.yaml");
    std::ofstream(dir_ / "in" / "scenario.yaml")
        << "name: inputs\ndescription: \"a render stage\"\nseed: 1\nstages:\n"
           "  - name: render\n    type: render\n    params:\n      scene: in/scene.yaml\n"
           "      design: in/design_512.yaml\n      trajectory: in/poses_3.yaml\n"
           "      samples_per_axis: 1\n      bits: \"16\"\n";
    std::ofstream(dir_ / "in" / "video0") << "a camera\n";
    std::ofstream(dir_ / "in" / "video1") << "a camera\n";
    std::ofstream(dir_ / "in" / ".omni3d-output") << "written by omni3d\n";
    before_ = checksum(dir_ / "in");
  }

  CliResult omni3d(const std::string& args, const std::string& prefix = "") const {
    return test_support::run_omni3d(dir_, args, prefix);
  }

  // Exit status 2 with one line on stderr holding `part`, and in/ byte for byte as it was.
  void expect_refused(const std::string& args, const std::string& part = "") const {
    SCOPED_TRACE(args);
    const CliResult r = omni3d(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(checksum(dir_ / "in"), before_) << "the inputs changed";
  }

  fs::path dir_;
  std::uint64_t before_ = 0;
};

const std::string kEpipolar = "epipolar --stereo-calib in/stereo_calib_fixture.yaml --low " +
                              low(0) + " --high " + high(0) + " --pixels 300,200";

TEST_F(CliInputs, TheIssuesReproducersAreRefusedAndTheInputsKept) {
  expect_refused("slam in/r --stereo-calib in/stereo_calib_fixture.yaml --out in/r",
                 "command line: --out: 'in/r' is the input 'in/r' (SEQUENCE); omni3d never writes "
                 "over or beside what it reads, so choose an output outside every input");
  expect_refused(kEpipolar + " --out in/r",
                 "--out: 'in/r' holds the input '" + low(0) + "' (--low)");
  expect_refused(
      "calibrate --sequence in/r --realtime --views-out in/r --board 9x6 --square 0.04 "
      "--out c.yaml",
      "--views-out: 'in/r' is the input 'in/r' (--sequence)");
  expect_refused("stereo-calibrate --low " + low(0) + " " + low(1) + " --high " + high(0) + " " +
                     high(1) + " --board 9x6 --square 0.04 --out " + low(0),
                 "--out: '" + low(0) + "' is the input '" + low(0) + "' (--low)");
  EXPECT_FALSE(fs::exists(dir_ / "c.yaml"));
}

// The issue's property: for every subcommand that writes and each of its inputs, the output set
// to that input, to the folder holding it and to a path inside it is refused, the inputs kept.
TEST_F(CliInputs, NoOutputOfAnyCommandMayBeHoldOrLieInsideAnInput) {
  struct Command {
    std::string args;  // {} stands for the output
    std::vector<std::string> inputs;
  };
  // Every subcommand that writes and each of its output flags; the inputs of one kind (the
  // files of a SceneFlags, the images of a list) share one code path, so one of each is run (each
  // run costs about 0.3 s of CPU, most of it loading omni3d's libraries).
  const std::string scene =
      "in/scene.yaml --design in/design_512.yaml --trajectory in/poses_3.yaml ";
  const std::string board = " --board 9x6 --square 0.04 ";
  const std::string run = "run in/scenario.yaml --repo . ";
  const std::vector<Command> commands = {
      {"render " + scene + "--spp-axis 1 --quiet --out {}",
       {"in/scene.yaml", "in/design_512.yaml", "in/poses_3.yaml"}},
      {"export-pov " + scene + "--out {}", {"in/scene.yaml"}},
      {"compare-renderers " + scene + "--out {}", {"in/design_512.yaml"}},
      {kEpipolar + " --out {}", {"in/stereo_calib_fixture.yaml", low(0), high(0)}},
      {"calibrate --images " + low(0) + " " + low(1) + board + "--out {}", {low(1)}},
      {"calibrate --images " + low(0) + board + "--out c.yaml --opencv-out {}", {low(0)}},
      {"calibrate --sequence in/r" + board + "--out {}", {"in/r"}},
      {"calibrate --sequence in/r --realtime" + board + "--out c.yaml --views-out {}", {"in/r"}},
      {"stereo-calibrate --low " + low(0) + " --high " + high(0) + board +
           "--min-pairs 1 --calib-low in/calib_512.yaml --calib-high in/calib_512.yaml --out {}",
       {low(0), high(0), "in/calib_512.yaml"}},
      {"stereo-calibrate --sequence in/r" + board + "--out {}", {"in/r"}},
      {"slam in/r --stereo-calib in/stereo_calib_fixture.yaml --out {}",
       {"in/r", "in/stereo_calib_fixture.yaml"}},
      {"slam --live --low in/video0 --high in/video1 --stereo-calib in/stereo_calib_fixture.yaml "
       "--out o "
       "--record {}",
       {"in/video0"}},
      {"capture --low in/video0 --high in/video1 --out {}", {"in/video1"}},
      {run + "--out {}", {"in/scenario.yaml", "in/scene.yaml"}},
      {run + "--out o --variant-cache {}", {"in/scenario.yaml"}},
      {run + "--out o --check --update-baseline --baseline {}", {"in/design_512.yaml"}},
  };
  int refused = 0;
  for (const Command& command : commands) {
    for (const std::string& input : command.inputs) {
      for (const std::string& out : {input, fs::path(input).parent_path().string(), input + "/x"}) {
        std::string args = command.args;
        args.replace(args.find("{}"), 2, out);
        const CliResult r = omni3d(args);
        EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
        ASSERT_EQ(checksum(dir_ / "in"), before_) << args << ": the inputs changed";
        ++refused;
      }
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  EXPECT_FALSE(fs::exists(dir_ / "c.yaml"));
  std::cout << "[ figure ] " << refused << " outputs over " << commands.size()
            << " command lines refused, the inputs unchanged\n";
}

// Issue 22 item 2 through the shell: `exec` keeps the shell's PID, so the link is planted at the
// very name (OUT.partial-<PID>) that omni3d's own staging folder had.
TEST_F(CliInputs, ALinkAtTheOwnStagingNameIsNotFollowed) {
  fs::create_directories(dir_ / "victim" / "deep");
  std::ofstream(dir_ / "victim" / "notes.txt") << "user data\n";
  std::ofstream(dir_ / "victim" / "deep" / "more.txt") << "user data\n";
  const std::uint64_t victim = checksum(dir_ / "victim");
  const CliResult r = omni3d(kEpipolar + " --out out", "ln -s victim out.partial-$$ && exec");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(checksum(dir_ / "victim"), victim);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "epipolar_low.png"));
  // A real folder of that name without the marker was emptied the same way.
  const CliResult again =
      omni3d(kEpipolar + " --out theirs",
             "mkdir theirs.partial-$$ && echo data > theirs.partial-$$/n && exec");
  EXPECT_EQ(again.status, 0) << again.err;
  int theirs = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("theirs.partial-", 0) == 0) {
      ++theirs;
      EXPECT_EQ(test_support::read_text(entry.path() / "n"), "data\n") << name;
    }
  }
  EXPECT_EQ(theirs, 1);
}

// The last Low bullet of issue 22: the output goes where `mkdir link/../x` would make it.
TEST_F(CliInputs, ALinkBeforeDotDotIsResolvedAsTheShellWould) {
  fs::create_directories(dir_ / "sub" / "deep");
  fs::create_directory_symlink("sub/deep", dir_ / "link");
  const CliResult r = omni3d(kEpipolar + " --out link/../x");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "sub" / "x" / "epipolar_low.png"));
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

// Issue 22 item 7: an empty mount point (a container's volume) as --out failed only after the
// work ("cannot replace: Device or resource busy"). A tmpfs in a private mount namespace; skipped
// where mounting is not allowed.
TEST_F(CliInputs, AnEmptyMountPointIsRefusedBeforeTheWork) {
  fs::create_directories(dir_ / "mnt");
  const std::string probe = "unshare -m sh -c 'mount -t tmpfs -o size=64k tmpfs " +
                            (dir_ / "mnt").string() + "' 2>/dev/null";
  if (std::system(probe.c_str()) != 0) GTEST_SKIP() << "cannot mount a tmpfs here (unshare -m)";
  const CliResult r =
      omni3d(kEpipolar + " --out mnt",
             "unshare -m sh -c 'mount -t tmpfs -o size=1m tmpfs mnt && exec \"$0\" \"$@\"'");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err,
            "omni3d: error: command line: --out: 'mnt' is a mount point, which omni3d cannot "
            "replace (it swaps a finished folder in by renaming); give a new folder in it, e.g. "
            "'mnt/out'\n");
}

}  // namespace
}  // namespace omni3d
