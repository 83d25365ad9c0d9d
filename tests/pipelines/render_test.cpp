// `omni3d render`'s own file (pipelines/render.h): a stereo render's stereo_calib.yaml holds both
// sensors' unified models and the high sensor's pose from the low one's; one sensor, no file.
#include "omni3d/pipelines/render.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "omni3d/pipelines/stereo_calib_file.h"
#include "temp_dir.h"

namespace omni3d::pipelines {
namespace {

TEST(WriteSequenceStereoCalib, HighFromLowComesFromEachSensorFromRig) {
  const auto dir = fresh_temp_dir("render_test");
  sim::SequenceTruth truth;
  truth.sensors.resize(1);
  truth.sensors[0].unified = UnifiedCamera<double>::ideal(0.95, 300.0, -301.0, 256.0, 255.0);
  truth.sensors[0].sensor_from_rig =
      Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())),
              Eigen::Vector3d(0.01, 0.0, -0.05));
  write_sequence_stereo_calib(dir, truth);
  EXPECT_FALSE(std::filesystem::exists(dir / "stereo_calib.yaml"));  // one sensor

  truth.sensors.push_back(truth.sensors[0]);
  truth.sensors[1].unified = UnifiedCamera<double>::ideal(0.9, 310.0, -309.0, 250.0, 260.0);
  truth.sensors[1].sensor_from_rig =
      Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX())),
              Eigen::Vector3d(0.0, 0.02, 0.05));
  write_sequence_stereo_calib(dir, truth);
  const StereoRig rig = read_stereo_calib(dir / "stereo_calib.yaml");
  EXPECT_EQ(rig.low.params(), truth.sensors[0].unified.params());
  EXPECT_EQ(rig.high.params(), truth.sensors[1].unified.params());
  // A point of the low sensor's frame, through the rig, into the high sensor's.
  const Eigen::Vector3d p_low(0.3, -0.2, 1.5);
  const Eigen::Vector3d p_rig = truth.sensors[0].sensor_from_rig.inverse() * p_low;
  EXPECT_LT((rig.high_from_low * p_low - truth.sensors[1].sensor_from_rig * p_rig).norm(), 1e-12);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace omni3d::pipelines
