#include "omni3d/pipelines/calibrate.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "../board/synthetic.h"
#include "../board/synthetic_image.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/frame_source.h"
#include "omni3d/io/sequence.h"
#include "omni3d/pipelines/calibrate_live.h"
#include "omni3d/pipelines/detect_images.h"

namespace omni3d::pipelines {
namespace {

namespace fs = std::filesystem;
using Camera = UnifiedCamera<double>;
const BoardSpec kBoard{8, 6, 0.04};

fs::path fresh_folder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("omni3d_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Exact corners of eight board views of a camera with no k5 and no skew (what the peers' files
// hold), with the principal point guess at the truth.
CornersFile exact_corners(const Camera& camera) {
  CornersFile corners;
  corners.image_width = corners.image_height = 1024;
  corners.principal_point =
      Eigen::Vector2d(camera.params()[Camera::kU0], camera.params()[Camera::kV0]);
  corners.board = kBoard;
  std::mt19937 rng(11);
  while (corners.views.size() < 8) {
    CalibrationView view{"view" + std::to_string(corners.views.size()) + ".png", {}};
    if (!testing::project_board(camera, testing::random_board_pose(rng, kBoard), kBoard,
                                &view.corners_px)) {
      continue;
    }
    corners.views.push_back(view);
  }
  corners.rejected.push_back({"blank.png", "no board: none found"});
  return corners;
}

Camera peer_camera() {
  Camera camera = testing::distorted_test_camera();
  camera.params()[Camera::kK5] = 0;
  camera.params()[Camera::kAlpha] = 0;
  return camera;
}

// The command from a corners file is its steps: the file read back, calibrate_corners with k5
// and skew held for the Kalibr file, CALIB.yaml of that report; the truth is recovered.
TEST(CalibrateCommand, FromACornersFileIsItsStepsAndRecoversTheCamera) {
  const fs::path dir = fresh_folder("calibrate_command");
  const Camera truth = peer_camera();
  write_corners_file(dir / "c.yaml", exact_corners(truth));
  CalibrateCommandOptions o;
  o.source.corners = (dir / "c.yaml").string();
  o.board = kBoard;
  o.out = (dir / "calib.yaml").string();
  o.kalibr_out = (dir / "kalibr.yaml").string();
  run_calibrate_command(o);

  CalibrationOptions held;
  held.fixed[Camera::kK5] = held.fixed[Camera::kAlpha] = true;
  const CornersFile corners = read_corners_file(dir / "c.yaml");
  const CalibrationReport report = calibrate_corners(corners, kBoard, held, std::nullopt);
  EXPECT_EQ(read_text_file(dir / "calib.yaml"), calibration_yaml(report, 1024, 1024));
  ASSERT_EQ(report.rejected.size(), 1u);
  EXPECT_EQ(report.rejected[0].name, "blank.png");
  EXPECT_EQ(report.camera.params()[Camera::kAlpha], 0.0);
  EXPECT_NEAR(report.camera.params()[Camera::kXi], truth.params()[Camera::kXi], 1e-6);
  EXPECT_NEAR(report.camera.params()[Camera::kGammaU], truth.params()[Camera::kGammaU], 1e-4);
  EXPECT_TRUE(fs::exists(dir / "kalibr.yaml"));
  fs::remove_all(dir);
}

// A corners file of another board, or of another square, is refused by the file and key before
// anything is written; without a source, or without any board found, nothing is written either.
TEST(CalibrateCommand, ACornersFileOfAnotherBoardIsRefusedByFileAndKey) {
  const fs::path dir = fresh_folder("calibrate_other_board");
  write_corners_file(dir / "c.yaml", exact_corners(peer_camera()));
  CalibrateCommandOptions o;
  o.source.corners = (dir / "c.yaml").string();
  o.out = (dir / "calib.yaml").string();
  for (const auto& [board, key] : {std::pair{BoardSpec{9, 6, 0.04}, "board"},
                                   std::pair{BoardSpec{8, 6, 0.05}, "board.square_m"}}) {
    o.board = board;
    try {
      run_calibrate_command(o);
      FAIL() << "a corners file of another board was used";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), o.source.corners);
      EXPECT_EQ(e.key(), key);
    }
  }
  o.source.corners.clear();
  EXPECT_THROW(run_calibrate_command(o), FlagError);
  EXPECT_FALSE(fs::exists(dir / "calib.yaml"));
  fs::remove_all(dir);
}

TEST(CalibrateCommand, TooFewViewsAreAFailedEstimationListingEveryRejectedImage) {
  CornersFile corners;
  corners.rejected = {{"a.png", "no board: x"}, {"b.png", "blurred"}};
  try {
    check_boards_found(corners, 1, "no board found in any image");
    FAIL() << "no view was accepted";
  } catch (const EstimationError& e) {
    EXPECT_EQ(std::string(e.what()),
              "no board found in any image\n  a.png: no board: x\n  b.png: blurred");
  }
  corners.views.push_back({"c.png", {}});
  EXPECT_NO_THROW(check_boards_found(corners, 1, "none"));
  EXPECT_THROW(check_boards_found(corners, 2, "fewer than 2"), EstimationError);
}

// Issue 26 part 1 (circlelazy): BoardDetector does not look for the mirror circle where the
// classic detector finds the board, so detect_boards_in_images looks for it in the set's first
// images (image_circle). On five 1024 x 1024 renders that the classic detector finds, with the
// principal point 31 px off the image centre (-25, +18 px), the principal point's start is still
// the mirror circle's centre: within 0.05 px of the median of every image's circle (the start
// before; 0.003 px here, the five centres 0.02 px apart), not the image centre (where a set
// without a circle starts, and where this one started were the circle not looked for).
TEST(DetectImages, ASetTheClassicDetectorFindsStartsAtTheMirrorCirclesCentre) {
  const fs::path dir = fresh_folder("pipelines_set_circle_test");
  Camera camera = Camera::ideal(0.9612, 347.6, -347.6, 511.5 - 25, 511.5 + 18);
  camera.params()[Camera::kK1] = -0.02;
  const BoardSpec board{9, 6, 0.05};
  const BoardDetector detector(board, {});
  std::mt19937 rng(7);
  std::vector<fs::path> images;
  std::vector<double> u, v;
  // A bound on the poses drawn, so that a detector that stops finding these boards fails the
  // test instead of hanging it.
  for (int attempt = 0; images.size() < 5; ++attempt) {
    ASSERT_LT(attempt, 100) << "the classic detector found only " << images.size() << " of 5";
    const Rigid3d pose = testing::random_board_pose(rng, board, -0.15, 0.5, 0.5, 0.8, 0.6);
    std::vector<Eigen::Vector2d> px;
    if (!testing::project_board(camera, pose, board, &px)) continue;
    cv::Mat image;
    testing::degrade(testing::render_board_image(camera, board, pose, 1024, -0.3), 0.8, 0.01,
                     static_cast<unsigned>(images.size()))
        .convertTo(image, CV_16U, 65535);
    const BoardDetection d = detector.detect(image);
    if (d.method != "raw image (findChessboardCorners)") continue;
    EXPECT_FALSE(d.circle.has_value());
    const std::optional<MirrorCircle> circle = find_mirror_circle(to_gray_float(image));
    ASSERT_TRUE(circle);
    u.push_back(circle->centre.x());
    v.push_back(circle->centre.y());
    images.push_back(dir / ("view" + std::to_string(images.size()) + ".png"));
    ASSERT_TRUE(cv::imwrite(images.back().string(), image));
  }
  std::nth_element(u.begin(), u.begin() + 2, u.end());
  std::nth_element(v.begin(), v.begin() + 2, v.end());
  const CornersFile corners = detect_boards_in_images(images, board, {}, /*threads=*/2);
  EXPECT_EQ(corners.views.size(), 5u);
  ASSERT_TRUE(corners.principal_point);
  EXPECT_LT((*corners.principal_point - Eigen::Vector2d(u[2], v[2])).norm(), 0.05)
      << corners.principal_point->transpose() << " vs " << u[2] << " " << v[2];
  EXPECT_GT((*corners.principal_point - Eigen::Vector2d(511.5, 511.5)).norm(), 25);
  fs::remove_all(dir);
}

// Three rendered board views as a mono sequence: a temporary views folder holds the kept views
// until it goes out of scope, a --views-out folder stays.
TEST(LiveViews, ATemporaryFolderIsRemovedAfterUseAndAGivenOneIsKept) {
  const fs::path dir = fresh_folder("pipelines_live_views_test");
  const Camera camera = Camera::ideal(0.95, 150.0, -150.5, 256.4, 255.2);
  const BoardSpec board{9, 6, 0.05};
  {
    SequenceWriter out(dir / "seq", /*stereo=*/false);
    std::mt19937 rng(5);
    std::vector<Eigen::Vector2d> px;
    for (int kept = 0; kept < 3;) {
      const Rigid3d pose = testing::random_board_pose(rng, board, -0.15, 0.5, 0.5, 0.8, 0.6);
      if (!testing::project_board(camera, pose, board, &px)) continue;
      cv::Mat image;
      testing::render_board_image(camera, board, pose, 512, -0.3).convertTo(image, CV_16U, 65535);
      out.add(1'000'000'000LL * ++kept, image, cv::Mat(), ImageBits::k16);
    }
  }
  const std::atomic<bool> stop = false;
  fs::path temporary;
  {
    LiveViews views("");
    temporary = views.path();
    EXPECT_FALSE(fs::exists(temporary));
    SequenceSource source(read_sequence(dir / "seq"));
    views.collect(source, 0, {}, board, stop);
    EXPECT_GE(read_sequence(temporary).frames.size(), 1u);
  }
  EXPECT_FALSE(fs::exists(temporary));
  {
    LiveViews views((dir / "kept").string());
    SequenceSource source(read_sequence(dir / "seq"));
    views.collect(source, 0, {}, board, stop);
    views.remove();
  }
  EXPECT_GE(read_sequence(dir / "kept").frames.size(), 1u);
  fs::create_directories(dir / "foreign");
  write_file_atomic(dir / "foreign" / "notes.txt", "not omni3d's");
  EXPECT_THROW(LiveViews((dir / "foreign").string()), InputError);  // before any frame is read
  fs::remove_all(dir);
}

}  // namespace
}  // namespace omni3d::pipelines
