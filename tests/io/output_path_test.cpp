// The checks of output paths before any work (output_path.h): each refusal is an InputError
// naming the flag, with one sentence naming the path and what to do.
#include "omni3d/io/output_path.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <functional>

#include "omni3d/io/error.h"
#include "temp_folder.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using OutputPath = test_support::TempFolderTest;

// Expects `check` to throw a FlagError for `flag` whose message holds `part`.
void expect_refused(const std::function<void()>& check, const std::string& flag,
                    const std::string& part) {
  try {
    check();
    FAIL() << "accepted; expected an error with '" << part << "'";
  } catch (const FlagError& e) {
    EXPECT_TRUE(e.file().empty()) << e.what();
    EXPECT_EQ(e.flag(), flag) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("command line: " + flag + ": ", 0), 0) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

void expect_file_refused(const fs::path& file, const std::string& part) {
  expect_refused([&] { check_output_file(file, "--out"); }, "--out", part);
}

void expect_folder_refused(const fs::path& folder, const std::string& part) {
  expect_refused([&] { check_output_folder(folder, "--out"); }, "--out", part);
}

TEST_F(OutputPath, FileOutputsThatCannotBeFilesAreRefused) {
  fs::create_directory("folder");
  expect_file_refused("", "the path is empty");
  expect_file_refused("folder", "'folder' is a folder");
  expect_file_refused("folder/", "names a folder");
  expect_file_refused("folder/..", "names a folder");
  expect_file_refused("/dev/null", "not a regular file");
}

TEST_F(OutputPath, AFileNeedsAnExistingWritableParent) {
  write("file", "x");
  expect_file_refused("missing/calib.yaml", "its folder 'missing' does not exist; create it first");
  expect_file_refused("file/calib.yaml", "'file' is a file, not a folder");
  EXPECT_NO_THROW(check_output_file("calib.yaml", "--out"));
  EXPECT_NO_THROW(check_output_file("file", "--out"));  // an existing file is replaced
  EXPECT_NO_THROW(check_output_file(dir_ / "calib.yaml", "--out"));
}

TEST_F(OutputPath, OverLongPathsAndNamesAreRefused) {
  expect_file_refused(std::string(5000, 'a'), "is too long (5000 characters; at most");
  expect_folder_refused(std::string(5000, 'a'), "is too long (5000 characters; at most");
  expect_file_refused(std::string(300, 'b') + "/c.yaml", "has a name of 300 characters");
  expect_folder_refused("out/" + std::string(250, 'b'), "has a name of 250 characters");
}

TEST_F(OutputPath, TheWorkingDirectoryAndTheFoldersAboveItAreRefused) {
  fs::create_directory("s");
  write("a", "user data");
  const std::string here = dir_.filename().string();
  for (const std::string& folder :
       std::vector<std::string>{".", "./", "..", "../", "../" + here, "../" + here + "/", "/",
                                dir_.string(), dir_.parent_path().string(), "s/.."}) {
    SCOPED_TRACE(folder);
    expect_folder_refused(folder, "is the working directory or a folder above it");
  }
}

TEST_F(OutputPath, TheHomeFolderIsRefusedEvenWhenEmpty) {
  fs::create_directory("home");
  ASSERT_EQ(::setenv("HOME", (dir_ / "home").c_str(), 1), 0);
  expect_folder_refused(dir_ / "home", "is the home folder");
  expect_folder_refused("home/", "is the home folder");
  EXPECT_NO_THROW(check_output_folder("home/out", "--out"));
}

TEST_F(OutputPath, OnlyOmni3dsOwnOrEmptyFoldersMayBeReplaced) {
  write("file", "user data");
  write("theirs/notes.txt", "user data");
  write(std::string("ours/") + kOutputMarker, "");
  write("ours/metrics.json", "{}");
  fs::create_directory("empty");
  fs::create_directory_symlink("ours", "link");
  expect_folder_refused("file", "'file' is a file, not a folder");
  expect_folder_refused("theirs", "holds files that omni3d did not write");
  expect_folder_refused("theirs/", "holds files that omni3d did not write");
  expect_folder_refused("link", "is a symbolic link");
  expect_folder_refused("", "the path is empty");
  EXPECT_NO_THROW(check_output_folder("ours", "--out"));
  EXPECT_NO_THROW(check_output_folder("ours/", "--out"));
  EXPECT_NO_THROW(check_output_folder("empty", "--out"));
  EXPECT_NO_THROW(check_output_folder("new/deeper/out", "--out"));  // created with its parents
  expect_folder_refused("file/out", "'file' is a file, not a folder");
  EXPECT_TRUE(fs::exists("theirs/notes.txt"));
}

TEST_F(OutputPath, TwoOutputsOfOneCommandMustDiffer) {
  expect_refused(
      [] {
        check_distinct_outputs({{"--out", "calib.yaml"}, {"--opencv-out", "./calib.yaml"}});
      },
      "--opencv-out", "'./calib.yaml' is also given to --out; give each output its own file");
  EXPECT_NO_THROW(check_distinct_outputs({{"--out", "a.yaml"}, {"--opencv-out", "b.yaml"}}));
}

TEST_F(OutputPath, TrailingSeparatorsNameTheFolderItself) {
  EXPECT_EQ(output_folder_path("out/"), fs::path("out"));
  EXPECT_EQ(output_folder_path("out//table1/"), fs::path("out/table1"));
  EXPECT_EQ(output_folder_path("out/./"), fs::path("out"));
  EXPECT_EQ(output_folder_path("/"), fs::path("/"));
}

// Issue 22 item 1: an output that is, holds or lies inside an input is refused, naming both.
TEST_F(OutputPath, AnOutputThatIsHoldsOrLiesInsideAnInputIsRefused) {
  write("seq/cam0/data/0.png", "pixels");
  write("stereo_calib.yaml", "rig");
  fs::create_directory_symlink("seq", "seq_link");
  const auto refused = [](const fs::path& out, const FlagPaths& inputs, const std::string& part) {
    SCOPED_TRACE(out);
    expect_refused([&] { check_outputs_against_inputs({{"--out", out}}, inputs); }, "--out", part);
  };
  const FlagPaths seq = {{"--stereo-calib", "stereo_calib.yaml"}, {"SEQUENCE", "seq"}};
  refused("seq", seq, "'seq' is the input 'seq' (SEQUENCE); omni3d never writes over");
  refused("seq/", seq, "'seq/' is the input 'seq' (SEQUENCE)");
  refused("./seq/cam0/../", seq, "is the input 'seq' (SEQUENCE)");
  refused("seq_link", seq, "'seq_link' is the input 'seq' (SEQUENCE)");  // through a link
  refused(dir_ / "seq", seq, "is the input 'seq'");
  refused("seq/cam1", seq, "'seq/cam1' lies inside the input folder 'seq' (SEQUENCE)");
  refused("stereo_calib.yaml", seq,
          "'stereo_calib.yaml' is the input 'stereo_calib.yaml' (--stereo-calib)");
  refused("seq_link/cam0/data/0.png", {{"--low", "seq/cam0/data/0.png"}},
          "is the input 'seq/cam0/data/0.png' (--low)");
  refused("seq", {{"--low", "seq/cam0/data/0.png"}},
          "'seq' holds the input 'seq/cam0/data/0.png' (--low)");
  expect_refused(
      [&] {
        check_outputs_against_inputs({{"--out", "out"}, {"--views-out", "seq"}}, seq);
      },
      "--views-out", "'seq' is the input 'seq'");
  // Names that merely start alike, and empty (absent) paths, are no clash.
  EXPECT_NO_THROW(check_outputs_against_inputs(
      {{"--out", "seq2"}, {"--corners-out", "seq.yaml"}, {"--record", ""}},
      {{"SEQUENCE", "seq"}, {"--stereo-calib", "stereo_calib.yaml"}, {"--calib-low", ""}}));
  EXPECT_TRUE(fs::exists("seq/cam0/data/0.png"));
}

// The last Low bullet of issue 22: `link/../x` is where the kernel goes, not the text's `x`.
TEST_F(OutputPath, ALinkBeforeDotDotIsFollowedAsTheKernelDoes) {
  fs::create_directories("deep/er");
  fs::create_directory_symlink("deep/er", "link");
  EXPECT_EQ(output_folder_path("link/../x"), fs::canonical("deep") / "x");
  EXPECT_EQ(output_folder_path("link/../x/"), fs::canonical("deep") / "x");
  EXPECT_EQ(output_folder_path("deep/er/../x"), fs::path("deep/x"));  // no link: as written
  EXPECT_EQ(output_folder_path("../" + dir_.filename().string() + "/x"),
            fs::path("../" + dir_.filename().string() + "/x"));
  expect_refused(
      [] {
        check_outputs_against_inputs({{"--out", "link/.."}}, {{"--stereo-calib", "deep/r.yaml"}});
      },
      "--out", "'link/..' holds the input 'deep/r.yaml'");  // "deep", not "."
}

// Issue 22 item 7: a mount point cannot be renamed over, so it is refused before any work as a
// folder to replace, but may hold a run's outputs (written one by one into it).
TEST_F(OutputPath, AMountPointIsRefusedAsAFolderToReplace) {
  struct stat root {};
  struct stat proc {};
  fs::create_directory("empty");
  EXPECT_FALSE(is_mount_point("empty"));
  EXPECT_FALSE(is_mount_point("missing"));
  if (::stat("/", &root) != 0 || ::stat("/proc", &proc) != 0 || root.st_dev == proc.st_dev) {
    GTEST_SKIP() << "/proc is not a mount point here";
  }
  EXPECT_TRUE(is_mount_point("/proc"));
  EXPECT_TRUE(is_mount_point("/proc/"));
  expect_folder_refused("/proc", "'/proc' is a mount point, which omni3d cannot replace");
  expect_refused([] { check_output_root("/proc", "--out"); }, "--out",
                 "holds files that omni3d did not write");
}

TEST_F(OutputPath, TheFilesThatAYamlFileNamesAreItsInputs) {
  write("scene/tex.png", "pixels");
  write("scene/room.yaml",
        "objects:\n  - texture: {type: image, file: tex.png}\n  - mesh: missing.obj\n"
        "  - size: [1, 2]\n");
  write("bad.yaml", "objects: [\n");
  FlagPaths inputs;
  add_files_named_in(fs::path("scene/room.yaml"), "SCENE", &inputs);
  EXPECT_EQ(inputs, (FlagPaths{{"SCENE", fs::path("scene") / "tex.png"}}));
  add_files_named_in(fs::path("bad.yaml"), "SCENE", &inputs);  // its loader reports it
  EXPECT_EQ(inputs.size(), 1u);
}

// The write seam's errors in words (a real full and read-only disk: tests/apps/cli_output_test).
TEST_F(OutputPath, WriteErrorsSayWhatHappenedAndWhatToDo) {
  const auto message = [](int error) {
    try {
      throw_write_error("out/a.png", error, "cannot write");
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "out/a.png");
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(ENOSPC),
            "out/a.png: cannot write: the disk is full; free some space or choose another path");
  EXPECT_EQ(message(EDQUOT), message(ENOSPC));
  EXPECT_NE(message(EROFS).find("the file system is read-only"), std::string::npos);
  EXPECT_NE(message(EACCES).find("permission denied"), std::string::npos);
  EXPECT_NE(message(EISDIR).find("a folder has that name"), std::string::npos);
}

}  // namespace
}  // namespace omni3d
