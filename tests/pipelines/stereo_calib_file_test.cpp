#include "omni3d/pipelines/stereo_calib_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "omni3d/io/error.h"

namespace omni3d {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("omni3d_stereo_calib_file_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

StereoRig sample_rig() {
  StereoRig rig;
  rig.low = UnifiedCamera<double>::ideal(0.95, 300.0, -301.0, 512.25, 509.5);
  rig.low.params()[UnifiedCamera<double>::kK1] = -0.01;
  rig.high = UnifiedCamera<double>::ideal(0.9, 310.0, -309.0, 511.0, 510.0);
  rig.high_from_low =
      Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Eigen::Vector3d(1, 2, 3).normalized())),
              Eigen::Vector3d(-0.0004, 0.0001, 0.0999));
  return rig;
}

TEST(StereoCalibFile, RoundTripIsExact) {
  const StereoRig rig = sample_rig();
  StereoCalibrationReport report;
  report.rms_px = 0.1;
  const auto file = temp_file("rig.yaml");
  pipelines::write_stereo_calib(file, rig, &report);
  const StereoRig back = pipelines::read_stereo_calib(file);
  EXPECT_EQ(back.low.params(), rig.low.params());
  EXPECT_EQ(back.high.params(), rig.high.params());
  EXPECT_LT(rotation_angle_between(back.high_from_low, rig.high_from_low), 1e-15);
  EXPECT_EQ(back.high_from_low.translation, rig.high_from_low.translation);
}

TEST(StereoCalibFile, BadFieldsNameTheKey) {
  const auto file = temp_file("bad.yaml");
  pipelines::write_stereo_calib(file, sample_rig());
  std::string text;
  {
    std::ifstream in(file);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto expect_error = [&](const std::string& changed, const std::string& key) {
    const auto bad = temp_file("bad_edit.yaml");
    std::ofstream(bad) << changed;
    try {
      pipelines::read_stereo_calib(bad);
      FAIL() << "no error for " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
    }
  };
  std::string misspelt = text;
  misspelt.replace(misspelt.find("baseline_m"), 10, "baselin_m");
  expect_error(misspelt, "baselin_m");
  std::string wrong_baseline = text;
  wrong_baseline.replace(wrong_baseline.find("baseline_m: ") + 12, 3, "0.2");
  expect_error(wrong_baseline, "baseline_m");
}

}  // namespace
}  // namespace omni3d
