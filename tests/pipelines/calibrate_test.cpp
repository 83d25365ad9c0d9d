#include "omni3d/pipelines/calibrate.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "../board/synthetic.h"
#include "../board/synthetic_image.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/frame_source.h"
#include "omni3d/io/sequence.h"
#include "omni3d/pipelines/calibrate_live.h"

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
