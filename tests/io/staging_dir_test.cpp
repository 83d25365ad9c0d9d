// Output folders and files (atomic_file.h): a folder is replaced only when omni3d wrote it, by
// swapping names; what killed runs left is cleaned up; a failed write leaves nothing.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/output_path.h"
#include "temp_folder.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using StagingDirTest = test_support::TempFolderTest;

std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

void build(const fs::path& folder, const std::string& text) {
  StagingDir out(folder);
  write_file_atomic(out.path() / "result.txt", text);
  out.commit();
}

TEST_F(StagingDirTest, ACommittedFolderHoldsTheMarkerAndReplacesOnlyItsOwnKind) {
  build("out", "first");
  EXPECT_TRUE(is_omni3d_output_folder("out"));
  build("out/", "second");  // a trailing separator names the same folder, not one inside it
  EXPECT_EQ(read("out/result.txt"), "second");
  EXPECT_EQ(names_in("out"), (std::vector<std::string>{kOutputMarker, "result.txt"}));
  EXPECT_EQ(names_in("."), (std::vector<std::string>{"out"}));  // no staging or old folder
}

TEST_F(StagingDirTest, TheReproducerOfIssue16KeepsTheWorkingDirectory) {
  // `render --out .` in a folder holding a file `a` and a folder `s` emptied it.
  write("a", "user data");
  fs::create_directory("s");
  for (const std::string& folder :
       std::vector<std::string>{".", "..", "./", dir_.string() + "/", "/"}) {
    SCOPED_TRACE(folder);
    EXPECT_THROW(StagingDir{folder}, InputError);
  }
  EXPECT_EQ(names_in("."), (std::vector<std::string>{"a", "s"}));
  EXPECT_EQ(read("a"), "user data");
}

TEST_F(StagingDirTest, FoldersAndFilesThatOmni3dDidNotWriteAreNotTouched) {
  write("theirs/notes.txt", "user data");
  write("file", "user data");
  EXPECT_THROW(StagingDir{"theirs"}, InputError);
  EXPECT_THROW(StagingDir{"file"}, InputError);
  EXPECT_EQ(read("theirs/notes.txt"), "user data");
  EXPECT_EQ(read("file"), "user data");
  EXPECT_EQ(names_in("."), (std::vector<std::string>{"file", "theirs"}));
}

TEST_F(StagingDirTest, AFolderFilledDuringTheWorkIsNotReplacedAtCommit) {
  StagingDir out("out");
  write("out/notes.txt", "user data, written while omni3d worked");
  EXPECT_THROW(out.commit(), InputError);
  EXPECT_EQ(read("out/notes.txt"), "user data, written while omni3d worked");
}

TEST_F(StagingDirTest, AnUncommittedStagingFolderIsRemoved) {
  build("out", "first");
  {
    StagingDir out("out");
    write_file_atomic(out.path() / "result.txt", "never committed");
  }
  EXPECT_EQ(read("out/result.txt"), "first");
  EXPECT_EQ(names_in("."), (std::vector<std::string>{"out"}));
}

TEST_F(StagingDirTest, StagingFoldersOfKilledRunsAreRemovedByTheNextRun) {
  const std::string dead = std::to_string(dead_pid());
  write("out.partial-" + dead + "/" + kOutputMarker, "");
  write("out.partial-" + dead + "/frames/000000_low.png", "half");
  fs::create_directory("out.partial-" + std::to_string(dead_pid()));  // killed before the marker
  build("out", "new");
  EXPECT_EQ(names_in("."), (std::vector<std::string>{"out"}));
}

TEST_F(StagingDirTest, StagingFoldersOfRunningProcessesAndOfOthersAreLeftAlone) {
  const std::string running = std::to_string(::getppid());
  write("out.partial-" + running + "/" + kOutputMarker, "");
  const std::string dead = std::to_string(dead_pid());
  write("out.partial-" + dead + "/notes.txt", "user data named like a staging folder");
  write("out.partial-x/notes.txt", "user data");
  build("out", "new");
  std::vector<std::string> expected = {"out", "out.partial-" + dead, "out.partial-" + running,
                                       "out.partial-x"};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names_in("."), expected);
}

// Issue 22 item 2: a link (or a folder without the marker) at OUT.partial-<own PID>, the name of
// older versions' own staging folder, was walked through and emptied.
TEST_F(StagingDirTest, NothingAtTheOwnStagingNameIsFollowedOrRemoved) {
  write("victim/notes.txt", "user data");
  write("victim/deep/more.txt", "user data");
  fs::create_directory_symlink("victim", "out.partial-" + std::to_string(::getpid()));
  write("other.partial-" + std::to_string(::getpid()) + "/notes.txt", "user data");
  build("out", "new");
  build("other", "new");
  EXPECT_EQ(read("victim/notes.txt"), "user data");
  EXPECT_EQ(read("victim/deep/more.txt"), "user data");
  EXPECT_TRUE(fs::is_symlink("out.partial-" + std::to_string(::getpid())));
  EXPECT_EQ(read("other.partial-" + std::to_string(::getpid()) + "/notes.txt"), "user data");
  EXPECT_EQ(read("out/result.txt"), "new");
}

TEST_F(StagingDirTest, TheStagingFolderIsNewUnderANameThatCannotBeGuessed) {
  const std::string prefix = "out.partial-" + std::to_string(::getpid()) + "-";
  std::vector<std::string> names;
  for (int i = 0; i < 2; ++i) {
    StagingDir out("out");
    const std::string name = out.path().filename().string();
    ASSERT_EQ(name.substr(0, prefix.size()), prefix);
    EXPECT_EQ(name.size(), prefix.size() + 12) << name;  // 48 random bits in hex
    EXPECT_EQ(name.find_first_not_of("0123456789abcdef", prefix.size()), std::string::npos);
    names.push_back(name);
  }
  EXPECT_NE(names[0], names[1]);
  EXPECT_EQ(names_in("."), std::vector<std::string>{});
}

TEST_F(StagingDirTest, RemovingAStaleStagingFolderNeverFollowsALink) {
  write("victim/notes.txt", "user data");
  const std::string dead = std::to_string(dead_pid());
  const std::string stale = "out.partial-" + dead + "-00000000beef";
  write(stale + "/" + kOutputMarker, "");
  fs::create_directory_symlink(dir_ / "victim", stale + "/frames");
  fs::create_symlink(dir_ / "victim" / "notes.txt", stale + "/truth.json");
  // A stale name that is itself a link to a folder of omni3d's is left alone (omni3d makes none).
  write(std::string("theirs/") + kOutputMarker, "");
  write("theirs/result.txt", "user data");
  fs::create_directory_symlink("theirs", "out.partial-" + dead);
  build("out", "new");
  EXPECT_FALSE(fs::exists(fs::symlink_status(stale)));
  EXPECT_EQ(read("victim/notes.txt"), "user data");
  EXPECT_EQ(read("theirs/result.txt"), "user data");
  EXPECT_TRUE(fs::is_symlink("out.partial-" + dead));
  std::vector<std::string> expected = {"out", "out.partial-" + dead, "theirs", "victim"};
  EXPECT_EQ(names_in("."), expected);
}

TEST_F(StagingDirTest, AnOutputSetAsideByAKilledCommitIsPutBack) {
  // Killed between "old output aside" and "new output in" (file systems without an atomic
  // exchange): the previous complete output comes back, the new one is rebuilt.
  const std::string dead = std::to_string(dead_pid());
  write("out.old-" + dead + "/" + kOutputMarker, "");
  write("out.old-" + dead + "/result.txt", "previous");
  {
    StagingDir out("out");
    EXPECT_EQ(read("out/result.txt"), "previous");
  }
  EXPECT_EQ(names_in("."), (std::vector<std::string>{"out"}));
}

TEST_F(StagingDirTest, AFailedFileWriteLeavesNoTemporaryFile) {
  fs::create_directory("calib.yaml");
  EXPECT_THROW(write_file_atomic("calib.yaml", "x"), InputError);
  EXPECT_THROW(write_file_atomic("", "x"), InputError);
  EXPECT_THROW(write_file_atomic("out/", "x"), InputError);
  EXPECT_EQ(names_in("."), (std::vector<std::string>{"calib.yaml"}));
  EXPECT_TRUE(fs::is_empty("calib.yaml"));
}

TEST_F(StagingDirTest, AFileIsReplacedWhole) {
  write_file_atomic("a/b.txt", "first");
  write_file_atomic("a/b.txt", "second");
  EXPECT_EQ(read("a/b.txt"), "second");
  EXPECT_EQ(names_in("a"), (std::vector<std::string>{"b.txt"}));
}

TEST_F(StagingDirTest, AnOutputRootKeepsOtherOutputsAndRefusesForeignFolders) {
  prepare_output_root("runs", "--out");
  build("runs/table1", "one");
  prepare_output_root("runs", "--out");
  EXPECT_EQ(read("runs/table1/result.txt"), "one");
  write("theirs/notes.txt", "user data");
  EXPECT_THROW(prepare_output_root("theirs", "--out"), InputError);
  EXPECT_THROW(prepare_output_root(".", "--out"), InputError);
  EXPECT_FALSE(fs::exists(std::string("theirs/") + kOutputMarker));
}

}  // namespace
}  // namespace omni3d
