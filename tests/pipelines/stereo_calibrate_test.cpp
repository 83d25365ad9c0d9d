#include "omni3d/pipelines/stereo_calibrate.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "../board/synthetic.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"

namespace omni3d::pipelines {
namespace {

// Six noisy board pairs of a rig whose sensors are given the other way round (--low and --high
// exchanged): the pipeline refuses the rig as stereo-calibrate does, unless the caller scores it
// (the scenario's stereo_relative_pose_images stage), and then it gives the rig the estimator
// gives for these cameras and views.
TEST(StereoCalibratePipeline, SwappedSensorsAreRefusedUnlessTheCallerScoresThem) {
  const UnifiedCamera<double> low = testing::distorted_test_camera();
  UnifiedCamera<double> high = low;
  high.params()[UnifiedCamera<double>::kXi] = 0.9;
  const Rigid3d high_from_low(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 0.1));
  const BoardSpec board{8, 6, 0.04};
  std::mt19937 rng(7);
  BoardPairs pairs;
  std::vector<std::string> low_files, high_files;
  while (pairs.views.size() < 6) {
    const Rigid3d pose = testing::random_board_pose(rng, board);
    StereoView v{"pair" + std::to_string(pairs.views.size()), board.points(), {}, {}, false};
    // Swapped: the high sensor's corners as the low ones.
    if (!testing::project_board(high, high_from_low * pose, board, &v.corners_low) ||
        !testing::project_board(low, pose, board, &v.corners_high)) {
      continue;
    }
    testing::add_pixel_noise(rng, 0.1, &v.corners_low);
    testing::add_pixel_noise(rng, 0.1, &v.corners_high);
    pairs.views.push_back(v);
    pairs.low.emplace_back(v.corners_low);
    pairs.high.emplace_back(v.corners_high);
    low_files.push_back(v.name + "_low.png");
    high_files.push_back(v.name + "_high.png");
  }
  StereoCalibratePipelineOptions options;
  options.out = "stereo_calib.yaml";
  try {
    calibrate_stereo_pairs(pairs, low_files, high_files, board, high, low, options);
    FAIL() << "a rig with its sensors swapped was accepted";
  } catch (const EstimationError& e) {
    EXPECT_NE(std::string(e.what()).find("swapped"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no stereo_calib.yaml written"), std::string::npos)
        << e.what();
  }
  options.refuse_implausible = false;
  const StereoCalibrationRun run =
      calibrate_stereo_pairs(pairs, low_files, high_files, board, high, low, options);
  EXPECT_NE(swapped_sensors_reason(run.report.rig), "");
  EXPECT_NEAR(run.report.rig.baseline_m(), 0.1, 1e-3);
  EXPECT_FALSE(run.low_own || run.high_own);  // both cameras given: neither calibrated here
  const StereoCalibrationReport direct = calibrate_stereo(high, low, pairs.views, {});
  EXPECT_EQ(run.report.rig.high_from_low.translation, direct.rig.high_from_low.translation);
  EXPECT_EQ(run.report.rig.high_from_low.rotation.coeffs(),
            direct.rig.high_from_low.rotation.coeffs());
  EXPECT_EQ(run.report.rms_px, direct.rms_px);
}

// detect_board_pairs over image files gives what BoardPairDetector gives for the same images
// added one at a time, names each image by its path, and refuses an unreadable one by name.
TEST(DetectBoardPairs, IsTheDetectorOverTheFilesNamedByTheirPaths) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("omni3d_detect_board_pairs_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<fs::path> low, high;
  for (int i = 0; i < 2; ++i) {
    for (auto* side : {&low, &high}) {
      side->push_back(dir / ((side == &low ? "l" : "h") + std::to_string(i) + ".png"));
      const cv::Mat blank(240, 240, CV_8UC1, cv::Scalar(20 + 10 * (2 * i + (side == &high))));
      write_image(side->back(), blank, ImageBits::k8);
    }
  }
  const BoardSpec board{9, 6, 0.04};
  BoardPairDetector detector(board, std::nullopt, std::nullopt);
  for (size_t i = 0; i < low.size(); ++i) {
    detector.add(low[i].string(), high[i].string(), read_image(low[i]), read_image(high[i]),
                 board_pair_view_name(low[i], high[i]));
  }
  EXPECT_EQ(board_pair_view_name(low[1], "/other/h1.png"), "l1.png + h1.png");
  const BoardPairs whole = detect_board_pairs(low, high, board, std::nullopt, std::nullopt);
  EXPECT_EQ(whole.skipped, detector.pairs().skipped);
  ASSERT_EQ(whole.skipped.size(), 4u);
  EXPECT_EQ(whole.skipped[0].rfind(low[0].string() + ": no board: ", 0), 0u) << whole.skipped[0];
  const std::vector<fs::path> missing = {low[0], dir / "missing.png"};
  try {
    detect_board_pairs(missing, high, board, std::nullopt, std::nullopt);
    FAIL() << "a missing image was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "missing.png").string()) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace omni3d::pipelines
