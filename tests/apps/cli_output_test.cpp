// Issue 16 items 1 and 11, issue 14 item 4, through the real binary: output folders that omni3d
// did not write are never replaced, every output path and numeric flag is checked before any
// work, and each problem is exit status 2 with one sentence naming the path or flag. Inputs: the
// renders of the cli_stereo fixture (make_inputs.sh). Full and read-only disks are real tmpfs
// mounts in a private mount namespace (unshare -m); the tests that need one are skipped where
// mounting is not allowed.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "cli.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using test_support::CliResult;
using test_support::with_tmpfs;

const fs::path& inputs() { return test_support::cli_stereo_inputs(); }

const std::string kScene = std::string(OMNI3D_SOURCE_DIR) + "/scenes/stereo_pairs_board.yaml";

std::string render_args() {
  return "render " + kScene + " --design " + (inputs() / "design_512.yaml").string() +
         " --spp-axis 1 --quiet --threads 1";
}

std::string frame(int index, const std::string& sensor) {
  return (inputs() / test_support::rendered_frame("r", index, sensor)).string();
}

std::string images(const std::string& sensor) {
  return frame(0, sensor) + " " + frame(1, sensor) + " " + frame(2, sensor);
}

using test_support::tree;

class CliOutput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test_support::make_cli_stereo_inputs(); }

  // Each test works in a fresh folder holding a file `a` and a folder `s` with a file in it.
  void SetUp() override {
    dir_ = test_support::fresh_test_folder("cli_output");
    fs::create_directories(dir_ / "s");
    std::ofstream(dir_ / "a") << "user data\n";
    std::ofstream(dir_ / "s" / "notes.txt") << "user data\n";
  }

  CliResult omni3d(const std::string& args, const std::string& prefix = "") const {
    return test_support::run_omni3d(dir_, args, prefix);
  }

  // Exit status 2, `lines` lines on stderr (our errors: one sentence) holding `part`, and the
  // folder as it was.
  void expect_refused(const std::string& args, const std::string& part, int lines = 1,
                      const std::string& prefix = "") const {
    SCOPED_TRACE(args);
    const std::vector<std::string> before = tree(dir_);
    const CliResult r = omni3d(args, prefix);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), lines) << r.err;
    EXPECT_EQ(tree(dir_), before);
    EXPECT_EQ(test_support::read_text(dir_ / "a"), "user data\n");
  }

  fs::path dir_;
};

TEST_F(CliOutput, RenderRefusesTheWorkingDirectoryAndTheFoldersAboveIt) {
  // The issue's reproducer: `--out .` emptied the folder, then failed with "Device or resource
  // busy". Also `..`, a trailing slash and `/`.
  const std::string self = "../" + dir_.filename().string();
  for (const std::string& out : std::vector<std::string>{".", "./", "..", self, self + "/", "/",
                                                         dir_.parent_path().string()}) {
    expect_refused(render_args() + " --out " + out, "is the working directory or a folder above");
  }
}

TEST_F(CliOutput, RenderRefusesTheHomeFolderAFileAndAForeignFolder) {
  fs::create_directory(dir_ / "home");
  expect_refused(render_args() + " --out home", "is the home folder", 1,
                 "HOME=" + (dir_ / "home").string());
  expect_refused(render_args() + " --out a", "'a' is a file, not a folder");
  expect_refused(render_args() + " --out s", "'s' holds files that omni3d did not write");
  expect_refused(render_args() + " --out s/", "'s/' holds files that omni3d did not write");
}

TEST_F(CliOutput, EveryFolderCommandRefusesTheWorkingDirectory) {
  const std::string rig = (inputs() / "design_512.yaml").string();
  const std::string scenario =
      std::string(OMNI3D_SOURCE_DIR) + "/scenarios/model/mirror_fidelity.yaml";
  for (const std::string& command : std::vector<std::string>{
           "export-pov " + kScene + " --design " + rig,
           "compare-renderers " + kScene + " --design " + rig,
           "epipolar --stereo-calib " + (inputs() / "stereo_calib_fixture.yaml").string() +
               " --low " + frame(0, "low") + " --high " + frame(0, "high") + " --pixels 300,200",
           "run " + scenario}) {
    expect_refused(command + " --out .", "is the working directory or a folder above it");
    expect_refused(command + " --out s", "holds files that omni3d did not write");
  }
}

TEST_F(CliOutput, RenderReplacesItsOwnOutputAndCleansUpAfterAKilledRun) {
  ASSERT_EQ(omni3d(render_args() + " --out seq").status, 0);
  EXPECT_TRUE(fs::exists(dir_ / "seq" / ".omni3d-output"));
  // What a run killed while staging leaves (999999999 is above Linux's largest PID).
  fs::create_directories(dir_ / "seq.partial-999999999" / "frames");
  std::ofstream(dir_ / "seq.partial-999999999" / ".omni3d-output");
  const CliResult again = omni3d(render_args() + " --out seq/ --seed 2");
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(fs::exists(dir_ / "seq.partial-999999999"), false);
  for (const std::string& name : tree(dir_)) {
    EXPECT_EQ(name.find(".partial-"), std::string::npos) << name;
    EXPECT_EQ(name.find(".old-"), std::string::npos) << name;
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
  }
  EXPECT_TRUE(fs::exists(dir_ / "seq" / "truth.json"));
}

TEST_F(CliOutput, FlagErrorsOfCli11ExitWith2) {
  // CLI11 adds "Run with --help for more information." (a second line).
  expect_refused("render " + kScene + " --out x", "--design is required", 2);  // was 106
  expect_refused(render_args() + " --out x --spp-axis 0", "--spp-axis", 2);    // was 105
  expect_refused("calibrate --corners c.yaml --board 9x6 --square abc --out c.yaml", "--square",
                 2);                                                               // was 105
  expect_refused(render_args() + " --out x --no-such-flag", "--no-such-flag", 2);  // was 109
  expect_refused(render_args() + " --out x --seed -1", "--seed", 2);  // was seed 2^64 - 1
  const CliResult help = omni3d("render --help");
  EXPECT_EQ(help.status, 0);
}

TEST_F(CliOutput, ImpossibleBoardsAreRefusedBeforeAnyImageIsRead) {
  // Was a raw OpenCV error, status 1. The image is not even read: it does not exist.
  for (const std::string& board : std::vector<std::string>{"2x2", "2x9", "9x1", "0x5", "3x"}) {
    expect_refused(
        "calibrate --images nothere.png --board " + board + " --square 0.04 --out c.yaml",
        "command line: --board: ");
    expect_refused("stereo-calibrate --low " + frame(0, "low") + " --high " + frame(0, "high") +
                       " --board " + board + " --square 0.04 --out stereo_calib.yaml",
                   "command line: --board: ");
  }
  expect_refused("calibrate --images nothere.png --board 2x9 --square 0.04 --out c.yaml",
                 "--board: a board is found in images only with at least 3x3 inner corners "
                 "(OpenCV's findChessboardCornersSB), got 2x9");
}

TEST_F(CliOutput, NumericFlagsAreCheckedBeforeAnyWork) {
  // --huber nan was refused only after detection had run (and written --corners-out).
  const std::string calibrate = "calibrate --images " + images("low") +
                                " --board 9x6 --square 0.04 --out c.yaml --corners-out k.yaml";
  expect_refused(calibrate + " --huber nan", "--huber", 2);
  expect_refused(calibrate + " --huber -1", "--huber", 2);
  expect_refused(calibrate + " --principal-point nan,3", "--principal-point");
  // Issue 28: named by the flag (was "options: fix: ..."), before any image is read.
  expect_refused(calibrate + " --fix k9", "command line: --fix: unknown parameter 'k9'");
  expect_refused(calibrate + " --free k6", "command line: --free: unknown parameter 'k6'");
  expect_refused("calibrate --images " + images("low") + " --board 9x6 --square nan --out c.yaml",
                 "--square", 2);
  expect_refused("stereo-calibrate --low " + images("low") + " --high " + images("high") +
                     " --board 9x6 --square 0.04 --huber nan --out stereo_calib.yaml",
                 "--huber", 2);
  expect_refused(render_args() + " --out x --read-noise nan", "--read-noise", 2);
  expect_refused(render_args() + " --out x --blur inf", "--blur", 2);
  expect_refused("export-pov " + kScene + " --design " + (inputs() / "design_512.yaml").string() +
                     " --out x --exposure nan",
                 "--exposure", 2);
  expect_refused("epipolar --stereo-calib " + (inputs() / "stereo_calib_fixture.yaml").string() +
                     " --low " + frame(0, "low") + " --high " + frame(0, "high") +
                     " --pixels nan,nan --out x",
                 "--pixels");
}

TEST_F(CliOutput, EveryFileOutputIsCheckedBeforeAnyWork) {
  // An unwritable --opencv-out failed after CALIB.yaml had been written.
  const std::string calibrate =
      "calibrate --images " + images("low") + " --board 9x6 --square 0.04 ";
  expect_refused(calibrate + "--out c.yaml --opencv-out missing/o.yaml",
                 "--opencv-out: 'missing/o.yaml' cannot be written: its folder 'missing' does not "
                 "exist; create it first");
  expect_refused(calibrate + "--out c.yaml --kalibr-out s", "--kalibr-out: 's' is a folder");
  expect_refused(calibrate + "--out c.yaml --corners-out c.yaml", "is also given to --out");
  // `--out DIR` and `--out ""` left X.tmp-PID behind.
  expect_refused(calibrate + "--out s", "--out: 's' is a folder; give the name of a file");
  expect_refused(calibrate + "--out ''", "--out: the path is empty");
  expect_refused(calibrate + "--out /dev/null", "is not a regular file");
  expect_refused("stereo-calibrate --low " + images("low") + " --high " + images("high") +
                     " --board 9x6 --square 0.04 --out s",
                 "'s' is a folder");
}

TEST_F(CliOutput, OverLongOutputsAreOneSentence) {
  const std::string long_name(300, 'n');
  expect_refused(render_args() + " --out " + long_name, "has a name of 300 characters");
  expect_refused("calibrate --images " + images("low") + " --board 9x6 --square 0.04 --out " +
                     std::string(3000, 'p') + "/" + std::string(2000, 'q'),
                 "is too long (5001 characters");
}

TEST_F(CliOutput, AReadOnlyOutputIsOneSentence) {
  const auto r = with_tmpfs(dir_, "size=1m,ro", "true", render_args() + " --out mnt/seq");
  if (!r) GTEST_SKIP() << "cannot mount a tmpfs here (unshare -m)";
  EXPECT_EQ(r->status, 2) << r->err;
  EXPECT_EQ(std::count(r->err.begin(), r->err.end(), '\n'), 2) << r->err;
  EXPECT_NE(r->err.find("--out: 'mnt/seq' cannot be written: the folder 'mnt' is on a read-only "
                        "file system; choose another path"),
            std::string::npos)
      << r->err;
}

TEST_F(CliOutput, AFullDiskIsOneSentenceBeforeTheWork) {
  const auto r = with_tmpfs(dir_, "size=64k", "{ cat /dev/zero > mnt/filler 2>/dev/null; true; }",
                            render_args() + " --out mnt/seq");
  if (!r) GTEST_SKIP() << "cannot mount a tmpfs here (unshare -m)";
  EXPECT_EQ(r->status, 2) << r->err;
  EXPECT_NE(r->err.find("--out: 'mnt/seq' cannot be written: the disk holding 'mnt' is full; free "
                        "some space or choose another path\nleft: filler \n"),
            std::string::npos)
      << r->err;
}

TEST_F(CliOutput, ARenderLargerThanTheFreeDiskIsRefusedAndLeavesNothing) {
  // 200 kB free, a render of up to 2.6 MB: refused by the disk-space check before anything is
  // staged (io/limits.h check_disk_space). A write that fails part way is covered at the write
  // seam (StagingDirTest.AFailedFileWriteLeavesNoTemporaryFile).
  const auto r = with_tmpfs(dir_, "size=200k", "true", render_args() + " --out mnt/seq");
  if (!r) GTEST_SKIP() << "cannot mount a tmpfs here (unshare -m)";
  EXPECT_EQ(r->status, 2) << r->err;
  EXPECT_NE(r->err.find("mnt/seq: needs up to "), std::string::npos) << r->err;
  EXPECT_NE(r->err.find(" are free on its disk\nleft: \n"), std::string::npos)
      << r->err;  // nothing staged is left on the disk
  EXPECT_EQ(std::count(r->err.begin(), r->err.end(), '\n'), 2) << r->err;
}

}  // namespace
}  // namespace omni3d
