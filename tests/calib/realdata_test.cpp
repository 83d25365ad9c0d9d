// Real catadioptric images (tests/data/realdata, README there: OCamCalib's sample sets, no
// truth): boards found per set, at least as many as before issue 12 (12/15, 16/17, 10/10) and as
// OpenCV's findChessboardCorners (1/15, 2/17, 10/10, the README), and each set calibrates with a
// sub-pixel rms. tests/bench/realdata_detect compares the detectors image by image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "omni3d/board/board_detect.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/image_io.h"
#include "omni3d/pipelines/detect_images.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;

struct RealSet {
  const char* prefix;
  BoardSpec board;  // README: inner corners, 30 mm squares
  int images;
  int found_before;  // boards found by omni3d before issue 12 (the figures)
  int found_opencv;  // findChessboardCorners + cornerSubPix (the README's figures)
};

class RealData : public ::testing::TestWithParam<RealSet> {};

std::vector<fs::path> set_images(const std::string& prefix,
                                 const std::string& folder = "ocamcalib") {
  std::vector<fs::path> images;
  const fs::path dir = fs::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata" / folder;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) images.push_back(e.path());
  }
  std::sort(images.begin(), images.end());
  return images;
}

// The detection of `board` in tests/data/realdata/`file`, through a mirror or not.
BoardDetection detect_real(const BoardSpec& board, const std::string& file, bool mirror = true) {
  BoardDetectionOptions options;
  options.mirror_reflection = mirror;
  return BoardDetector(board, options)
      .detect(read_image(fs::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata" / file));
}

// Whether the reason says that the ring of views was not searched (issue 26 part 1): only views at
// saddle-point clusters and the raw image, all 3 ("in 3 perspective views (at saddle-point
// clusters) nor in the raw image") or some of them left out for cutting the raw image's largest
// grid ("in 0 of 3 perspective views at saddle-point clusters (3 of them cutting ...) nor in the
// raw image", absent5).
bool ring_not_searched(const std::string& reason) {
  return (reason.find("in 3 perspective views (at saddle-point clusters) nor in the raw image") !=
          std::string::npos) ||
         (reason.find(" of 3 perspective views at saddle-point clusters (") != std::string::npos &&
          reason.find("cutting the raw image's largest grid) nor in the raw image") !=
              std::string::npos);
}

TEST_P(RealData, FindsTheBoardsAndCalibrates) {
  const RealSet& set = GetParam();
  const std::vector<fs::path> images = set_images(set.prefix);
  ASSERT_EQ(static_cast<int>(images.size()), set.images);
  const pipelines::CornersFile corners =
      pipelines::detect_boards_in_images(images, set.board, {}, /*threads=*/2);
  const int found = static_cast<int>(corners.views.size());
  std::printf("[ figure ] %s: boards found %d / %d (before issue 12: %d, OpenCV: %d)\n", set.prefix,
              found, set.images, set.found_before, set.found_opencv);
  for (const RejectedView& r : corners.rejected)
    std::printf("  %s: %s\n", r.name.c_str(), r.reason.c_str());
  EXPECT_GE(found, std::max(set.found_before, set.found_opencv));

  CalibrationOptions options;
  options.init.principal_point = *corners.principal_point;
  const CalibrationReport report = calibrate(corners.views, set.board, options);
  std::printf("[ figure ] %s: %s\n", set.prefix, report.brief().c_str());
  for (const std::string& w : report.correlation_warnings)
    std::printf("  warning: %s\n", w.c_str());
  EXPECT_GE(static_cast<int>(report.views.size()), found - 2) << report.full();
  EXPECT_LT(report.rms_px, 1.0) << report.full();
}

std::string set_name(const ::testing::TestParamInfo<RealSet>& param) { return param.param.prefix; }

INSTANTIATE_TEST_SUITE_P(OCamCalib, RealData,
                         ::testing::Values(RealSet{"MiniOmni", {11, 7, 0.03}, 15, 12, 1},
                                           RealSet{"KaidanOmni", {11, 7, 0.03}, 17, 16, 2},
                                           RealSet{"VMRImage", {7, 6, 0.03}, 10, 10, 10}),
                         set_name);

// Issue 26 part 5: on the fisheye set Fisheye1 (tests/data/realdata/fisheye, no mirror),
// `calibrate --no-mirror` reported "no board" on 4 views where cv::findChessboardCorners finds
// the board in the raw image (the raw image was searched after 19 perspective views). Every view
// OpenCV's classic detector finds is found.
TEST(FisheyeRealData, FindsEveryBoardOpenCvFindsInFisheye1) {
  const BoardSpec board{8, 6, 0.03};
  const std::vector<fs::path> images = set_images("Fisheye1_", "fisheye/Fisheye1");
  ASSERT_EQ(images.size(), 15u);
  BoardDetectionOptions options;
  options.mirror_reflection = false;
  const BoardDetector detector(board, options);
  int opencv_found = 0;
  for (const fs::path& file : images) {
    const cv::Mat image = read_image(file);
    cv::Mat gray8;
    to_gray_float(image).convertTo(gray8, CV_8U, 255.0);
    std::vector<cv::Point2f> found;
    if (!cv::findChessboardCorners(gray8, cv::Size(board.cols, board.rows), found,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      continue;
    }
    ++opencv_found;
    const BoardDetection d = detector.detect(image);
    EXPECT_TRUE(d.found) << file << ": " << d.reason;
  }
  EXPECT_EQ(opencv_found, 15);  // the README's figure
}

// Issue 26 part 1, without a mirror: a wrong --board (9x7 on Fisheye190deg's 7x6) where the raw
// image shows a grid ends without any view, neither the ring, the exhaustive search of views nor
// (absentfish) the views at saddle clusters (docs/realdata.md); the raw image's exhaustive search
// still runs (it finds a board of the wide-angle renders of CliWideAngle). Fisheye190deg3, whose
// board no detector finds (the raw image's largest grid is a 4x7 part of it, cut by the image
// circle). On main before absentfish: "... in 3 perspective views (at saddle-point clusters) nor
// in the raw image".
TEST(FisheyeRealData, AWrongBoardWhereTheRawImageShowsAGridEndsWithoutAnyView) {
  const BoardDetection d =
      detect_real({9, 7, 0.03}, "fisheye/Fisheye190deg/Fisheye190deg3.jpg", /*mirror=*/false);
  EXPECT_FALSE(d.found);
  EXPECT_NE(d.reason.find("inner corners found in the raw image"), std::string::npos) << d.reason;
  EXPECT_EQ(d.reason.find("perspective views"), std::string::npos) << d.reason;
}

// Issue 26 part 1, without a mirror too: a wrong --board is named from the raw image's largest grid
// when the checker pattern ends there on every side, clear of the image circle (Fisheye190deg1:
// its 7x6 board, asked as 9x7), before the views (0.2 CPU s, against 0.6 before).
TEST(FisheyeRealData, AWrongBoardIsNamedFromTheRawImagesWholeBoard) {
  const BoardDetection d =
      detect_real({9, 7, 0.03}, "fisheye/Fisheye190deg/Fisheye190deg1.jpg", /*mirror=*/false);
  EXPECT_FALSE(d.found);
  const bool named = d.reason.find("a checkerboard of 7x6") != std::string::npos ||
                     d.reason.find("a checkerboard of 6x7") != std::string::npos;
  EXPECT_TRUE(named) << d.reason;
  EXPECT_NE(d.reason.find("ending there on every side"), std::string::npos) << d.reason;
}

// Fisheye190deg<k> (752 x 480) resized to 1280 x 817 as realdata_detect --fit 1280x1024 resizes it.
cv::Mat fisheye190deg_fitted(int k) {
  const cv::Mat image =
      read_image(fs::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata/fisheye/Fisheye190deg" /
                 ("Fisheye190deg" + std::to_string(k) + ".jpg"));
  EXPECT_EQ(image.size(), cv::Size(752, 480));
  cv::Mat fitted;
  cv::resize(image, fitted, cv::Size(1280, 817), 0, 0, cv::INTER_LINEAR);
  return fitted;
}

// Issue 26 part 1 (fishlocal): without a mirror, where the classic detector's flagless call fails,
// one binarisation of the image against its local mean (GridSearch::classic_on_local_threshold_of)
// in place of OpenCV's adaptive call. At 1280 x 817 it finds Fisheye190deg 4, 6 and 8 (0.02-0.03
// CPU s each); on main 4 and 8 were not found (1.3 and 0.8 CPU s of search), 6 by the wide search
// (0.85 s).
TEST(FisheyeRealData, TheClassicDetectorsLocalThresholdFindsBoardsAt1280x817) {
  const BoardSpec board{7, 6, 0.03};
  BoardDetectionOptions options;
  options.mirror_reflection = false;
  const BoardDetector detector(board, options);
  for (const int k : {4, 6, 8}) {
    const BoardDetection d = detector.detect(fisheye190deg_fitted(k));
    ASSERT_TRUE(d.found) << k << ": " << d.reason;
    EXPECT_EQ(d.method, "raw image (findChessboardCorners)") << k;
    EXPECT_EQ(d.corners_px.size(), static_cast<size_t>(board.corner_count())) << k;
  }
}

// Issue 26 part 1 (absentfish): without a mirror, where the raw image shows a grid, its wide search
// (findChessboardCornersSB with CALIB_CB_EXHAUSTIVE) runs in place of the views at saddle clusters
// and its quick search. Fisheye190deg6 (7x6) resized to 1280 x 817 as realdata_detect --fit
// 1280x1024 resizes it: found so (the wide search 0.14 CPU s); on main not found (the classic
// detector, the views, the quick search and the exhaustive search of the whole image at twice
// its resolution all missed it, 2.5 CPU s). Since fishlocal the classic detector's local threshold
// finds it first (FisheyeRealData.TheClassicDetectorsLocalThresholdFindsBoardsAt1280x817): here
// without the classic detector, so that the wide search is what is tested.
TEST(FisheyeRealData, TheRawImagesWideSearchFindsABoardTheViewsAndTheQuickSearchMissed) {
  const BoardSpec board{7, 6, 0.03};
  const cv::Mat fitted = fisheye190deg_fitted(6);
  BoardDetectionOptions options;
  options.mirror_reflection = false;
  options.try_classic = false;
  const BoardDetection d = BoardDetector(board, options).detect(fitted);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_EQ(d.method, "raw image, wide search");
  EXPECT_EQ(d.corners_px.size(), static_cast<size_t>(board.corner_count()));
}

// Issue 26 part 1 (absentfast3): where no rim is seen (no circle found: the approximate model's
// rim is the image's inscribed circle, a guess), a side of the raw image's largest grid beyond
// that guess still ends where the squares two rows out show the image's light (no rim's black).
// Fisheye1_13 with 10x7, no mirror: its whole 8x6 board, whose first and last rows pass beyond the
// guessed circle, is named from the raw image before the views (0.28 CPU s); on main "no
// checkerboard" after the views and the raw image's exhaustive search (0.8-1.0 CPU s).
TEST(FisheyeRealData, AWholeBoardBeyondAGuessedRimIsNamedFromTheRawImage) {
  const BoardDetection d =
      detect_real({10, 7, 0.03}, "fisheye/Fisheye1/Fisheye1_13.jpg", /*mirror=*/false);
  EXPECT_FALSE(d.found);
  EXPECT_FALSE(d.circle.has_value());  // the rim is the guess
  const bool named = d.reason.find("a checkerboard of 8x6") != std::string::npos ||
                     d.reason.find("a checkerboard of 6x8") != std::string::npos;
  EXPECT_TRUE(named) << d.reason;
  EXPECT_NE(d.reason.find("ending there on every side"), std::string::npos) << d.reason;
}

// Issue 26 part 1: a --board larger than the real board (9x7 on VMRImage's 7x6, as
// tests/bench/realdata_detect --absent 1) is reported with the size of the whole board seen in a
// view at a saddle cluster (or one centred on the grid seen there), before the ring of views and
// the exhaustive search; now all three are named from the raw image's largest grid, before the
// views (VMRImage8 since absentfast3: its side beyond the guessed rim shows the image's light).
// Before, VMRImage 7, 8 and 9 got "no checkerboard" after seconds of search (the other six still
// do: docs/realdata.md).
TEST(RealDataVMRImage, ABoardLargerThanTheOneInViewNamesTheBoardSeen) {
  const std::vector<fs::path> images = set_images("VMRImage");
  ASSERT_EQ(images.size(), 10u);
  const BoardDetector detector({9, 7, 0.03}, {});
  for (const int k : {7, 8, 9}) {
    const BoardDetection d = detector.detect(read_image(images[k]));
    EXPECT_FALSE(d.found) << images[k];
    const bool named = d.reason.find("a checkerboard of 7x6") != std::string::npos ||
                       d.reason.find("a checkerboard of 6x7") != std::string::npos;
    EXPECT_TRUE(named) << images[k] << ": " << d.reason;
  }
}

// The largest distance between two grids of the same board, in either corner order (the
// 180-degree ambiguity of a board whose cols + rows is even).
double grid_distance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double forward = 0, reversed = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    forward = std::max(forward, (a[k] - b[k]).norm());
    reversed = std::max(reversed, (a[k] - b[b.size() - 1 - k]).norm());
  }
  return std::min(forward, reversed);
}

// Issue 26 part 1: through a mirror the raw image's wide search runs before the views (and its
// exhaustive search before the ring of views). On KaidanOmni17 (squares of about 7 px near the
// rim) its grid left a corner 1.6 px from where the ring's view put it, too far for the
// refinement's window; the grid, not consistent under the approximate model, is looked for again
// in a view centred on it: the corners then agree with the ring's (without the raw image,
// try_raw false) to a few hundredths of a pixel.
TEST(RealDataKaidanOmni, TheRawImagesExhaustiveGridGivesTheCornersOfAPerspectiveView) {
  const std::vector<fs::path> images = set_images("KaidanOmni17");
  ASSERT_EQ(images.size(), 1u);
  const cv::Mat image = read_image(images[0]);
  const BoardSpec board{11, 7, 0.03};
  const BoardDetection raw_first = BoardDetector(board, {}).detect(image);
  BoardDetectionOptions ring_only;
  ring_only.try_raw = false;
  const BoardDetection ring = BoardDetector(board, ring_only).detect(image);
  ASSERT_TRUE(raw_first.found) << raw_first.reason;
  ASSERT_TRUE(ring.found) << ring.reason;
  EXPECT_NE(raw_first.method.find("raw image, wide search, then the view centred on it"),
            std::string::npos)
      << raw_first.method;
  EXPECT_EQ(ring.method.find("raw image"), std::string::npos) << ring.method;
  const double distance = grid_distance(raw_first.corners_px, ring.corners_px);
  std::printf("[ figure ] KaidanOmni17: %s against %s: corners at most %.4f px apart\n",
              raw_first.method.c_str(), ring.method.c_str(), distance);
  EXPECT_LT(distance, 0.1);
}

// Issue 26 part 1: through a mirror the raw image's wide search (findChessboardCornersSB's
// exhaustive search without its upsampled refinement) comes before the views at saddle clusters.
// On KaidanOmni images whose board the quick search missed (13: it went to the exhaustive search,
// a third of a CPU second more) and the two findChessboardCorners finds (4, 16), every board that
// OpenCV's findChessboardCornersSB (exhaustive, as realdata_detect) or findChessboardCorners
// (adaptive threshold) finds is found by it, with the classic detector first or not.
TEST(RealDataKaidanOmniWide, TheWideSearchFindsEveryBoardOpenCvFinds) {
  const BoardSpec board{11, 7, 0.03};
  const cv::Size size(board.cols, board.rows);
  int opencv_found = 0;
  for (const char* name : {"KaidanOmni4.jpg", "KaidanOmni13.jpg", "KaidanOmni16.jpg"}) {
    const cv::Mat image =
        read_image(fs::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata/ocamcalib" / name);
    cv::Mat gray8;
    to_gray_float(image).convertTo(gray8, CV_8U, 255.0);
    std::vector<cv::Point2f> found;
    const bool sb = cv::findChessboardCornersSB(
        gray8, size, found,
        cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY);
    const bool fcc = cv::findChessboardCorners(
        gray8, size, found, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
    if (!sb && !fcc) continue;
    ++opencv_found;
    for (const bool classic_first : {false, true}) {
      BoardDetectionOptions options;
      options.classic_through_mirror = classic_first;
      const BoardDetection d = BoardDetector(board, options).detect(image);
      ASSERT_TRUE(d.found) << name << ": " << d.reason;
      EXPECT_NE(d.method.find("raw image, wide search"), std::string::npos)
          << name << ": " << d.method;
    }
  }
  EXPECT_EQ(opencv_found, 3);  // SB finds all three (realdata_detect)
}

// The largest distance from a corner of `a` to the nearest corner of `b` (any order).
double farthest_corner(const std::vector<Eigen::Vector2d>& a,
                       const std::vector<Eigen::Vector2d>& b) {
  double farthest = 0;
  for (const Eigen::Vector2d& p : a) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& q : b) nearest = std::min(nearest, (p - q).norm());
    farthest = std::max(farthest, nearest);
  }
  return farthest;
}

// Issue 26 part 1: the wide search's grid is refined at once, and looked for again in a view
// centred on it only where the refinement left a corner where it started (KaidanOmni17, above).
// On KaidanOmni 4 and 16 (the views findChessboardCorners finds) the refinement reaches every
// corner: no view is searched (it cost 45-65 ms of their 0.11-0.12 CPU s), and no corner is left
// off: each is where the same refinement (refine_detected_corners under the same model: the
// approximate one of the image's inscribed circle, as the detector's where it finds no mirror
// circle, KaidanOmni's case) converges from other starts, the corners of findChessboardCornersSB's
// exhaustive search with CALIB_CB_ACCURACY (themselves up to 0.8 px away).
TEST(RealDataKaidanOmniWide, WhereTheRefinementReachesEveryCornerNoViewIsSearched) {
  const BoardSpec board{11, 7, 0.03};
  for (const char* name : {"KaidanOmni4.jpg", "KaidanOmni16.jpg"}) {
    const cv::Mat image =
        read_image(fs::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata/ocamcalib" / name);
    BoardDetectionOptions options;
    const MirrorCircle inscribed{Eigen::Vector2d((image.cols - 1) / 2.0, (image.rows - 1) / 2.0),
                                 0.5 * std::min(image.cols, image.rows), 0.0};
    options.camera = approximate_camera(inscribed, options.rim_zs, options.mirror_reflection);
    const BoardDetection d = BoardDetector(board, options).detect(image);
    ASSERT_TRUE(d.found) << name << ": " << d.reason;
    EXPECT_EQ(d.method, "raw image, wide search") << name;
    const cv::Mat gray = to_gray_float(image);
    cv::Mat gray8;
    gray.convertTo(gray8, CV_8U, 255.0);
    std::vector<cv::Point2f> sb;
    ASSERT_TRUE(cv::findChessboardCornersSB(
        gray8, cv::Size(board.cols, board.rows), sb,
        cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY))
        << name;
    std::vector<Eigen::Vector2d> from_sb;
    for (const cv::Point2f& p : sb) from_sb.emplace_back(p.x, p.y);
    const double sb_own = farthest_corner(d.corners_px, from_sb);
    refine_detected_corners(gray, board, options, *options.camera, &from_sb);
    const double refined = farthest_corner(d.corners_px, from_sb);
    std::printf(
        "[ figure ] %s: every corner within %.4f px of the refinement from "
        "findChessboardCornersSB's corners (%.3f px of those)\n",
        name, refined, sb_own);
    EXPECT_LT(refined, 0.01) << name;
  }
}

// Issue 26 part 1: a --board larger than the real board (13x8 on KaidanOmni's 11x7), through a
// mirror, is reported with the size of the largest grid of the raw image's exhaustive search when
// the checker pattern ends there on every side: before, after the ring of 16 views and the
// exhaustive search of three more (about 2.6 CPU s per image, 1.2 now: docs/realdata.md), as "no
// checkerboard" (these boards have no light margin, which the views' probe needs).
TEST(RealDataKaidanOmniWrongBoard, ABoardLargerThanTheOneInViewIsNamedFromTheRawImage) {
  const BoardDetector detector({13, 8, 0.03}, {});
  for (const char* name : {"KaidanOmni1.jpg", "KaidanOmni10.jpg"}) {
    const BoardDetection d = detector.detect(
        read_image(fs::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata/ocamcalib" / name));
    EXPECT_FALSE(d.found) << name;
    const bool named = d.reason.find("a checkerboard of 11x7") != std::string::npos ||
                       d.reason.find("a checkerboard of 7x11") != std::string::npos;
    EXPECT_TRUE(named) << name << ": " << d.reason;
    EXPECT_NE(d.reason.find("ending there on every side"), std::string::npos) << d.reason;
  }
}

// Issue 26 part 1: where the raw image shows a checker grid that its quick and exhaustive searches
// did not take for the board, the ring of 16 views and the exhaustive search of views are not
// run (they found no board there on any real set or render measured, and cost most of a wrong
// --board's CPU: docs/realdata.md). KaidanOmni8 with 13x8 (its board is 11x7, of which the raw
// image's largest grid is a 6x9 part, the checker pattern going on beyond it on two sides):
// "no checkerboard" after the 3 views at saddle clusters and the raw image.
TEST(RealDataKaidanOmniWrongBoard, AGridInTheRawImageThatIsNotTheBoardEndsBeforeTheRingOfViews) {
  const BoardDetection d = detect_real({13, 8, 0.03}, "ocamcalib/KaidanOmni8.jpg");
  EXPECT_FALSE(d.found);
  EXPECT_TRUE(ring_not_searched(d.reason)) << d.reason;
}

// Issue 26 part 1 (absentomni): a wrong --board through a mirror where the raw image's largest grid
// is only a part of the board seen (KaidanOmni8: 6x9 of its 11x7) or no board's grid at all
// (KaidanOmni3: corners running off the board along its compressed edge) is reported without the
// raw image's upsampled exhaustive search for the board, which found no board there on any set or
// render measured and was 0.4-0.8 of their 1.4-1.8 CPU s at 1280 x 960 (docs/realdata.md); the
// reason names that grid. On main the reason ends at "nor in the raw image", after that search.
// (VMRImage0 with 9x7, measured here too, is now named from a view: the next test.)
TEST(RealDataKaidanOmniWrongBoard, WhereTheRawImagesGridIsNoWholeBoardItsExhaustiveSearchIsNotRun) {
  for (const auto& [file, board] :
       {std::pair<const char*, BoardSpec>{"ocamcalib/KaidanOmni8.jpg", {13, 8, 0.03}},
        {"ocamcalib/KaidanOmni3.jpg", {13, 8, 0.03}}}) {
    const BoardDetection d = detect_real(board, file);
    EXPECT_FALSE(d.found) << file;
    EXPECT_TRUE(ring_not_searched(d.reason)) << file << ": " << d.reason;
    EXPECT_NE(d.reason.find(", whose largest grid, "), std::string::npos)
        << file << ": " << d.reason;
    EXPECT_NE(d.reason.find("is no whole board (its exhaustive search for the board not run)"),
              std::string::npos)
        << file << ": " << d.reason;
  }
}

// Issue 26 part 1 (absent5): a wrong --board through a mirror where the raw image's largest grid
// can be a part of the board asked (KaidanOmni8 with 13x8: its 6x9 part of the 11x7 board) is not
// looked for in a view at a saddle cluster that cuts that grid (the board, when present, contains
// it, so such a view cannot hold the whole board): KaidanOmni8's three views each cut it. On main
// "in 3 perspective views (at saddle-point clusters) nor in the raw image", after the three quick
// searches (0.055-0.075 CPU s each at 1280 x 960).
TEST(RealDataKaidanOmniWrongBoard, AViewAtASaddleClusterCuttingTheRawImagesGridIsNotSearched) {
  const BoardDetection d = detect_real({13, 8, 0.03}, "ocamcalib/KaidanOmni8.jpg");
  EXPECT_FALSE(d.found);
  EXPECT_NE(d.reason.find(" of 3 perspective views at saddle-point clusters ("), std::string::npos)
      << d.reason;
  EXPECT_NE(d.reason.find(" of them cutting the raw image's largest grid) nor in the raw image"),
            std::string::npos)
      << d.reason;
  EXPECT_NE(d.reason.find(", whose largest grid, 6x9, "), std::string::npos) << d.reason;
}

// Issue 26 part 1 (absent4): the views' probe for a whole board of another size searches the view
// at half its side (a third of its CPU). VMRImage0 with 9x7 (its board is 7x6): the probe of the
// view centred on the grid seen in a view at a saddle cluster now sees the whole 7x6 board with
// its light margin all around and names it; on main (the view probed at its full side) the reason
// was "no checkerboard of 9x7 ... nor in the raw image, whose largest grid, 6x4, is no whole
// board".
TEST(RealDataKaidanOmniWrongBoard, TheViewsProbeAtHalfTheirSideNamesAWholeBoardWithItsMargin) {
  const BoardDetection d = detect_real({9, 7, 0.03}, "ocamcalib/VMRImage0.jpg");
  EXPECT_FALSE(d.found);
  EXPECT_NE(d.reason.find("a checkerboard of 7x6 with its margin all around in the view centred "
                          "on the grid seen in the view at a saddle cluster"),
            std::string::npos)
      << d.reason;
}

// Issue 26 part 1: a --board that cannot contain the raw image's largest grid, the checker pattern
// ending at the grid on both sides of a way the board is longer, is named from that grid right
// after the raw image's wide search, without the views and the exhaustive search. KaidanOmni16
// with 13x8: its 7x11 board is the grid, whose pattern ends at its first and last rows (13 > 11;
// beyond one of its columns a square alternates faintly, so it is not seen whole). Before, "no
// checkerboard" after the views and the raw image's exhaustive search (1.2 CPU s at 1280 x 1024,
// 0.47 now: docs/realdata.md).
TEST(RealDataKaidanOmniWrongBoard, ABoardThatCannotContainTheRawImagesGridIsNamedFromIt) {
  const BoardDetection d = detect_real({13, 8, 0.03}, "ocamcalib/KaidanOmni16.jpg");
  EXPECT_FALSE(d.found);
  const bool named =
      d.reason.find("a checkerboard of 11x7 in the raw image") != std::string::npos ||
      d.reason.find("a checkerboard of 7x11 in the raw image") != std::string::npos;
  EXPECT_TRUE(named) << d.reason;
  EXPECT_NE(d.reason.find("ending there on both sides"), std::string::npos) << d.reason;
}

// The raw image's largest grid now comes before its exhaustive search for the board (issue 26
// part 1): where that grid is a part of the board (KaidanOmni3: 3x7 of its 11x7), the board is
// still found, by the raw image's wide search, which comes before both.
TEST(RealDataKaidanOmni, APartOfTheBoardAsTheRawImagesLargestGridLeavesItToTheExhaustiveSearch) {
  const BoardDetection d = detect_real({11, 7, 0.03}, "ocamcalib/KaidanOmni3.jpg");
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_NE(d.method.find("raw image, wide search"), std::string::npos) << d.method;
}

// Issue 26 part 1: where the raw image's largest grid (its exhaustive search for any grid) is a
// part of the board (MiniOmni12: 6x11 of its 11x7), the raw image's exhaustive search for the
// board is confined to where the board can lie around that grid; the board is still found there.
TEST(RealDataMiniOmni, TheExhaustiveSearchAroundAPartOfTheBoardStillFindsIt) {
  const BoardDetection d = detect_real({11, 7, 0.03}, "ocamcalib/MiniOmni12.jpg");
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_EQ(d.method, "raw image, exhaustive search");
}

// Issue 26 part 1: where the raw image's largest grid has the board's size, it is the board,
// found without the raw image's exhaustive search for the board. Through a mirror the raw image's
// wide search now comes first (it finds KaidanOmni15's board, where this was measured first);
// without one, Fisheye190deg5 (7x6, about 190 degrees) is found so and by nothing before it
// (findChessboardCorners misses it; cv::findChessboardCornersSB's own result on this image depends
// on the RNG state, tests/board/opencv_sb_test.cpp). Its corners' accuracy is not asserted: in the
// image's compressed top they lie up to 4.8 px from where cv::cornerSubPix (5 x 5) converges from
// them, and this view raises the set's calibration rms from 0.160 px (4 views) to 0.458 px (5
// views; cornerSubPix 5 x 5 of the same grids: 0.898 px; realdata_detect --threads 1).
TEST(FisheyeRealData, TheRawImagesLargestGridOfTheBoardsSizeIsTheBoard) {
  const BoardSpec board{7, 6, 0.03};
  const BoardDetection d =
      detect_real(board, "fisheye/Fisheye190deg/Fisheye190deg5.jpg", /*mirror=*/false);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_EQ(d.method, "raw image, exhaustive search for any grid");
  EXPECT_EQ(d.corners_px.size(), static_cast<size_t>(board.corner_count()));
}

}  // namespace
}  // namespace omni3d
