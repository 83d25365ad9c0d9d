// The calibration report's data (calib_report.h) from synthetic truth: the residuals and their
// rms against the calibration's own, a view with shifted corners shown as an outlier, the
// histogram, the correlations, the coverage of the disc, and the report folder (escaped).
#include "omni3d/calib_report/calib_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "omni3d/io/output_path.h"
#include "synthetic.h"

namespace omni3d::calib_report {
namespace {

namespace fs = std::filesystem;
using Camera = UnifiedCamera<double>;
const BoardSpec kBoard{8, 6, 0.04};

std::vector<CalibrationView> make_views(const Camera& camera, int count, unsigned seed,
                                        double noise_px) {
  std::mt19937 rng(seed);
  std::vector<CalibrationView> views;
  while (static_cast<int>(views.size()) < count) {
    const Rigid3d pose = testing::random_board_pose(rng, kBoard);
    CalibrationView view{"view" + std::to_string(views.size()), {}};
    if (!testing::project_board(camera, pose, kBoard, &view.corners_px)) continue;
    testing::add_pixel_noise(rng, noise_px, &view.corners_px);
    views.push_back(view);
  }
  return views;
}

CalibrationOptions options() {
  CalibrationOptions o;
  o.init.principal_point = Eigen::Vector2d(511.5, 511.5);
  return o;
}

const Disc kDisc{{512, 510}, 480, "test disc"};

// Moves every other corner of a view by 4 px, alternately left and right.
void shift_corners(CalibrationView* view) {
  for (size_t k = 0; k < view->corners_px.size(); k += 2) {
    view->corners_px[k].x() += (k % 4 == 0) ? 4.0 : -4.0;
  }
}

TEST(CalibReport, PerViewRmsIsTheRmsOfTheResidualsAndTheCalibrationsOwn) {
  const std::vector<CalibrationView> views =
      make_views(testing::distorted_test_camera(), 10, 5, 0.3);
  const CalibrationReport report = calibrate(views, kBoard, options());
  const SensorData data = sensor_data("calibration", report, views, kBoard, 1024, 1024, kDisc);
  ASSERT_EQ(data.views.size(), report.views.size());
  double all = 0.0;
  int corners = 0;
  for (size_t v = 0; v < data.views.size(); ++v) {
    const ViewResiduals& r = data.views[v];
    ASSERT_EQ(r.residual_px.size(), kBoard.points().size());
    double sum = 0.0;
    for (const Eigen::Vector2d& e : r.residual_px) sum += e.squaredNorm();
    all += sum;
    corners += static_cast<int>(r.residual_px.size());
    EXPECT_NEAR(r.rms_px, std::sqrt(sum / r.residual_px.size()), 1e-12);
    EXPECT_NEAR(r.rms_px, report.views[v].rms_px, 1e-9) << r.name;
    EXPECT_TRUE(r.used);
    EXPECT_FALSE(r.high);
  }
  EXPECT_NEAR(std::sqrt(all / corners), report.rms_px, 1e-9);
  // 0.3 px noise per axis: the rms of a 2-D residual is about 0.3 sqrt(2) (less the fit's share).
  EXPECT_GT(report.rms_px, 0.3);
  EXPECT_LT(report.rms_px, 0.45);
}

TEST(CalibReport, AViewWithShiftedCornersIsLeftOutAndShownWithItsResiduals) {
  std::vector<CalibrationView> views = make_views(testing::distorted_test_camera(), 10, 7, 0.2);
  shift_corners(&views[3]);
  const CalibrationReport report = calibrate(views, kBoard, options());
  const SensorData data = sensor_data("calibration", report, views, kBoard, 1024, 1024, kDisc);
  ASSERT_EQ(data.views.size(), 10u);  // nine used, then the one left out with its residuals
  const ViewResiduals& shifted = data.views.back();
  EXPECT_EQ(shifted.name, "view3");
  EXPECT_FALSE(shifted.used);
  EXPECT_EQ(shifted.reason.rfind("outlier", 0), 0u) << shifted.reason;
  for (size_t v = 0; v + 1 < data.views.size(); ++v) {
    EXPECT_TRUE(data.views[v].used);
    EXPECT_GT(shifted.rms_px, 5 * data.views[v].rms_px);
  }
  // 4 px on half the corners: an rms of about 4 / sqrt(2) px, not absorbed by the view's pose.
  EXPECT_GT(shifted.rms_px, 2.0);
}

TEST(CalibReport, AShiftedViewKeptByTheCalibrationIsFlaggedAboveTheMedian) {
  std::vector<CalibrationView> views = make_views(testing::distorted_test_camera(), 10, 7, 0.2);
  shift_corners(&views[3]);
  CalibrationOptions keep_all = options();
  keep_all.outlier_factor = 0;  // no rejection: the report alone must show it
  const CalibrationReport report = calibrate(views, kBoard, keep_all);
  const SensorData data = sensor_data("calibration", report, views, kBoard, 1024, 1024, kDisc);
  ASSERT_EQ(data.views.size(), 10u);
  for (const ViewResiduals& v : data.views) {
    EXPECT_TRUE(v.used);
    EXPECT_EQ(v.high, v.name == "view3") << v.name << " rms " << v.rms_px;
  }
}

TEST(CalibReport, HistogramCountsEveryValueOnceInEqualBins) {
  const Histogram h = histogram({0.0, 0.26, 0.5, 0.74, 1.0, 1.0}, 4);
  ASSERT_EQ(h.edges.size(), 5u);
  EXPECT_DOUBLE_EQ(h.edges[1], 0.25);
  EXPECT_DOUBLE_EQ(h.edges[4], 1.0);
  EXPECT_EQ(h.counts, (std::vector<int>{1, 1, 2, 2}));  // the largest falls in the last bin
}

TEST(CalibReport, StrongestCorrelationsBySizeLeavingOutHeldParameters) {
  Eigen::Matrix<double, 11, 11> c = Eigen::Matrix<double, 11, 11>::Constant(NAN);
  for (int i : {Camera::kXi, Camera::kGammaU, Camera::kK1}) c(i, i) = 1.0;
  c(Camera::kXi, Camera::kGammaU) = c(Camera::kGammaU, Camera::kXi) = 0.5;
  c(Camera::kXi, Camera::kK1) = c(Camera::kK1, Camera::kXi) = -0.97;
  c(Camera::kGammaU, Camera::kK1) = c(Camera::kK1, Camera::kGammaU) = 0.1;
  const std::vector<Correlation> top = strongest_correlations(c, 2);
  ASSERT_EQ(top.size(), 2u);
  EXPECT_EQ(top[0].a, "xi");
  EXPECT_EQ(top[0].b, "k1");
  EXPECT_DOUBLE_EQ(top[0].value, -0.97);
  EXPECT_EQ(top[1].b, "gamma_u");
  EXPECT_EQ(strongest_correlations(c, 10).size(), 3u);
}

TEST(CalibReport, CoverageSaysWhereTheBoardNeverWas) {
  // Corners over the left half of a 400 x 400 image's disc only.
  ViewResiduals left;
  for (double u = 5; u < 200; u += 10) {
    for (double v = 5; v < 400; v += 10) left.detected_px.emplace_back(u, v);
  }
  const Coverage c = board_coverage({left}, 400, 400, {{200, 200}, 200, "disc"}, 8);
  EXPECT_EQ(c.cells_to_cover, 52);  // cells whose centre is within 200 px of the centre
  EXPECT_NEAR(c.percent, 50.0, 1e-9);
  EXPECT_EQ(c.uncovered.size(), 26u);
  for (const auto& [low, high] : c.uncovered) EXPECT_GE(low.x(), 200.0);
  EXPECT_NE(c.where.find("near the rim at the right"), std::string::npos) << c.where;
  EXPECT_EQ(c.where.find("left"), std::string::npos) << c.where;
}

TEST(CalibReport, ManyViewsGetFiguresForTheLargestRmsOnly) {
  std::vector<ViewResiduals> views(kMaxViewFigures + 5);
  for (size_t k = 0; k < views.size(); ++k) views[k].rms_px = 1.0 + (k % 7);
  views[3].rms_px = 100.0;
  const std::vector<size_t> chosen = views_with_figures(views);
  ASSERT_EQ(chosen.size(), kMaxViewFigures);
  EXPECT_TRUE(std::is_sorted(chosen.begin(), chosen.end()));
  EXPECT_EQ(std::count(chosen.begin(), chosen.end(), 3u), 1);
  double smallest_chosen = 1e9, largest_left = 0.0;
  for (size_t k = 0; k < views.size(); ++k) {
    if (std::count(chosen.begin(), chosen.end(), k) > 0) {
      smallest_chosen = std::min(smallest_chosen, views[k].rms_px);
    } else {
      largest_left = std::max(largest_left, views[k].rms_px);
    }
  }
  EXPECT_GE(smallest_chosen, largest_left);
  EXPECT_EQ(views_with_figures(std::vector<ViewResiduals>(3)).size(), 3u);
}

class CalibReportFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("omni3d_calib_report_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(CalibReportFolder, TheReportHoldsEveryFigureAndEscapesTheNames) {
  std::vector<CalibrationView> views = make_views(testing::distorted_test_camera(), 6, 9, 0.2);
  views[0].name = "<script>alert(1)</script>.png";
  CalibrationReport report = calibrate(views, kBoard, options());
  report.rejected.push_back({"empty & dark.png", "no board found"});
  const fs::path out = dir_ / "report";
  write_calibration_report(out, [&](const fs::path& staging) {
    const SensorData data = sensor_data("calibration", report, views, kBoard, 1024, 1024, kDisc);
    return report_metrics("Calibration report", "test", "calib.yaml",
                          {{"calibration", sensor_stage(data, staging / "calibration")}});
  });
  EXPECT_TRUE(is_omni3d_output_folder(out));
  const std::string html = read(out / "report.html");
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;.png"), std::string::npos);
  EXPECT_NE(html.find("empty &amp; dark.png"), std::string::npos);
  EXPECT_NE(html.find("no board found"), std::string::npos);
  EXPECT_NE(html.find("Strongest correlations"), std::string::npos);
  // The histogram, the rms per view, the coverage and one figure per view, each drawn.
  for (const char* name : {"residual_histogram", "view_rms", "coverage", "view_001", "view_006"}) {
    EXPECT_TRUE(fs::is_regular_file(out / "calibration" / (std::string(name) + ".png"))) << name;
    EXPECT_NE(html.find(std::string("calibration/") + name + ".png"), std::string::npos) << name;
  }
  EXPECT_TRUE(fs::is_regular_file(out / "metrics.json"));
  EXPECT_TRUE(fs::is_regular_file(out / "report.md"));
}

}  // namespace
}  // namespace omni3d::calib_report
