#include "omni3d/pipelines/stereo_calibrate.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <utility>
#include <vector>

#include "../board/synthetic.h"
#include "omni3d/io/error.h"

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
    EXPECT_NE(std::string(e.what()).find("no stereo_calib.yaml written"), std::string::npos) << e.what();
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

}  // namespace
}  // namespace omni3d::pipelines
