// Wide-angle cameras without a mirror through the command line (issue 26 part 5): renders of two
// lenses side by side (tests/apps/data/lens_design_320.yaml: the unified lens law, a 190-degree
// field, 12 cm apart) through `stereo-calibrate --no-mirror` and `slam --no-mirror`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "omni3d/io/config.h"

namespace omni3d {
namespace {

using test_support::CliResult;
using test_support::fresh_test_folder;
using test_support::run_omni3d;

constexpr double kTrueBaseline = 0.12;

// The rows of a TUM trajectory (t x y z qx qy qz qw).
std::vector<std::vector<double>> poses_in(const std::filesystem::path& tum) {
  std::ifstream in(tum);
  std::vector<std::vector<double>> poses;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::vector<double> values(8);
    for (double& v : values) row >> v;
    poses.push_back(values);
  }
  return poses;
}

// `omni3d render SCENE --design lens_design_320.yaml --trajectory TRAJECTORY --out OUT` in `dir`.
void render(const std::filesystem::path& dir, const std::string& scene,
            const std::string& trajectory, const std::string& out) {
  const std::string src = std::string(OMNI3D_SOURCE_DIR) + "/";
  const CliResult r = run_omni3d(dir, "render " + src + "scenes/" + scene + " --design " + src +
                                          "tests/apps/data/lens_design_320.yaml --trajectory " +
                                          src + "tests/apps/data/" + trajectory + " --out " + out +
                                          " --spp-axis 2 --quiet --threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
}

// Five pairs of the board with the lenses' exact model (calib_lens_320.yaml): the baseline and
// its direction (side by side: the high camera 12 cm along the low one's x, high_from_low =
// (-0.12, 0, 0)); then five frames along a facade, tracked by slam with that rig.
TEST(CliWideAngle, StereoCalibrateRecoversTheBaselineAndSlamTracks) {
  const std::filesystem::path dir = fresh_test_folder("cli_wide_angle");
  render(dir, "stereo_pairs_board.yaml", "lens_poses_5.yaml", "r");
  const std::string calib = std::string(OMNI3D_SOURCE_DIR) + "/tests/apps/data/calib_lens_320.yaml";
  const CliResult stereo =
      run_omni3d(dir,
                 "stereo-calibrate --no-mirror --low r/cam0/data/*.png --high "
                 "r/cam1/data/*.png --board 9x6 --square 0.04 --calib-low " +
                     calib + " --calib-high " + calib + " --out stereo_calib.yaml --quiet");
  ASSERT_EQ(stereo.status, 0) << stereo.out << stereo.err;
  const ConfigNode rig = ConfigNode::load(dir / "stereo_calib.yaml");
  const std::vector<double> t = rig.at("high_from_low").at("translation_m").as_doubles(3);
  const double baseline = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  std::cout << "[ figure ] wide-angle stereo baseline " << baseline << " m (true " << kTrueBaseline
            << "), translation " << t[0] << " " << t[1] << " " << t[2] << "\n";
  EXPECT_NEAR(baseline, kTrueBaseline, 1e-3);
  EXPECT_NEAR(t[0], -kTrueBaseline, 1e-3);

  render(dir, "building_front.yaml", "lens_line_5.yaml", "d");
  const CliResult slam = run_omni3d(
      dir,
      "slam d --stereo-calib stereo_calib.yaml --no-mirror --max-features 800 --out s --quiet");
  ASSERT_EQ(slam.status, 0) << slam.out << slam.err;
  const std::vector<std::vector<double>> poses = poses_in(dir / "s" / "trajectory.tum");
  ASSERT_EQ(poses.size(), 5u) << slam.out;
  const ConfigNode summary = ConfigNode::load(dir / "s" / "summary.json");
  EXPECT_EQ(summary.at("lost").as_int(), 0) << slam.out;
  // 1 m of travel (0.999 m along the spline): the stereo scale, within 2 %.
  const std::vector<double>& last = poses.back();
  const double travelled = std::sqrt(last[1] * last[1] + last[2] * last[2] + last[3] * last[3]);
  std::cout << "[ figure ] wide-angle slam: " << travelled << " m travelled (true 0.999)\n";
  EXPECT_NEAR(travelled, 0.999, 0.02);
}

}  // namespace
}  // namespace omni3d
