// Issue 23 part 4 through the real binary: `omni3d slam A --save-map MAP` on a first drive, then
// `omni3d slam B --map MAP --localise` on a second drive through the same scene on another line;
// scored here (never by the estimator) against the second drive's truth, in the first drive's
// world without any alignment. Bad maps are refused naming the file and the key (exit 2), with
// nothing written. Inputs: the cli_slam_map fixture (make_slam_map_inputs.sh).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli.h"
#include "omni3d/eval/trajectory_metrics.h"
#include "omni3d/pipelines/tum.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using test_support::CliResult;
using test_support::read_text;

const fs::path& inputs() {
  static const fs::path d = fs::path(OMNI3D_BINARY_DIR) / "test_out" / "cli_slam_map";
  return d;
}
std::string input(const std::string& name) { return (inputs() / name).string(); }

// Scoring: the low sensor of a render's truth, world_from_low (truth.json's sensor_from_rig).
eval::Trajectory low_truth(const fs::path& render) {
  const json truth = json::parse(read_text(render / "truth.json"));
  Rigid3d rig_from_low;
  for (const json& s : truth.at("sensors")) {
    if (s.at("name") != "low") continue;
    const json& r = s.at("sensor_from_rig");
    const Eigen::Quaterniond q(r["rotation"]["w"], r["rotation"]["x"], r["rotation"]["y"],
                               r["rotation"]["z"]);
    const auto t = r["translation"].get<std::vector<double>>();
    rig_from_low = Rigid3d(q, Eigen::Vector3d(t[0], t[1], t[2])).inverse();
  }
  eval::Trajectory out = pipelines::read_tum_file(render / "trajectory_truth.tum");
  for (eval::TimedPose& p : out) p.world_from_body = p.world_from_body * rig_from_low;
  return out;
}

class CliSlamMap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (fs::exists(inputs() / "map_a" / "map.json")) return;
    const std::string command = std::string("sh ") + OMNI3D_SOURCE_DIR +
                                "/tests/apps/make_slam_map_inputs.sh " + OMNI3D_BINARY_DIR +
                                "/apps/omni3d " + OMNI3D_SOURCE_DIR + " " + inputs().string();
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  void SetUp() override { dir_ = test_support::fresh_test_folder("cli_slam_map"); }
  CliResult omni3d(const std::string& args) const { return test_support::run_omni3d(dir_, args); }
  std::string localise(const std::string& map, const std::string& rig = "") const {
    return "slam " + input("drive_b") + " --stereo-calib " +
           (rig.empty() ? input("stereo_calib_design_512.yaml") : rig) +
           " --max-features 1500 --map " + map + " --localise --out out --quiet";
  }
  // A copy of the fixture's map that a test may damage.
  fs::path map_copy() const {
    fs::copy(inputs() / "map_a", dir_ / "map", fs::copy_options::recursive);
    return dir_ / "map";
  }
  void expect_refused(const std::string& args, const std::string& part) const {
    SCOPED_TRACE(args);
    const CliResult r = omni3d(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out"));
  }
  fs::path dir_;
};

TEST_F(CliSlamMap, TheSavedMapHoldsTheFirstDrivesKeyframesAndLandmarks) {
  const json summary = json::parse(read_text(inputs() / "slam_a" / "summary.json"));
  const json map = json::parse(read_text(inputs() / "map_a" / "map.json"));
  EXPECT_EQ(map["format"], "omni3d slam map");
  EXPECT_EQ(map["version"], 1);
  EXPECT_EQ(map["keyframes"].size(), summary["keyframes"].get<std::size_t>());
  EXPECT_EQ(map["landmarks"].size(), summary["landmarks"].get<std::size_t>());
  for (const char* file : {".omni3d-output", "features.yml", "stereo_calib.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(inputs() / "map_a" / file)) << file;
  }
}

// Issue 23 part 7: the frames are read and their features computed on other threads, several
// frames at once, while one is tracked. On one thread (everything in turn) and on three the
// outputs are the bytes of the fixture's run (default threads).
TEST_F(CliSlamMap, OneThreadOrThreeGiveTheSameBytes) {
  for (const char* threads : {"1", "3"}) {
    SCOPED_TRACE(threads);
    const std::string out = std::string("out") + threads;
    const CliResult r = omni3d(
        "slam " + input("drive_a") + " --stereo-calib " + input("stereo_calib_design_512.yaml") +
        " --max-features 1500 --out " + out + " --threads " + threads + " --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* file : {"trajectory.tum", "map.ply", "frames.csv", "summary.json"}) {
      EXPECT_EQ(read_text(dir_ / out / file), read_text(inputs() / "slam_a" / file)) << file;
    }
  }
  EXPECT_FALSE(read_text(inputs() / "slam_a" / "trajectory.tum").empty());
}

TEST_F(CliSlamMap, TheSecondDriveIsLocalisedInTheFirstDrivesMapWhichStaysAsItWas) {
  const std::string before =
      read_text(inputs() / "map_a" / "map.json") + read_text(inputs() / "map_a" / "features.yml");
  const CliResult r = omni3d(localise(input("map_a")));
  ASSERT_EQ(r.status, 0) << r.err;
  const json summary = json::parse(read_text(dir_ / "out" / "summary.json"));
  EXPECT_TRUE(summary["localised_in_map"].get<bool>());
  EXPECT_EQ(summary["poses"], summary["frames"]);
  EXPECT_EQ(summary["keyframes"],
            json::parse(read_text(input("slam_a/summary.json")))["keyframes"]);
  EXPECT_EQ(before, read_text(inputs() / "map_a" / "map.json") +
                        read_text(inputs() / "map_a" / "features.yml"));
  // The first drive's world is its first low frame: the second drive's truth put there.
  const eval::Trajectory a = low_truth(inputs() / "drive_a");
  eval::Trajectory truth = low_truth(inputs() / "drive_b");
  const Rigid3d map_from_world = a.front().world_from_body.inverse();
  for (eval::TimedPose& p : truth) p.world_from_body = map_from_world * p.world_from_body;
  const eval::AssociatedPairs pairs =
      eval::associate(pipelines::read_tum_file(dir_ / "out" / "trajectory.tum"), truth);
  ASSERT_EQ(pairs.size(), truth.size());
  const eval::AbsoluteError ate =
      eval::absolute_trajectory_error(pairs, eval::align(pairs, eval::AlignmentKind::kNone));
  EXPECT_LT(ate.rmse_m, 0.03);
  EXPECT_LT(ate.rotation_rmse_deg, 0.5);
  std::cout << "second drive in the first one's map: ATE " << ate.rmse_m << " m (max " << ate.max_m
            << " m, rotation " << ate.rotation_rmse_deg << " deg)\n";
}

TEST_F(CliSlamMap, AMissingCorruptOrNewerMapIsRefusedNamingTheFileAndKey) {
  const fs::path map = map_copy();
  const std::string original = read_text(map / "map.json");
  std::ofstream(map / "map.json") << original.substr(0, original.size() / 2);
  expect_refused(localise(map.string()), (map / "map.json").string() + ": not JSON");
  json j = json::parse(original);
  j["version"] = 2;
  std::ofstream(map / "map.json") << j.dump();
  expect_refused(localise(map.string()), (map / "map.json").string() + ": version: is 2");
  j["version"] = 1;
  j["keyframes"][0].erase("low_from_world");
  std::ofstream(map / "map.json") << j.dump();
  expect_refused(localise(map.string()), "keyframes[0].low_from_world: required key is missing");
  std::ofstream(map / "map.json") << original;
  std::ofstream(map / "features.yml") << "version: 1\nkeyframes: [ {low: ";
  expect_refused(localise(map.string()), (map / "features.yml").string());
  fs::remove(map / "features.yml");
  expect_refused(localise(map.string()), (map / "features.yml").string());
}

TEST_F(CliSlamMap, AMapOfAnotherRigOrOtherFeaturesIsRefused) {
  std::string rig = read_text(input("stereo_calib_design_512.yaml"));
  rig.replace(rig.find("gamma_u: 173.78525282351725"), 27, "gamma_u: 180.0");
  std::ofstream(dir_ / "RIG_other.yaml") << rig;
  expect_refused(localise(input("map_a"), (dir_ / "RIG_other.yaml").string()),
                 input("map_a/stereo_calib.yaml") + ": low: differs");
  expect_refused(localise(input("map_a")) + " --features orb",
                 input("map_a/map.json") + ": features");
  expect_refused("slam " + input("drive_b") + " --stereo-calib " +
                     input("stereo_calib_design_512.yaml") + " --localise --out out",
                 "--map");
}

}  // namespace
}  // namespace omni3d
