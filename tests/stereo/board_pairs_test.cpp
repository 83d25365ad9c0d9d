// BoardPairDetector: pairs added one at a time get the checks of the whole set so far (the same
// image on both sides, a size that differs from the sensor's first) and give what
// detect_board_pairs gives for the same lists.
#include "omni3d/stereo/board_pairs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "omni3d/io/error.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;

class BoardPairDetectorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("omni3d_board_pairs_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A uniform image (no board in it: the detector says so at once) whose pixels differ from every
  // other one written.
  fs::path blank_image(const std::string& name, int size = 240) {
    const cv::Mat image(size, size, CV_8UC1, cv::Scalar(20 + 10 * ++written_));
    const fs::path path = dir_ / name;
    cv::imwrite(path.string(), image);
    return path;
  }

  fs::path dir_;
  int written_ = 0;
  const BoardSpec board_{9, 6, 0.04};
};

TEST_F(BoardPairDetectorTest, AddedOneAtATimeGivesWhatTheWholeListGives) {
  const std::vector<fs::path> low = {blank_image("l0.png"), blank_image("l1.png")};
  const std::vector<fs::path> high = {blank_image("h0.png"), blank_image("h1.png")};
  BoardPairDetector detector(board_, std::nullopt, std::nullopt);
  for (size_t i = 0; i < low.size(); ++i) detector.add(low[i], high[i]);
  const BoardPairs one_by_one = detector.pairs();
  const BoardPairs whole = detect_board_pairs(low, high, board_, std::nullopt, std::nullopt);
  EXPECT_TRUE(one_by_one.views.empty());
  EXPECT_EQ(one_by_one.views.size(), whole.views.size());
  EXPECT_EQ(one_by_one.skipped, whole.skipped);
  ASSERT_EQ(one_by_one.skipped.size(), 4u);
  EXPECT_EQ(one_by_one.skipped[0],
            low[0].string() + ": no board: the image has no contrast (blank or saturated)");
  EXPECT_EQ(one_by_one.skipped[2].rfind(high[0].string() + ": no board: ", 0), 0u);
  EXPECT_EQ(one_by_one.skipped[3].rfind(high[1].string() + ": no board: ", 0), 0u);
  EXPECT_EQ(one_by_one.low.size(), 2u);
  EXPECT_EQ(one_by_one.first_high.size(), cv::Size(240, 240));
}

TEST_F(BoardPairDetectorTest, AnImageOfAnEarlierPairOnTheOtherSideIsRefusedWhenItComes) {
  const fs::path low0 = blank_image("l0.png");
  BoardPairDetector detector(board_, std::nullopt, std::nullopt);
  detector.add(low0, blank_image("h0.png"));
  try {
    detector.add(blank_image("l1.png"), low0);
    FAIL() << "the low image of pair 0 was taken as the high image of pair 1";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--high: has the same pixels as the --low image " + low0.string()),
              std::string::npos)
        << what;
  }
}

TEST_F(BoardPairDetectorTest, ASizeThatDiffersFromTheSensorsFirstIsRefusedNamingTheFile) {
  BoardPairDetector detector(board_, std::nullopt, std::nullopt);
  detector.add(blank_image("l0.png"), blank_image("h0.png"));
  const fs::path smaller = blank_image("h1.png", 200);
  try {
    detector.add(blank_image("l1.png"), smaller);
    FAIL() << "a 200 x 200 high image was taken after a 240 x 240 one";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(smaller.string()), std::string::npos) << what;
    EXPECT_NE(what.find("image size 200x200 differs"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace omni3d
