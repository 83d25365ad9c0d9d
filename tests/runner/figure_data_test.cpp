// Image paths in figure data are relative to the stage's folder, whichever of the two paths is
// absolute: a sequence lists its images by absolute paths and `--out` is often relative.
#include "figure_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace omni3d::stages {
namespace {
namespace fs = std::filesystem;

TEST(FigureData, ImagePathsAreRelativeToTheStageFolderWhicheverIsAbsolute) {
  const fs::path cwd = fs::current_path();
  const fs::path image = "out/paper/t5/render/cam0/data/0.png";
  const fs::path stage = "out/paper/t5/grids_images";
  const std::string expected = "../render/cam0/data/0.png";
  EXPECT_EQ(relative_to(image, stage), expected);
  EXPECT_EQ(relative_to(cwd / image, stage), expected);
  EXPECT_EQ(relative_to(image, cwd / stage), expected);
  EXPECT_EQ(relative_to(cwd / image, cwd / "out/paper/./t5/grids_images/"), expected);
  EXPECT_EQ(relative_to(cwd / stage / "view.png", stage), "view.png");
}

}  // namespace
}  // namespace omni3d::stages
