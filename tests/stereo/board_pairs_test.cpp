// BoardPairDetector: pairs added one at a time get the checks of the whole set so far (the same
// image on both sides, a size that differs from the sensor's first), each naming the image by
// the name it was added with (no file is read: tests/pipelines checks detect_board_pairs, the
// loop over image files).
#include "omni3d/stereo/board_pairs.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "omni3d/io/error.h"

namespace omni3d {
namespace {

// A uniform image (no board in it: the detector says so at once) whose pixels differ from every
// other one made, and its name.
struct Named {
  std::string name;
  cv::Mat image;
};

class BoardPairDetectorTest : public ::testing::Test {
 protected:
  Named blank_image(const std::string& name, int size = 240) {
    return {name, cv::Mat(size, size, CV_8UC1, cv::Scalar(20 + 10 * ++made_))};
  }
  static void add(BoardPairDetector& detector, const Named& low, const Named& high) {
    detector.add(low.name, high.name, low.image, high.image, low.name + " + " + high.name);
  }

  int made_ = 0;
  const BoardSpec board_{9, 6, 0.04};
};

TEST_F(BoardPairDetectorTest, PairsWithoutABoardAreListedByTheirNames) {
  const std::vector<Named> low = {blank_image("l0.png"), blank_image("l1.png")};
  const std::vector<Named> high = {blank_image("h0.png"), blank_image("h1.png")};
  BoardPairDetector detector(board_, std::nullopt, std::nullopt);
  for (size_t i = 0; i < low.size(); ++i) add(detector, low[i], high[i]);
  const BoardPairs pairs = detector.pairs();
  EXPECT_TRUE(pairs.views.empty());
  ASSERT_EQ(pairs.skipped.size(), 4u);
  EXPECT_EQ(pairs.skipped[0],
            low[0].name + ": no board: the image has no contrast (blank or saturated)");
  EXPECT_EQ(pairs.skipped[2].rfind(high[0].name + ": no board: ", 0), 0u);
  EXPECT_EQ(pairs.skipped[3].rfind(high[1].name + ": no board: ", 0), 0u);
  EXPECT_EQ(pairs.low.size(), 2u);
  EXPECT_EQ(pairs.first_high.size(), cv::Size(240, 240));
}

TEST_F(BoardPairDetectorTest, AnImageOfAnEarlierPairOnTheOtherSideIsRefusedWhenItComes) {
  const Named low0 = blank_image("l0.png");
  BoardPairDetector detector(board_, std::nullopt, std::nullopt);
  add(detector, low0, blank_image("h0.png"));
  try {
    add(detector, blank_image("l1.png"), low0);
    FAIL() << "the low image of pair 0 was taken as the high image of pair 1";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--high: has the same pixels as the --low image " + low0.name),
              std::string::npos)
        << what;
  }
}

TEST_F(BoardPairDetectorTest, ASizeThatDiffersFromTheSensorsFirstIsRefusedNamingTheFile) {
  BoardPairDetector detector(board_, std::nullopt, std::nullopt);
  add(detector, blank_image("l0.png"), blank_image("h0.png"));
  const Named smaller = blank_image("h1.png", 200);
  try {
    add(detector, blank_image("l1.png"), smaller);
    FAIL() << "a 200 x 200 high image was taken after a 240 x 240 one";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(smaller.name), std::string::npos) << what;
    EXPECT_NE(what.find("image size 200x200 differs"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace omni3d
