// Old spellings of renamed keys and files (issue 28): read in place of the new ones with one
// warning line naming the new spelling; both spellings at once are an error.
#include "omni3d/io/renamed.h"

#include <gtest/gtest.h>

#include "omni3d/io/atomic_file.h"
#include "temp_folder.h"

namespace omni3d {
namespace {

TEST(Renamed, AnOldKeyIsReadWithOneWarningNamingTheNewKey) {
  const ConfigNode root = ConfigNode::parse("scene: s.yaml\nrig: designs/a.yaml\n", "old.yaml");
  testing::internal::CaptureStderr();
  EXPECT_EQ(at_renamed(root, "design", "rig").as_string(), "designs/a.yaml");
  EXPECT_EQ(find_renamed(root, "design", "rig")->as_string(), "designs/a.yaml");  // read again
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "omni3d: warning: old.yaml:2: key `rig` is deprecated, use `design`\n");
  root.at("scene");
  EXPECT_NO_THROW(root.check_all_used());  // the old key counts as read
}

TEST(Renamed, TheNewKeyIsReadWithoutWarning) {
  const ConfigNode root = ConfigNode::parse("design: designs/a.yaml\n", "new.yaml");
  testing::internal::CaptureStderr();
  EXPECT_EQ(at_renamed(root, "design", "rig").as_string(), "designs/a.yaml");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_TRUE(has_renamed(root, "design", "rig"));
  EXPECT_FALSE(find_renamed(root, "calib", "old_calib").has_value());
}

TEST(Renamed, BothSpellingsOrNeitherAreErrorsNamingTheKeys) {
  const ConfigNode both = ConfigNode::parse("design: a.yaml\nrig: b.yaml\n", "both.yaml");
  try {
    find_renamed(both, "design", "rig");
    FAIL() << "both spellings accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("both.yaml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("give `design` only (`rig` is its old name)"),
              std::string::npos)
        << e.what();
  }
  const ConfigNode neither = ConfigNode::parse("scene: s.yaml\n", "neither.yaml");
  try {
    at_renamed(neither, "design", "rig");
    FAIL() << "a missing key accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("design"), std::string::npos) << e.what();
  }
}

class RenamedFile : public test_support::TempFolderTest {};

TEST_F(RenamedFile, AFileUnderItsOldNameIsFoundWithAWarning) {
  const std::filesystem::path dir = std::filesystem::current_path();
  EXPECT_TRUE(renamed_file_in(dir, "stereo_calib.yaml", "rig.yaml").empty());
  write_file_atomic(dir / "rig.yaml", "x: 1\n");
  testing::internal::CaptureStderr();
  EXPECT_EQ(renamed_file_in(dir, "stereo_calib.yaml", "rig.yaml"), dir / "rig.yaml");
  EXPECT_EQ(renamed_file_in(dir, "stereo_calib.yaml", "rig.yaml"), dir / "rig.yaml");
  EXPECT_EQ(
      testing::internal::GetCapturedStderr(),
      renamed_warning((dir / "rig.yaml").string(), "stereo_calib.yaml (the file's new name)") +
          "\n");
  write_file_atomic(dir / "stereo_calib.yaml", "x: 1\n");
  EXPECT_EQ(renamed_file_in(dir, "stereo_calib.yaml", "rig.yaml"), dir / "stereo_calib.yaml");
}

}  // namespace
}  // namespace omni3d
