// Table 3's and Table 4's figures from known inputs: a pair whose corners are off by a known
// amount gives exactly that residual (and a pair whose high corners the calibration reversed is
// compared reversed); the rail's points are the measured and true displacements given.
#include "pair_figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "omni3d/io/atomic_file.h"

namespace omni3d::stages {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

class PairFigures : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("omni3d_pair_figures_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  json panels(const json& figure) const {
    return json::parse(read_text_file(dir_ / figure["data"].get<std::string>()))["panels"];
  }
  fs::path dir_;
};

// Two pairs of a 3-corner board 2 m in front of both sensors; the observed low corners of the
// second pair are 0.5 px right of the exact ones, its high corners listed in reverse order.
TEST_F(PairFigures, ResidualsAreReprojectedMinusObservedInBothImages) {
  StereoCalibrationReport r;
  r.rig.low = r.rig.high = UnifiedCamera<double>::ideal(0.9, 300, -300, 256, 256);
  r.rig.high_from_low = Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, -0.1));
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}};
  std::vector<StereoView> views;
  for (int v = 0; v < 2; ++v) {
    const Rigid3d low_from_board(Eigen::Quaterniond::Identity(),
                                 Eigen::Vector3d(2.0, 0.3 * v, 0.2));
    r.low_from_board.push_back(low_from_board);
    StereoView view{"pair" + std::to_string(v), points, {}, {}};
    for (const Eigen::Vector3d& p : points) {
      Eigen::Vector2d low, high;
      ASSERT_TRUE(r.rig.low.project(low_from_board * p, &low));
      ASSERT_TRUE(r.rig.high.project(r.rig.high_from_low * (low_from_board * p), &high));
      view.corners_low.push_back(low + Eigen::Vector2d(v == 1 ? 0.5 : 0.0, 0.0));
      view.corners_high.push_back(high);
    }
    if (v == 1) std::reverse(view.corners_high.begin(), view.corners_high.end());
    views.push_back(view);
  }
  r.high_order_reversed = {false, true};
  const json figure = stereo_residuals_figure(dir_, r, views, {512, 512});
  EXPECT_EQ(figure["name"], "pair_residuals");
  const json p = panels(figure);
  ASSERT_EQ(p.size(), 3u);
  ASSERT_EQ(p[0]["dx"].size(), 6u);  // low: 3 corners of 2 pairs
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(p[0]["dx"][k].get<double>(), k < 3 ? 0.0 : -0.5, 1e-9) << k;
    EXPECT_NEAR(p[0]["dy"][k].get<double>(), 0.0, 1e-9) << k;
    EXPECT_NEAR(p[1]["dx"][k].get<double>(), 0.0, 1e-9) << k;  // high: reversed back
  }
  EXPECT_EQ(p[0]["image_size"], json::array({512, 512}));
  const json& rms = p[2]["series"];
  EXPECT_NEAR(rms[0]["values"][1].get<double>(), 0.5, 1e-9);  // low rms of pair 1
  EXPECT_NEAR(rms[1]["values"][1].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(p[2]["labels"], json::array({"pair0", "pair1"}));
}

TEST_F(PairFigures, RailPointsAreTheMeasuredAndTrueDisplacements) {
  const std::vector<RailStep> steps = {{"100 mm", 100, 101, 99.5, 0.1},
                                       {"200 mm", 200, 198, 203, 0.2}};
  const json p = panels(rail_displacement_figure(dir_, steps));
  ASSERT_EQ(p.size(), 3u);
  const json& omni3d = p[0]["series"][1];
  EXPECT_EQ(omni3d["x"], json::array({100.0, 200.0}));
  EXPECT_EQ(omni3d["y"], json::array({101.0, 198.0}));
  EXPECT_EQ(p[0]["series"][2]["y"], json::array({99.5, 203.0}));          // the paper's
  EXPECT_NEAR(p[1]["series"][0]["values"][0].get<double>(), 1.0, 1e-12);  // |101 - 100| / 100
  EXPECT_NEAR(p[1]["series"][1]["values"][1].get<double>(), 1.5, 1e-12);  // |203 - 200| / 200
  EXPECT_EQ(p[2]["series"][0]["values"], json::array({0.1, 0.2}));
  // A step the paper does not have: no paper bars (they would be a made-up 0).
  const json q = panels(rail_displacement_figure(dir_, {{"150 mm", 150, 150.5, NAN, 0.1}}));
  EXPECT_EQ(q[0]["series"].size(), 2u);
  EXPECT_EQ(q[1]["series"].size(), 1u);
}

}  // namespace
}  // namespace omni3d::stages
