#include "omni3d/board/checker_box.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "omni3d/board/board_detect.h"
#include "omni3d/image/mirror_circle.h"
#include "synthetic.h"
#include "synthetic_image.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;
constexpr double kRimZs = -0.3;

// A render (blurred, lit unevenly, noisy: testing::degrade) and its board's true corners.
struct View {
  cv::Mat image;
  std::vector<Eigen::Vector2d> truth;
};

// `count` renders of `board` at random visible poses through `camera`, `size` pixels square, as
// realdata_detect's renders are made (its seed, poses and degradation for the paper-like camera).
std::vector<View> views(const Camera& camera, const BoardSpec& board, int count, int size) {
  std::mt19937 rng(7);
  std::vector<View> out;
  while (static_cast<int>(out.size()) < count) {
    const Rigid3d pose = testing::random_board_pose(rng, board, -0.15, 0.45, 0.45, 0.8, 0.6);
    View v;
    if (!testing::board_above_zs(pose, board, kRimZs + 0.05) ||
        !testing::project_board(camera, pose, board, &v.truth)) {
      continue;
    }
    const cv::Mat clean = testing::render_board_image(camera, board, pose, size, kRimZs);
    v.image = testing::degrade(clean, 0.8, 0.01, static_cast<unsigned>(out.size()));
    out.push_back(v);
  }
  return out;
}

Camera paper_camera() {
  Camera camera = Camera::ideal(0.9612, 347.6, -347.6, 511.5, 511.5);
  camera.params()[Camera::kK1] = -0.02;
  return camera;
}

// realdata_detect's first three renders (render2: light that varies over the disc), made once:
// a 1024 x 1024 render costs seconds under the sanitizers (scripts/sanitize.sh).
const std::vector<View>& paper_views() {
  static const std::vector<View> rendered = views(paper_camera(), BoardSpec{9, 6, 0.04}, 3, 1024);
  return rendered;
}

cv::Mat gray8_of(const cv::Mat& image) {
  cv::Mat gray8;
  to_gray_float(image, &gray8);
  return gray8;
}

// How far p is inside the box (negative outside).
double depth_inside(const cv::Rect& box, const Eigen::Vector2d& p) {
  return std::min(
      {p.x() - box.x, box.x + box.width - p.x(), p.y() - box.y, box.y + box.height - p.y()});
}

// The largest distance between neighbouring corners of the board (its largest square's side).
double largest_spacing(const BoardSpec& board, const std::vector<Eigen::Vector2d>& corners) {
  double largest = 0;
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      const Eigen::Vector2d& p = corners[board.index(r, c)];
      if (c + 1 < board.cols)
        largest = std::max(largest, (corners[board.index(r, c + 1)] - p).norm());
      if (r + 1 < board.rows)
        largest = std::max(largest, (corners[board.index(r + 1, c)] - p).norm());
    }
  }
  return largest;
}

// Through a mirror the board is a small part of the disc, whose rim and hole are high-contrast
// edges too: the box holds every corner with a whole square (the board's largest) to spare for
// the outer squares, and leaves out most of the image.
TEST(CheckerBox, HoldsTheBoardWithASquareToSpareAndLittleElseThroughAMirror) {
  const BoardSpec board{9, 6, 0.04};
  for (const View& v : paper_views()) {
    const cv::Mat gray8 = gray8_of(v.image);
    const cv::Rect box = checker_box(gray8, board);
    const double square = largest_spacing(board, v.truth);
    for (const Eigen::Vector2d& p : v.truth)
      EXPECT_GE(depth_inside(box, p), square) << p.transpose();
    EXPECT_LT(box.area(), 0.2 * static_cast<double>(gray8.total()));
  }
}

// Optics unlike the mirror's: a wide-angle lens whose image the board fills more of, and a board
// of another shape (7x7: its corners fewer along its longer side).
TEST(CheckerBox, HoldsTheBoardThroughAWideAngleLens) {
  Camera lens = Camera::ideal(1.2, 260.0, 260.0, 256.4, 255.2);
  lens.params()[Camera::kK1] = -0.05;
  for (const BoardSpec& board : {BoardSpec{9, 6, 0.04}, BoardSpec{7, 7, 0.04}}) {
    for (const View& v : views(lens, board, 2, 512)) {
      const cv::Rect box = checker_box(gray8_of(v.image), board);
      const double square = largest_spacing(board, v.truth);
      for (const Eigen::Vector2d& p : v.truth) {
        EXPECT_GE(depth_inside(box, p), std::min(square, depth_inside(cv::Rect(0, 0, 512, 512), p)))
            << board.cols << "x" << board.rows << " " << p.transpose();
      }
    }
  }
}

// Straight and curved edges (a disc's rim and hole, a rectangle) are no checker corners: an image
// of them alone, or of one level, is searched whole.
TEST(CheckerBox, AnImageWithoutCheckerCornersIsSearchedWhole) {
  cv::Mat edges(600, 800, CV_8U, cv::Scalar(10));
  cv::circle(edges, cv::Point(400, 300), 280, cv::Scalar(200), cv::FILLED);
  cv::circle(edges, cv::Point(400, 300), 50, cv::Scalar(5), cv::FILLED);
  cv::rectangle(edges, cv::Rect(520, 200, 90, 60), cv::Scalar(250), cv::FILLED);
  cv::GaussianBlur(edges, edges, cv::Size(0, 0), 1.0);
  const cv::Rect whole(0, 0, 800, 600);
  EXPECT_EQ(checker_box(edges, BoardSpec{9, 6, 0.04}), whole);
  EXPECT_EQ(checker_box(cv::Mat(600, 800, CV_8U, cv::Scalar(128)), BoardSpec{9, 6, 0.04}), whole);
  EXPECT_EQ(checker_box(cv::Mat(10, 12, CV_8U, cv::Scalar(0)), BoardSpec{9, 6, 0.04}),
            cv::Rect(0, 0, 12, 10));
}

TEST(CheckerBox, RefusesAnImageThatIsNotEightBitGray) {
  EXPECT_THROW(checker_box(cv::Mat(64, 64, CV_32F, cv::Scalar(0)), BoardSpec{9, 6, 0.04}),
               std::invalid_argument);
  EXPECT_THROW(checker_box(cv::Mat(64, 64, CV_8UC3, cv::Scalar(0)), BoardSpec{9, 6, 0.04}),
               std::invalid_argument);
}

// The detector's classic call on the box first: on realdata_detect's renders the same boards as
// on the whole image and the same corners, up to the refinement's convergence (render2's
// whole-image grid comes from the disc's local threshold: 6.2e-4 px apart; the others 0 and
// 3.4e-7 px).
TEST(CheckerBox, TheDetectorFindsTheSameCornersOnTheBoxAsOnTheWholeImage) {
  const BoardSpec board{9, 6, 0.04};
  BoardDetectionOptions whole_image;
  whole_image.classic_in_checker_box = false;
  const BoardDetector boxed(board, {}), whole(board, whole_image);
  for (const View& v : paper_views()) {
    const BoardDetection a = boxed.detect(v.image), b = whole.detect(v.image);
    ASSERT_TRUE(a.found) << a.reason;
    ASSERT_TRUE(b.found) << b.reason;
    EXPECT_EQ(a.method, "raw image (findChessboardCorners)");
    double largest = 0;
    for (size_t k = 0; k < a.corners_px.size(); ++k) {
      largest = std::max(largest, (a.corners_px[k] - b.corners_px[k]).norm());
    }
    EXPECT_LT(largest, 1e-3);
  }
}

}  // namespace
}  // namespace omni3d
