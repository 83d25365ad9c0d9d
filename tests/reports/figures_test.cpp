// The report's figures: linked from both formats, drawn by matplotlib from the run's own data,
// the same bytes every time, and never drawn empty.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "omni3d/reports/figures.h"
#include "omni3d/reports/report.h"

namespace omni3d::reports {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

json metrics_with(const json& figures) {
  return {
      {"scenario", "demo"},
      {"stage_order", {"s"}},
      {"software", {{"omni3d", "0.1"}, {"Eigen", "3.4.0"}}},
      {"stages",
       {{"s",
         {{"type", "echo"},
          {"metrics", {{"a", 1}}},
          {"params", {{"scene", "scenes/room.yaml"}, {"sensor", {{"mirror", {{"a", "0.0281"}}}}}}},
          {"tables",
           {{{"title", "T"},
             {"columns", {"distance (m)", "error (%)", "label"}},
             {"rows", {{1, 0.5, "x"}, {5, 2.5, "y"}, {10, 7.0, "z"}}}}}},
          {"figures", figures}}}}}};
}

const json kEveryKind = {
    {{"name", "first"},
     {"title", "Series"},
     {"caption", "two lines"},
     {"panels",
      {{{"kind", "xy"},
        {"series",
         {{{"label", "a"}, {"x", {0, 1, 2}}, {"y", {0, 1, 4}}},
          {{"label", "b"}, {"x", {0, 1, 2}}, {"y", {1, 1, 1}}, {"style", "points"}}}},
        {"equal", true}},
       {{"kind", "bars"},
        {"labels", {"p", "q"}},
        {"series", {{{"label", "e"}, {"values", {1, 2}}}}}}}}},
    {{"name", "second"},
     {"panels",
      {{{"kind", "image"},
        {"image", "first.png"},
        {"overlays",
         {{{"label", "pts"}, {"points", {{10, 20}, {30, 40}}}},
          {{"label", "curve"}, {"polylines", {{{0, 0}, {50, 50}, {90, 20}}}}}}},
        {"circle", {100, 100, 50}}},
       {{"kind", "quiver"},
        {"x", {10, 20}},
        {"y", {10, 30}},
        {"dx", {0.01, -0.02}},
        {"dy", {0.0, 0.01}},
        {"scale", 500},
        {"image_size", {40, 40}}},
       {{"kind", "table"}, {"table", 0}, {"x", 0}, {"y", {1}}, {"logx", true}}}}}};

class FiguresTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("omni3d_figures_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "s");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void draw(const json& metrics) {
    std::ofstream(dir_ / "metrics.json") << metrics.dump(2);
    draw_figures(dir_, metrics);
  }
  std::string bytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(FiguresTest, EveryPanelKindIsDrawnWithTheSameBytes) {
  const json metrics = metrics_with(kEveryKind);
  ASSERT_TRUE(has_figures(metrics));
  draw(metrics);
  const std::string first = bytes(dir_ / "s/first.png"), second = bytes(dir_ / "s/second.png");
  EXPECT_EQ(first.substr(1, 3), "PNG");
  EXPECT_GT(second.size(), 10000u);
  EXPECT_EQ(first.find("Software"), std::string::npos);  // no version or date in the metadata
  draw(metrics);
  EXPECT_EQ(bytes(dir_ / "s/first.png"), first);
  EXPECT_EQ(bytes(dir_ / "s/second.png"), second);
}

TEST_F(FiguresTest, AnEmptyPanelFails) {
  const json empty = {
      {{"name", "empty"},
       {"panels", {{{"kind", "xy"}, {"series", {{{"x", json::array()}, {"y", json::array()}}}}}}}}};
  EXPECT_THROW(draw(metrics_with(empty)), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir_ / "s/empty.png"));
}

TEST_F(FiguresTest, AMissingImageFails) {
  const json missing = {{{"name", "m"}, {"panels", {{{"kind", "image"}, {"image", "nope.png"}}}}}};
  EXPECT_THROW(draw(metrics_with(missing)), std::runtime_error);
}

// Issue 22: a label, title or sweep label holding "$" is drawn as text, not parsed as mathtext
// (which failed on "$\\frac{$" after every stage of the run had finished).
TEST_F(FiguresTest, DollarsInLabelsAreText) {
  const std::string tex = "$\\frac{$";
  json table = metrics_with(json::array());
  table["stages"]["s"]["tables"][0]["columns"] = {"variant", tex};
  table["stages"]["s"]["tables"][0]["rows"] =
      json::array({json::array({tex, 0.5}), json::array({"$x_{", 2.5})});  // not an object
  table["stages"]["s"]["figures"] = {
      {{"name", "tex"},
       {"title", tex},
       {"panels",
        {{{"kind", "table"}, {"table", 0}, {"x", 0}, {"y", {1}}, {"ylabel", tex}},
         {{"kind", "xy"},
          {"xlabel", tex},
          {"series", {{{"label", tex}, {"x", {0, 1}}, {"y", {1, 2}}}}}}}}}};
  draw(table);
  EXPECT_TRUE(fs::exists(dir_ / "s/tex.png"));
}

TEST(FigureReport, LinkedFromBothFormatsWithInputsAndSoftware) {
  const json metrics = metrics_with(kEveryKind);
  const std::string md = markdown_report(metrics);
  EXPECT_NE(md.find("![Series](s/first.png)\n\n*two lines*"), std::string::npos) << md;
  EXPECT_NE(md.find("![second](s/second.png)"), std::string::npos) << md;
  EXPECT_NE(md.find("Software: Eigen 3.4.0, omni3d 0.1."), std::string::npos) << md;
  EXPECT_NE(md.find("Inputs: scene = scenes/room.yaml; sensor.mirror.a = 0.0281."),
            std::string::npos)
      << md;
  const std::string html = html_report(metrics);
  EXPECT_NE(html.find("<img src=\"s/first.png\" alt=\"Series\">"), std::string::npos) << html;
  const std::string combined = html_combined({metrics}, "All");
  EXPECT_NE(combined.find("<img src=\"demo/s/first.png\""), std::string::npos);
  EXPECT_NE(markdown_combined({metrics}, "All").find("](demo/s/second.png)"), std::string::npos);
  EXPECT_FALSE(has_figures(metrics_with(json::array())));
}

}  // namespace
}  // namespace omni3d::reports
