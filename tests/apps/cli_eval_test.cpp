// Issue 24 part 2: `omni3d eval` through the real binary, on trajectories written here with known
// answers: the statistics in metrics.json and on stdout, the figures' data, the three file formats
// giving one result, and bad input (exit 2 naming file and line, exit 3 when nothing associates)
// leaving no output.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using test_support::CliResult;

// Pose k at t = k s on a curve: x = k / 2, y = sin(k / 5), z = 0.1 k, yaw k / 10.
struct Pose {
  double t, x, y, z, qx, qy, qz, qw;
};
Pose pose(int k, double dx = 0, double dy = 0, double dz = 0, double scale = 1) {
  const double yaw = k / 10.0;
  return {double(k),
          scale * (k / 2.0) + dx,
          scale * std::sin(k / 5.0) + dy,
          scale * 0.1 * k + dz,
          0,
          0,
          std::sin(yaw / 2),
          std::cos(yaw / 2)};
}

std::string tum(int n, double dx = 0, double dy = 0, double dz = 0, double scale = 1) {
  std::ostringstream out;
  out.precision(12);
  out << "# t x y z qx qy qz qw\n";
  for (int k = 0; k < n; ++k) {
    const Pose p = pose(k, dx, dy, dz, scale);
    out << p.t << ' ' << p.x << ' ' << p.y << ' ' << p.z << ' ' << p.qx << ' ' << p.qy << ' '
        << p.qz << ' ' << p.qw << '\n';
  }
  return out.str();
}

std::string euroc(int n, double dx) {
  std::ostringstream out;
  out.precision(12);
  out << "#timestamp [ns],p_x,p_y,p_z,q_w,q_x,q_y,q_z,v_x,v_y,v_z\n";
  for (int k = 0; k < n; ++k) {
    const Pose p = pose(k, dx);
    out << k << "000000000," << p.x << ',' << p.y << ',' << p.z << ',' << p.qw << ',' << p.qx << ','
        << p.qy << ',' << p.qz << ",0,0,0\n";
  }
  return out.str();
}

std::string kitti(int n) {
  std::ostringstream out;
  out.precision(12);
  for (int k = 0; k < n; ++k) {
    const Pose p = pose(k);
    const double c = std::cos(k / 10.0), s = std::sin(k / 10.0);
    out << c << ' ' << -s << " 0 " << p.x << ' ' << s << ' ' << c << " 0 " << p.y << " 0 0 1 "
        << p.z << '\n';
  }
  return out.str();
}

class CliEval : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(OMNI3D_BINARY_DIR) / "test_out" / "cli_eval" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  CliResult omni3d(const std::string& args) const { return test_support::run_omni3d(dir_, args); }
  json metrics(const std::string& out) const {
    return json::parse(test_support::read_text(dir_ / out / "metrics.json"))["stages"]["eval"];
  }
  // Exit `status`, stderr holding `part`, and no output folder.
  void expect_refused(const std::string& args, int status, const std::string& part) const {
    SCOPED_TRACE(args);
    const CliResult r = omni3d(args);
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "o"));
  }
  fs::path dir_;
};

TEST_F(CliEval, PureOffsetWithoutAlignmentIsItsLengthEverywhere) {
  write("truth.tum", tum(40));
  write("est.tum", tum(40, 0.3, -0.4, 1.2));  // |offset| = 1.3
  const CliResult r = omni3d("eval truth.tum est.tum --out o --align none --plot");
  ASSERT_EQ(r.status, 0) << r.err;
  const json m = metrics("o")["metrics"];
  for (const char* s : {"rmse", "mean", "median", "min", "max"}) {
    EXPECT_NEAR(m["ape"]["translation_m"][s].get<double>(), 1.3, 1e-9) << s;
  }
  EXPECT_NEAR(m["ape"]["translation_m"]["std"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(m["ape"]["translation_m"]["sse"].get<double>(), 40 * 1.69, 1e-7);
  EXPECT_NEAR(m["rpe"]["translation_m"]["max"].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(m["poses"]["associated"], 40);
  EXPECT_EQ(m["alignment"]["kind"], "none");
  EXPECT_NE(r.out.find("APE translation (m): rmse 1.3  mean 1.3"), std::string::npos) << r.out;
  // The figure data hold the same errors, at the poses' times.
  const json panels =
      json::parse(test_support::read_text(dir_ / "o/eval/fig_translation_errors.json"))["panels"];
  const json& ape = panels[0]["series"][0];
  ASSERT_EQ(ape["y"].size(), 40u);
  for (size_t k = 0; k < 40; ++k) {
    EXPECT_NEAR(ape["y"][k].get<double>(), 1.3, 1e-9);
    EXPECT_DOUBLE_EQ(ape["x"][k].get<double>(), double(k));
  }
  for (const char* png : {"trajectories", "translation_errors", "rotation_errors"}) {
    EXPECT_GT(fs::file_size(dir_ / "o/eval" / (std::string(png) + ".png")), 1000u) << png;
  }
  EXPECT_NE(test_support::read_text(dir_ / "o/report.html").find("eval/trajectories.png"),
            std::string::npos);
  // SE3 alignment (the default) takes the offset away.
  ASSERT_EQ(omni3d("eval truth.tum est.tum --out o2").status, 0);
  EXPECT_LT(metrics("o2")["metrics"]["ape"]["translation_m"]["max"].get<double>(), 1e-6);
  EXPECT_FALSE(fs::exists(dir_ / "o2/eval/trajectories.png"));  // no --plot, no figures
}

TEST_F(CliEval, Sim3UndoesAScaleAndOriginAlignsTheFirstPose) {
  write("truth.tum", tum(30));
  write("half.tum", tum(30, 0, 0, 0, 0.5));
  ASSERT_EQ(omni3d("eval truth.tum half.tum --out o --align sim3").status, 0);
  const json m = metrics("o")["metrics"];
  EXPECT_NEAR(m["alignment"]["scale"].get<double>(), 2.0, 1e-6);
  EXPECT_LT(m["ape"]["translation_m"]["max"].get<double>(), 1e-6);
  // Relative motions half as long: over 2 frames, the error is half of each 2-frame motion.
  ASSERT_EQ(omni3d("eval truth.tum half.tum --out o2 --align origin --delta 2").status, 0);
  const json m2 = metrics("o2")["metrics"];
  EXPECT_EQ(m2["rpe"]["translation_m"]["count"], 28);
  EXPECT_NEAR(m2["ape"]["translation_m"]["min"].get<double>(), 0.0, 1e-9);  // the first pose
}

TEST_F(CliEval, TumEurocAndKittiFilesOfOneTrajectoryGiveOneResult) {
  write("truth.tum", tum(25));
  write("truth.txt", kitti(25));
  write("est.csv", euroc(25, 0.25));
  ASSERT_EQ(omni3d("eval truth.tum est.csv --out a --align none").status, 0);
  ASSERT_EQ(omni3d("eval truth.txt est.csv --out b --align none --truth-format kitti").status, 0);
  for (const char* out : {"a", "b"}) {
    const json m = metrics(out)["metrics"];
    EXPECT_EQ(m["poses"]["associated"], 25) << out;
    EXPECT_NEAR(m["ape"]["translation_m"]["rmse"].get<double>(), 0.25, 1e-9) << out;
    EXPECT_NEAR(m["ape"]["rotation_deg"]["max"].get<double>(), 0.0, 1e-6) << out;
  }
  EXPECT_EQ(metrics("b")["params"]["reference_format"], "kitti");
}

TEST_F(CliEval, BadInputNamesTheFileAndLineAndWritesNothing) {
  write("truth.tum", tum(10));
  std::string bad = tum(10);
  bad.replace(bad.find("\n2 ") + 1, 1, "x");  // line 4 (after the header): 'x 1 ...'
  write("bad.tum", bad);
  expect_refused("eval truth.tum bad.tum --out o", 2, "bad.tum:4:");
  expect_refused("eval truth.tum missing.tum --out o", 2, "missing.tum");
  expect_refused("eval truth.tum truth.tum --out o --align sim4", 2, "--align");
  expect_refused("eval truth.tum truth.tum --out o --delta 0", 2, "--delta");
  expect_refused("eval truth.tum truth.tum --out o --delta 1.5", 2, "whole number of frames");
  expect_refused("eval truth.tum truth.tum --out o --max-time-diff nan", 2, "--max-time-diff");
  expect_refused("eval truth.tum truth.tum --out o --est-format kitti", 2,
                 "truth.tum:2: expected 12 numbers");
  write("later.tum", "100 0 0 0 0 0 0 1\n101 1 0 0 0 0 0 1\n");
  expect_refused("eval truth.tum later.tum --out o", 3, "within 0.01 s");
  expect_refused("eval truth.tum truth.tum --out o --delta 100 --delta-unit m", 3, "100 m apart");
  // An input inside --out (an earlier output of omni3d's, which it may replace) would go with
  // the folder.
  ASSERT_EQ(omni3d("eval truth.tum truth.tum --out o").status, 0);
  write("o/truth.tum", tum(10));
  const CliResult r = omni3d("eval o/truth.tum truth.tum --out o");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("holds the reference"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "o/truth.tum"));
}

}  // namespace
}  // namespace omni3d
