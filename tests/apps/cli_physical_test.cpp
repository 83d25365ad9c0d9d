// Issue 25: `omni3d calibrate --model physical` through the real binary, on corners projected
// here through the exact reflection of a camera displaced and tilted off F': the physical model
// recovers the placement and says in words that the data support it; bad flags exit 2 naming the
// flag and write nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include "cli.h"
#include "omni3d/board/pose_sampling.h"
#include "omni3d/io/config.h"
#include "omni3d/model/physical_camera.h"
#include "omni3d/pipelines/calib_files.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using test_support::CliResult;

const BoardSpec kBoard{8, 6, 0.04};
const HyperbolicMirror kMirror{0.0281, 0.0234, 0.03};

// 1.5 mm across and 1 mm along the axis, tilted 0.4 degree about x.
CatadioptricSensor displaced_sensor() {
  PinholeCamera camera;
  camera.width = camera.height = 1024;
  camera.fx = camera.fy = 1333.0;
  camera.cx = camera.cy = 511.5;
  const Rigid3d nominal = CatadioptricSensor::nominal_placement(kMirror);
  return CatadioptricSensor(
      kMirror, camera,
      Rigid3d(nominal.rotation * Eigen::AngleAxisd(0.007, Eigen::Vector3d::UnitX()),
              nominal.translation + Eigen::Vector3d(1.5e-3, 0.0, 1e-3)));
}

pipelines::CornersFile exact_corners(const CatadioptricSensor& sensor, int count) {
  pipelines::CornersFile file;
  file.image_width = file.image_height = 1024;
  file.board = kBoard;
  std::mt19937 rng(11);
  PoseSampling sampling;
  sampling.distance_min = 0.3;
  sampling.distance_max = 1.2;
  for (int attempt = 0; attempt < 40 * count && static_cast<int>(file.views.size()) < count;
       ++attempt) {
    const Rigid3d pose = sample_sensor_from_board(rng, kBoard, sampling);
    CalibrationView view{"view" + std::to_string(file.views.size()), {}};
    for (const Eigen::Vector3d& point : kBoard.points()) {
      Eigen::Vector2d px;
      if (!sensor.project_exact(pose * point, &px) || !(px.minCoeff() > 0 && px.maxCoeff() < 1023))
        break;
      view.corners_px.push_back(px);
    }
    if (view.corners_px.size() == kBoard.points().size()) file.views.push_back(view);
  }
  return file;
}

class CliPhysical : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::fresh_test_folder("cli_physical");
    const CatadioptricSensor sensor = displaced_sensor();
    pipelines::write_corners_file(dir_ / "c.yaml", exact_corners(sensor, 14));
    Eigen::Vector2d centre;
    double radius = 0.0;
    ASSERT_TRUE(PhysicalCamera<double>::from_sensor(sensor).rim_image(&centre, &radius));
    rim_ = std::to_string(centre.x()) + "," + std::to_string(centre.y()) + "," +
           std::to_string(radius);
  }
  CliResult omni3d(const std::string& args) const { return test_support::run_omni3d(dir_, args); }
  void expect_refused(const std::string& args, const std::string& part) const {
    SCOPED_TRACE(args);
    const CliResult r = omni3d(kCalibrate + args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "p.yaml"));
  }
  const std::string kCalibrate =
      "calibrate --corners c.yaml --board 8x6 --square 0.04 --out p.yaml";
  fs::path dir_;
  std::string rim_;
};

TEST_F(CliPhysical, RecoversThePlacementAndSaysTheDataSupportIt) {
  const CliResult r = omni3d(kCalibrate + " --model physical --mirror 0.0281,0.0234,0.03 " +
                             "--physical-fix a,b --rim-circle " + rim_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("the data support the physical (non-central) model"), std::string::npos)
      << r.out;
  const ConfigNode yaml = ConfigNode::load(dir_ / "p.yaml");
  EXPECT_EQ(yaml.at("model").as_string(), "physical");
  EXPECT_NEAR(yaml.at("offset_x").as_double(), 1.5e-3, 1e-6);
  EXPECT_NEAR(yaml.at("offset_z").as_double(), 1e-3, 1e-6);
  EXPECT_NEAR(yaml.at("tilt_x").as_double(), 0.007, 1e-6);
  EXPECT_LT(yaml.at("rms_px").as_double(), 1e-4);
  EXPECT_GT(yaml.at("comparison").at("unified").at("bic").as_double(),
            yaml.at("comparison").at("physical").at("bic").as_double() + 10.0);
}

TEST_F(CliPhysical, BadFlagsExitWith2AndWriteNothing) {
  expect_refused(" --model physical", "--mirror: --model physical needs the mirror's a,b");
  expect_refused(" --model physical --mirror 0.0281,0.0234", "got 2");
  expect_refused(" --mirror 0.0281,0.0234,0.03", "only with --model physical");
  expect_refused(" --model physical --mirror 0.0281,0.0234,0.03 --physical-fix xi",
                 "--physical-fix: unknown parameter 'xi'");
  expect_refused(" --model physical --mirror 0.0281,0.0234,0.03 --rim-circle 500,500",
                 "--rim-circle");
  expect_refused(" --model physical --mirror 0.0281,0.0234,0.03 --no-mirror", "--no-mirror");
}

}  // namespace
}  // namespace omni3d
