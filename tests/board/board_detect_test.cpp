#include "omni3d/board/board_detect.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "omni3d/calib/view_checks.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"
#include "synthetic.h"
#include "synthetic_image.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;
const BoardSpec kBoard{9, 6, 0.05};  // cols + rows odd: the order is unambiguous
constexpr int kSize = 512;
constexpr double kRimZs = -0.3;

Camera small_camera() {
  Camera camera = Camera::ideal(0.95, 150.0, -150.5, 256.4, 255.2);
  camera.params()[Camera::kK1] = -0.03;
  return camera;
}

struct Sample {
  Rigid3d pose;
  std::vector<Eigen::Vector2d> truth;
  cv::Mat image;
};

std::vector<Sample> make_samples(int count, unsigned seed, const Camera& camera = small_camera(),
                                 int size = kSize) {
  std::mt19937 rng(seed);
  std::vector<Sample> samples;
  while (static_cast<int>(samples.size()) < count) {
    Sample s;
    s.pose = testing::random_board_pose(rng, kBoard, -0.15, 0.5, 0.5, 0.8, 0.6);
    if (!testing::project_board(camera, s.pose, kBoard, &s.truth)) continue;
    if (!testing::board_above_zs(s.pose, kBoard, kRimZs + 0.04)) continue;
    s.image = testing::render_board_image(camera, kBoard, s.pose, size, kRimZs);
    samples.push_back(s);
  }
  return samples;
}

double mean_error(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double sum = 0;
  for (size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).norm();
  return sum / static_cast<double>(a.size());
}

TEST(BoardDetect, FindsEveryBoardInCleanRendersInTheBoardSpecOrder) {
  const BoardDetector detector(kBoard, {});
  for (const Sample& s : make_samples(4, 32)) {
    const BoardDetection d = detector.detect(s.image);
    ASSERT_TRUE(d.found) << d.reason;
    EXPECT_TRUE(d.order_unambiguous);
    EXPECT_LT(mean_error(d.corners_px, s.truth), 0.12) << d.method;
  }
}

TEST(BoardDetect, FindsBoardsWithNoiseBlurAndUnevenLight) {
  const BoardDetector detector(kBoard, {});
  unsigned seed = 40;
  for (const Sample& s : make_samples(4, 33)) {
    const BoardDetection d = detector.detect(testing::degrade(s.image, 1.0, 0.02, ++seed));
    ASSERT_TRUE(d.found) << d.reason;
    EXPECT_LT(mean_error(d.corners_px, s.truth), 0.25) << d.method;
  }
}

TEST(BoardDetect, SaysWhyWhenThereIsNoBoard) {
  const std::vector<Sample> samples = make_samples(1, 34);
  const BoardDetection wrong_size = BoardDetector({7, 5, 0.05}, {}).detect(samples[0].image);
  EXPECT_FALSE(wrong_size.found);
  EXPECT_NE(wrong_size.reason.find("7x5"), std::string::npos) << wrong_size.reason;
  const BoardDetection blank =
      BoardDetector(kBoard, {}).detect(cv::Mat(kSize, kSize, CV_8U, cv::Scalar(0)));
  EXPECT_FALSE(blank.found);
  EXPECT_NE(blank.reason.find("contrast"), std::string::npos) << blank.reason;
}

// Issue 26: OpenCV's classic detector runs first on the raw image. It may return a part of a
// larger board when the board asked for is smaller (it keeps as many quads as the size asks):
// such a grid, whose checker pattern goes on beyond it, is never a detection.
TEST(BoardDetect, NeverReturnsAPartOfALargerBoard) {
  for (const Sample& s : make_samples(2, 36)) {
    for (const BoardSpec& part : {BoardSpec{8, 5, 0.05}}) {
      const BoardDetection d = BoardDetector(part, {}).detect(s.image);
      EXPECT_FALSE(d.found) << part.cols << "x" << part.rows << ": " << d.method;
    }
  }
}

// Issue 26: a --board larger than the board in view (so no grid of that size or larger exists)
// is reported with the size of the whole board seen (since issue 26 part 1 in the raw image, right
// after its wide search, either way round: 9x6 or 6x9), without the exhaustive search.
TEST(BoardDetect, NamesTheWholeBoardSeenWhenTheBoardAskedIsLarger) {
  const Sample s = make_samples(1, 37)[0];
  const BoardDetection d = BoardDetector({11, 7, 0.05}, {}).detect(s.image);
  EXPECT_FALSE(d.found);
  EXPECT_TRUE(d.reason.find("a checkerboard of 9x6") != std::string::npos ||
              d.reason.find("a checkerboard of 6x9") != std::string::npos)
      << d.reason;
}

// Issue 26: through a mirror too (classic_through_mirror), OpenCV's classic detector runs first on
// the raw image, its grid kept when repaired_grid_consistent. On a 1024 x 1024 render like
// realdata_detect's (blur 0.8 px, noise 0.01; the 512 x 512 ones above are too small for it) it
// finds the board, and its corners, refined as every detection's (refine_detected_corners), are as
// accurate as through the views (0.0334 and 0.0337 px from the truth).
TEST(BoardDetect, TheClassicDetectorFirstKeepsTheCornerAccuracy) {
  Camera camera = Camera::ideal(0.9612, 347.6, -347.6, 511.5, 511.5);
  camera.params()[Camera::kK1] = -0.02;
  BoardDetectionOptions with, without;
  with.classic_through_mirror = true;
  without.try_classic = false;
  Sample s = make_samples(1, 38, camera, 1024)[0];
  s.image = testing::degrade(s.image, 0.8, 0.01, 38);
  const BoardDetection with_classic = BoardDetector(kBoard, with).detect(s.image);
  const BoardDetection views_only = BoardDetector(kBoard, without).detect(s.image);
  ASSERT_TRUE(with_classic.found) << with_classic.reason;
  ASSERT_TRUE(views_only.found) << views_only.reason;
  EXPECT_EQ(with_classic.method, "raw image (findChessboardCorners)");
  EXPECT_NE(views_only.method, with_classic.method);
  EXPECT_LT(mean_error(with_classic.corners_px, s.truth), 0.05) << with_classic.method;
  EXPECT_LT(mean_error(with_classic.corners_px, s.truth),
            mean_error(views_only.corners_px, s.truth) + 0.002)
      << with_classic.method << " vs " << views_only.method;
}

// Issue 26 part 1 (circlelazy): where the classic detector finds the board, the mirror circle is
// not looked for (BoardDetection::circle empty) and the grid is checked and refined under the
// guessed model (the image's inscribed circle). With the principal point 31 px off the image
// centre (-25, +18 px), where that guess is as far wrong, the corners stay as accurate as under
// the circle's model (options.camera from find_mirror_circle: the model the detector used before):
// on the five of seeds 40-45 it finds, 0.0183-0.0407 px from the truth, +0.00008 px at most.
TEST(BoardDetect, TheGuessedModelKeepsTheClassicCornersAccuracy) {
  Camera camera = Camera::ideal(0.9612, 347.6, -347.6, 511.5 - 25, 511.5 + 18);
  camera.params()[Camera::kK1] = -0.02;
  int classic = 0;
  for (unsigned seed = 40; seed < 46; ++seed) {
    Sample s = make_samples(1, seed, camera, 1024)[0];
    s.image = testing::degrade(s.image, 0.8, 0.01, seed);
    const BoardDetection guessed = BoardDetector(kBoard, {}).detect(s.image);
    ASSERT_TRUE(guessed.found) << seed << ": " << guessed.reason;
    if (guessed.method != "raw image (findChessboardCorners)") continue;
    ++classic;
    EXPECT_FALSE(guessed.circle.has_value()) << seed;
    const std::optional<MirrorCircle> circle = find_mirror_circle(to_gray_float(s.image));
    ASSERT_TRUE(circle) << seed;
    EXPECT_GT((circle->centre - Eigen::Vector2d(511.5, 511.5)).norm(), 25) << seed;
    BoardDetectionOptions known;
    known.camera = approximate_camera(*circle, kRimZs, true);
    const BoardDetection with_circle = BoardDetector(kBoard, known).detect(s.image);
    ASSERT_EQ(with_circle.method, guessed.method) << seed;
    const double error = mean_error(guessed.corners_px, s.truth);
    EXPECT_LT(error, 0.05) << seed;
    EXPECT_LT(error, mean_error(with_circle.corners_px, s.truth) + 0.001) << seed;
  }
  EXPECT_GE(classic, 3);
}

// Issue 26 part 1 (adaptgate): realdata_detect's third render (its camera, poses and
// degradation), where the flagless classic detector fails through the mirror and the wide
// search found the board in 150-198 ms: found by the classic detector on the disc's local
// threshold, its corners as accurate as the wide search's (the search without the classic
// detector: the same refinement, 0.0154 px from the truth on both).
TEST(BoardDetect, TheLocalThresholdFindsTheBoardTheGlobalOnesMissThroughAMirror) {
  const BoardSpec board{9, 6, 0.04};
  Camera camera = Camera::ideal(0.9612, 347.6, -347.6, 511.5, 511.5);
  camera.params()[Camera::kK1] = -0.02;
  std::mt19937 rng(7);
  Rigid3d pose;
  for (int visible_poses = 0; visible_poses < 3;) {
    pose = testing::random_board_pose(rng, board, -0.15, 0.45, 0.45, 0.8, 0.6);
    visible_poses += testing::board_above_zs(pose, board, kRimZs + 0.05);
  }
  std::vector<Eigen::Vector2d> truth;
  ASSERT_TRUE(testing::project_board(camera, pose, board, &truth));
  const cv::Mat image = testing::degrade(
      testing::render_board_image(camera, board, pose, 1024, kRimZs), 0.8, 0.01, 2);
  // On the whole image: on the box that holds the board (the default, checker_box) the flagless
  // call finds it (CheckerBox.TheDetectorFindsTheSameCornersOnTheBoxAsOnTheWholeImage).
  BoardDetectionOptions whole_image;
  whole_image.classic_in_checker_box = false;
  const BoardDetection d = BoardDetector(board, whole_image).detect(image);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_EQ(d.method, "raw image (findChessboardCorners, local threshold)");
  BoardDetectionOptions no_classic;
  no_classic.classic_through_mirror = false;
  const BoardDetection wide = BoardDetector(board, no_classic).detect(image);
  ASSERT_TRUE(wide.found) << wide.reason;
  EXPECT_EQ(wide.method, "raw image, wide search");
  const double error = mean_error(d.corners_px, truth);
  EXPECT_LT(error, 0.05);
  EXPECT_LT(error, mean_error(wide.corners_px, truth) + 0.001);
}

// Issue 26 part 1: without a mirror, the raw image's largest grid (its exhaustive search for any
// grid) when it has the board's size is the board, taken right after it (before the views at
// saddle clusters and the raw image's quick search, which searched for the board again). On a
// clean 512 x 512 wide-angle render with the classic detector off: found so, as accurately as
// the clean renders above.
TEST(BoardDetect, WithoutAMirrorTheRawImagesGridOfTheBoardsSizeIsTakenBeforeTheViews) {
  Camera camera = Camera::ideal(1.2, 260.0, 260.0, 256.4, 255.2);
  camera.params()[Camera::kK1] = -0.05;
  BoardDetectionOptions options;
  options.mirror_reflection = false;
  options.try_classic = false;
  const BoardDetector detector(kBoard, options);
  for (const Sample& s : make_samples(2, 39, camera)) {
    const BoardDetection d = detector.detect(s.image);
    ASSERT_TRUE(d.found) << d.reason;
    EXPECT_EQ(d.method, "raw image, exhaustive search for any grid");
    EXPECT_LT(mean_error(d.corners_px, s.truth), 0.12) << d.method;
  }
}

// A row-major grid of `cols` x `rows` corners `spacing` px apart, its top left at (x0, y0).
std::vector<cv::Point2f> regular_grid(int cols, int rows, float spacing, float x0 = 100,
                                      float y0 = 50) {
  std::vector<cv::Point2f> grid;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) grid.emplace_back(x0 + spacing * c, y0 + spacing * r);
  }
  return grid;
}

// Issue 26 part 1 (absentfish): the squares the raw image's largest grid measures, without its
// border (where findChessboardCornersSB's grown rows and columns leave the board: there, on
// tests/data/realdata Fisheye190deg7 at 1280 x 817, two corners lay on one point).
TEST(InteriorGridSpacing, LeavesOutTheBordersCorners) {
  // 3x8 (as Fisheye190deg7's): a border corner on its neighbour, one far off; the interior column
  // evenly 40 px apart but for one step of 30 px.
  std::vector<cv::Point2f> grid = regular_grid(3, 8, 40);
  grid[1 * 3 + 2] = grid[1 * 3 + 1];                    // border corner on an interior one
  grid[0] = cv::Point2f(900, 700);                      // border corner off the grid
  for (int r = 4; r < 8; ++r) grid[r * 3 + 1].y -= 10;  // interior rows 3 -> 4: 30 px
  EXPECT_FLOAT_EQ(interior_grid_spacing(cv::Size(3, 8), grid), 30.0f);
  // 4x4: the interior 2x2, its smallest step along either line.
  std::vector<cv::Point2f> square = regular_grid(4, 4, 25);
  square[0] = square[1];
  square[2 * 4 + 2].x += 5;  // interior (2, 2): 30 px from (2, 1), 25.5 from (1, 2)
  EXPECT_NEAR(interior_grid_spacing(cv::Size(4, 4), square), 25.0, 1e-4);
}

TEST(InteriorGridSpacing, AGridWithFewerThanTwoInteriorCornersGivesItsSmallestSpacing) {
  std::vector<cv::Point2f> grid = regular_grid(3, 3, 50);
  grid[8].x -= 20;  // a border corner 30 px from its left neighbour
  EXPECT_FLOAT_EQ(interior_grid_spacing(cv::Size(3, 3), grid), 30.0f);
  // 5x3: three interior corners in a row, 50 px apart.
  EXPECT_FLOAT_EQ(interior_grid_spacing(cv::Size(5, 3), regular_grid(5, 3, 50)), 50.0f);
}

TEST(BoardDetect, ManualModeRefinesTheGridFromFourOuterCorners) {
  const Sample s = make_samples(1, 35)[0];
  std::vector<Eigen::Vector2d> outer = {s.truth[0], s.truth[kBoard.cols - 1], s.truth.back(),
                                        s.truth[kBoard.index(kBoard.rows - 1, 0)]};
  for (Eigen::Vector2d& p : outer) p += Eigen::Vector2d(0.7, -0.6);  // a user's clicks
  // The calibration-free approximate model, as the paper's tool would have after the circle.
  const auto circle = find_mirror_circle(s.image);
  ASSERT_TRUE(circle);
  const Camera approx = approximate_camera(*circle, kRimZs, true);
  const BoardDetection d = BoardDetector(kBoard, {}).from_outer_corners(s.image, approx, outer);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_LT(mean_error(d.corners_px, s.truth), 0.15);
}

// Issue 22: one 8192 x 8192 image (inside the pixel limit of reading) ran the detector out of
// memory; a board is searched for in at most limits::kMaxBoardSearchPixels, refused by name
// before the search (a size check: no image of that size is made here).
TEST(BoardSearchLimit, AnImageAboveTheSearchLimitIsRefusedBeforeTheSearch) {
  const BoardSpec board{9, 6, 0.04};
  EXPECT_NO_THROW(check_board_fits(board, cv::Size(4096, 4096), "a.png"));
  try {
    check_board_fits(board, cv::Size(8192, 8192), "big.png");
    FAIL() << "an 8192 x 8192 image was accepted for the board search";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("big.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pixels searched for a board"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(check_board_fits(board, cv::Size(4097, 4096), "a.png"), InputError);
}

}  // namespace
}  // namespace omni3d
