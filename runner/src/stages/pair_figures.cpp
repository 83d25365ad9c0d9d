#include "pair_figures.h"

#include <algorithm>
#include <cmath>

#include "figure_data.h"
#include "omni3d/reports/format.h"

namespace omni3d::stages {
namespace {

using nlohmann::json;

// Residual arrows of one sensor's corners, and each view's rms.
struct Residuals {
  json x = json::array(), y = json::array(), dx = json::array(), dy = json::array();
  std::vector<double> view_rms;
  double largest = 0;

  void add_view(const UnifiedCamera<double>& camera, const Rigid3d& sensor_from_board,
                const std::vector<Eigen::Vector3d>& points,
                const std::vector<Eigen::Vector2d>& seen) {
    double sum2 = 0;
    int n = 0;
    for (size_t k = 0; k < points.size() && k < seen.size(); ++k) {
      Eigen::Vector2d px;
      if (!camera.project(sensor_from_board * points[k], &px)) continue;
      const Eigen::Vector2d r = px - seen[k];
      x.push_back(seen[k].x()), y.push_back(seen[k].y());
      dx.push_back(r.x()), dy.push_back(r.y());
      largest = std::max(largest, r.norm());
      sum2 += r.squaredNorm();
      ++n;
    }
    view_rms.push_back(n ? std::sqrt(sum2 / n) : 0.0);
  }

  json panel(const std::string& title, const Eigen::Vector2i& size, double scale) const {
    return {{"kind", "quiver"},
            {"x", x},
            {"y", y},
            {"dx", dx},
            {"dy", dy},
            {"scale", scale},
            {"image_size", {size.x(), size.y()}},
            {"xlabel", "u (px)"},
            {"ylabel", "v (px)"},
            {"title", title}};
  }
};

}  // namespace

json stereo_residuals_figure(const std::filesystem::path& out_dir,
                             const StereoCalibrationReport& report,
                             const std::vector<StereoView>& views,
                             const Eigen::Vector2i& image_size) {
  Residuals low, high;
  json labels = json::array();
  for (size_t v = 0; v < views.size() && v < report.low_from_board.size(); ++v) {
    const StereoView& view = views[v];
    std::vector<Eigen::Vector2d> high_seen = view.corners_high;
    if (v < report.high_order_reversed.size() && report.high_order_reversed[v]) {
      std::reverse(high_seen.begin(), high_seen.end());
    }
    const Rigid3d& low_from_board = report.low_from_board[v];
    low.add_view(report.rig.low, low_from_board, view.board_points, view.corners_low);
    high.add_view(report.rig.high, report.rig.high_from_low * low_from_board, view.board_points,
                  high_seen);
    labels.push_back(view.name);
  }
  const double largest = std::max(low.largest, high.largest);
  const double scale = largest > 0 ? 0.04 * image_size.x() / largest : 1.0;
  const json rms = {{"kind", "bars"},
                    {"labels", labels},
                    {"series",
                     {{{"label", "low"}, {"values", low.view_rms}},
                      {{"label", "high"}, {"values", high.view_rms}}}},
                    {"ylabel", "reprojection rms (px)"},
                    {"title", "rms per pair"}};
  return figure(out_dir, "pair_residuals", "Reprojection residuals of the board pairs",
                "Reprojected (calibrated rig and board poses) minus observed corner, every corner "
                "of the " +
                    std::to_string(views.size()) +
                    " pairs in the low and the high "
                    "image, arrows magnified " +
                    reports::format_number(scale) +
                    " times (colour: length in px); and each pair's rms in both images.",
                {low.panel("low sensor", image_size, scale),
                 high.panel("high sensor", image_size, scale), rms});
}

json rail_displacement_figure(const std::filesystem::path& out_dir,
                              const std::vector<RailStep>& steps) {
  std::vector<double> truth, ours, paper_true, paper, ours_error, paper_error, rms;
  json labels = json::array();
  for (const RailStep& s : steps) {
    truth.push_back(s.true_mm);
    ours.push_back(s.measured_mm);
    labels.push_back(s.label);
    rms.push_back(s.rms_px);
    ours_error.push_back(std::abs(s.measured_mm - s.true_mm) / s.true_mm * 100.0);
    if (!std::isfinite(s.paper_mm)) continue;
    paper_error.push_back(std::abs(s.paper_mm - s.true_mm) / s.true_mm * 100.0);
    paper_true.push_back(s.true_mm), paper.push_back(s.paper_mm);
  }
  json series = {
      {{"label", "true (measured = true)"}, {"x", truth}, {"y", truth}, {"color", "#888888"}},
      {{"label", "omni3d"},
       {"x", truth},
       {"y", ours},
       {"style", "points"},
       {"marker", "o"},
       {"color", "#d62728"}}};
  if (!paper.empty()) {
    series.push_back({{"label", "paper"},
                      {"x", paper_true},
                      {"y", paper},
                      {"style", "points"},
                      {"marker", "x"},
                      {"color", "#1f77b4"}});
  }
  const json measured = {{"kind", "xy"},
                         {"series", series},
                         {"xlabel", "true displacement (mm)"},
                         {"ylabel", "measured displacement (mm)"},
                         {"title", "measured against true"}};
  json error_series =
      json::array({{{"label", "omni3d"}, {"values", ours_error}, {"color", "#d62728"}}});
  if (paper.size() == steps.size()) {  // bars of the paper only where it has every step
    error_series.push_back({{"label", "paper"}, {"values", paper_error}, {"color", "#1f77b4"}});
  }
  const json errors = {{"kind", "bars"},
                       {"labels", labels},
                       {"series", error_series},
                       {"ylabel", "displacement error (%)"},
                       {"title", "error per position"}};
  const json residuals = {{"kind", "bars"},
                          {"labels", labels},
                          {"series", json::array({{{"label", "omni3d"}, {"values", rms}}})},
                          {"ylabel", "reprojection rms (px)"},
                          {"title", "residuals of each position's pairs"}};
  return figure(
      out_dir, "rail_displacements", "Displacements along the rail (Table 4)",
      "Each position's displacement from the first, measured by the stereo calibration "
      "of the two placements, against the true one (grey: equality), with the paper's "
      "measurements where its table has the step; and the error of each in % of the "
      "true displacement; the reprojection rms of the boards' pairs (first position, this one) "
      "after each calibration.",
      {measured, errors, residuals});
}

}  // namespace omni3d::stages
