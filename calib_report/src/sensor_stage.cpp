// One sensor's part of the calibration report: its data from the calibration, then its tables,
// metrics and figures.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "omni3d/board/board_pose.h"
#include "omni3d/calib_report/calib_report.h"
#include "omni3d/io/error.h"
#include "omni3d/reports/figure_data.h"
#include "omni3d/reports/format.h"
#include "report_figures.h"

namespace omni3d::calib_report {
namespace {

using Camera = UnifiedCamera<double>;
using nlohmann::json;

const CalibrationView* find_view(const std::vector<CalibrationView>& views,
                                 const std::string& name) {
  const auto it = std::find_if(views.begin(), views.end(),
                               [&](const CalibrationView& v) { return v.name == name; });
  return it == views.end() ? nullptr : &*it;
}

// A number, or null when it is not finite (JSON has no NaN).
json number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

// A left-out view's residuals under a pose from its own corners, or nullopt when it has none.
std::optional<ViewResiduals> left_out_residuals(const RejectedView& rejected,
                                                const CalibrationView* view, const Camera& camera,
                                                const BoardSpec& board) {
  if (!view || static_cast<int>(view->corners_px.size()) != board.corner_count()) return {};
  const std::vector<Eigen::Vector3d> points = board.points();
  try {
    const Rigid3d pose = estimate_board_pose(camera, view->corners_px, points);
    ViewResiduals r = view_residuals(view->name, camera, pose, view->corners_px, points);
    r.used = false;
    r.reason = rejected.reason;
    return r;
  } catch (const EstimationError&) {
    return {};
  }
}

}  // namespace

SensorData sensor_data(const std::string& name, const CalibrationReport& report,
                       const std::vector<CalibrationView>& views, const BoardSpec& board, int width,
                       int height, const Disc& disc) {
  SensorData data;
  data.name = name;
  data.camera = report.camera;
  data.held = report.fixed;
  data.std_dev = report.std_dev;
  data.correlation = report.correlation;
  data.width = width;
  data.height = height;
  data.disc = disc;
  const std::vector<Eigen::Vector3d> points = board.points();
  for (const ViewResult& used : report.views) {
    const CalibrationView* view = find_view(views, used.name);
    if (!view) throw std::logic_error("calibration report: no corners of view " + used.name);
    data.views.push_back(
        view_residuals(used.name, report.camera, used.sensor_from_board, view->corners_px, points));
  }
  for (const RejectedView& rejected : report.rejected) {
    auto r = left_out_residuals(rejected, find_view(views, rejected.name), report.camera, board);
    if (r) {
      data.views.push_back(std::move(*r));
    } else {
      data.rejected_without_residuals.push_back(rejected);
    }
  }
  flag_high_views(&data.views);
  data.notes = report.correlation_warnings;
  if (!report.covariance_ok)
    data.notes.push_back("no standard deviations: " + report.covariance_message);
  if (!report.termination.empty()) data.notes.push_back("Ceres: " + report.termination);
  return data;
}

namespace {

json parameter_table(const SensorData& s, json* metrics) {
  json rows = json::array();
  for (int i = 0; i < Camera::N; ++i) {
    const double value = s.camera.params()[i];
    rows.push_back({Camera::names()[i], value, s.held[i] ? json("held") : number(s.std_dev[i]),
                    s.held[i] ? "held at its start" : "estimated"});
    (*metrics)["parameters"][Camera::names()[i]] = {
        {"value", value}, {"std", s.held[i] ? json(nullptr) : number(s.std_dev[i])}};
  }
  std::string note =
      "std: one standard deviation (covariance of the estimated intrinsics, the "
      "board poses eliminated, scaled by the residual variance).";
  for (const std::string& n : s.notes) note += " " + n + ".";
  return {{"title", "Parameters and their standard deviations"},
          {"columns", {"parameter", "value", "std", ""}},
          {"rows", rows},
          {"note", note}};
}

json correlation_tables(const SensorData& s) {
  json strongest = json::array();
  for (const Correlation& c : strongest_correlations(s.correlation, 6)) {
    strongest.push_back({c.a + " - " + c.b, c.value});
  }
  json columns = json::array({""}), rows = json::array();
  std::vector<int> free;
  for (int i = 0; i < Camera::N; ++i) {
    if (!s.held[i] && std::isfinite(s.correlation(i, i))) free.push_back(i);
  }
  for (int i : free) columns.push_back(Camera::names()[i]);
  for (int i : free) {
    json row = json::array({Camera::names()[i]});
    for (int j : free) row.push_back(number(s.correlation(i, j)));
    rows.push_back(row);
  }
  json tables = json::array();
  tables.push_back({{"title", "Strongest correlations"},
                    {"columns", {"parameters", "correlation"}},
                    {"rows", strongest},
                    {"note",
                     "Parameters correlated near +-1 are hardly told apart by the views: "
                     "more views, at other distances and tilts, separate them."}});
  if (!free.empty()) {
    tables.push_back({{"title", "Correlations of the estimated parameters"},
                      {"columns", columns},
                      {"rows", rows}});
  }
  return tables;
}

std::string view_status(const ViewResiduals& v) {
  if (!v.used) return "left out";
  return v.high ? "used, rms above " + reports::format_number(kHighViewRmsFactor) + " x median"
                : "used";
}

json view_table(const SensorData& s) {
  json rows = json::array();
  for (size_t k = 0; k < s.views.size(); ++k) {
    const ViewResiduals& v = s.views[k];
    rows.push_back({static_cast<int>(k + 1), v.name, view_status(v), number(v.rms_px),
                    static_cast<int>(v.residual_px.size()), v.reason});
  }
  for (const RejectedView& r : s.rejected_without_residuals) {
    rows.push_back({nullptr, r.name, "left out", nullptr, nullptr, r.reason});
  }
  return {{"title", "Images used and left out"},
          {"columns", {"view", "image", "status", "rms (px)", "corners", "reason"}},
          {"rows", rows},
          {"note",
           "rms: of the corners' reprojection residuals under the calibrated model and "
           "the view's pose (a left-out view: a pose from its own corners)." +
               std::string(s.views.size() > kMaxViewFigures
                               ? " Figures below: the " + std::to_string(kMaxViewFigures) +
                                     " views with the largest rms."
                               : "")}};
}

}  // namespace

json sensor_stage(const SensorData& s, const std::filesystem::path& stage_dir) {
  std::filesystem::create_directories(stage_dir);
  std::vector<double> lengths;
  int used = 0;
  double worst = 0.0;
  for (const ViewResiduals& v : s.views) {
    if (!v.used) continue;
    ++used;
    worst = std::max(worst, v.rms_px);
    for (const Eigen::Vector2d& r : v.residual_px) {
      if (r.allFinite()) lengths.push_back(r.norm());
    }
  }
  double sum = 0.0;
  for (double l : lengths) sum += l * l;
  const Coverage coverage = board_coverage(s.views, s.width, s.height, s.disc);
  json metrics = {{"rms_px", number(std::sqrt(sum / std::max<size_t>(1, lengths.size())))},
                  {"views_used", used},
                  {"views_left_out",
                   static_cast<int>(s.views.size() - used + s.rejected_without_residuals.size())},
                  {"worst_view_rms_px", worst},
                  {"coverage_percent", coverage.percent}};
  json tables = json::array({parameter_table(s, &metrics)});
  for (const json& t : correlation_tables(s)) tables.push_back(t);
  tables.push_back(view_table(s));
  tables.push_back(coverage_table(coverage, s.disc));
  return {{"type", "calibration report"},
          {"metrics", metrics},
          {"tables", tables},
          {"figures", sensor_figures(s, lengths, coverage, stage_dir)}};
}

}  // namespace omni3d::calib_report
