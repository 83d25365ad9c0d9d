// `omni3d slam`'s inputs as the pipelines layer reads them (pipelines/slam.h): the rig from the
// stereo calibration file with a sensor's calibration file replacing its camera, and the
// odometry with the noise given on the command line replacing the file's.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "omni3d/camera_files/files.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/pipelines/slam.h"
#include "omni3d/pipelines/stereo_calib_file.h"
#include "temp_dir.h"

namespace omni3d::pipelines {
namespace {

TEST(ReadSlamRig, ASensorsCalibrationFileReplacesItsCameraOnly) {
  const auto dir = fresh_temp_dir("slam_command_test");
  StereoRig rig;
  rig.low = UnifiedCamera<double>::ideal(0.95, 300.0, -301.0, 256.0, 255.0);
  rig.high = UnifiedCamera<double>::ideal(0.9, 310.0, -309.0, 250.0, 260.0);
  rig.high_from_low = Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 0.1));
  write_stereo_calib(dir / "stereo_calib.yaml", rig);
  const UnifiedCamera<double> low = UnifiedCamera<double>::ideal(0.8, 200.0, -201.0, 128.0, 127.0);
  write_file_atomic(dir / "low.yaml", unified_camera_yaml(low));
  SlamCommandOptions o;
  o.source.live = true;  // no sequence to check the file's image size against
  o.stereo_calib = (dir / "stereo_calib.yaml").string();
  EXPECT_EQ(read_slam_rig(o).low.params(), rig.low.params());
  o.calib_low = (dir / "low.yaml").string();
  const StereoRig read = read_slam_rig(o);
  EXPECT_EQ(read.low.params(), low.params());
  EXPECT_EQ(read.high.params(), rig.high.params());
  EXPECT_EQ(read.high_from_low.translation, rig.high_from_low.translation);
  std::filesystem::remove_all(dir);
}

TEST(ReadSlamRig, LiveWithoutAStereoCalibrationIsAFlagError) {
  SlamCommandOptions o;
  o.source.live = true;
  try {
    read_slam_rig(o);
    FAIL() << "no rig";
  } catch (const FlagError& e) {
    EXPECT_NE(std::string(e.what()).find("--live needs --stereo-calib"), std::string::npos)
        << e.what();
  }
}

TEST(ReadSlamOdometry, TheSigmasGivenReplaceTheFilesAndNoOdometryDropsIt) {
  const auto dir = fresh_temp_dir("slam_command_test");
  write_file_atomic(dir / "odometry.tum",
                    "# distance_sigma_per_m: 0.05\n# heading_sigma_per_m: 0.03\n"
                    "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n");
  SlamCommandOptions o;
  o.source.live = true;
  EXPECT_FALSE(read_slam_odometry(o).has_value());  // live: no sequence's odometry.tum
  o.odometry = (dir / "odometry.tum").string();
  o.heading_sigma_per_m = 0.5;
  o.out_of_plane_sigma_per_m = 0.0;  // 0 is given, not "not given"
  const std::optional<Odometry> odometry = read_slam_odometry(o);
  ASSERT_TRUE(odometry.has_value());
  EXPECT_EQ(odometry->poses.size(), 2u);
  EXPECT_EQ(odometry->noise.distance_sigma_per_m, 0.05);  // the file's
  EXPECT_EQ(odometry->noise.heading_sigma_per_m, 0.5);
  EXPECT_EQ(odometry->noise.heading_sigma_per_rad, OdometryNoise{}.heading_sigma_per_rad);
  EXPECT_EQ(odometry->noise.out_of_plane_sigma_per_m, 0.0);
  o.no_odometry = true;
  EXPECT_FALSE(read_slam_odometry(o).has_value());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace omni3d::pipelines
