// The rig's part of the calibration report: the relative pose and baseline with their standard
// deviations, the pairs used and left out, and the epipolar curves of a pair.
#include <Eigen/Geometry>
#include <cmath>

#include "omni3d/calib_report/calib_report.h"
#include "omni3d/geometry/epipolar_curve.h"
#include "omni3d/reports/figure_data.h"
#include "omni3d/reports/format.h"
#include "report_figures.h"

namespace omni3d::calib_report {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

// The high corners of view v in the order of its board points (the half turn resolved).
std::vector<Eigen::Vector2d> high_corners(const RigData& rig, size_t v) {
  std::vector<Eigen::Vector2d> corners = rig.views[v].corners_high;
  if (v < rig.report.high_order_reversed.size() && rig.report.high_order_reversed[v]) {
    std::reverse(corners.begin(), corners.end());
  }
  return corners;
}

std::string image_of(const std::vector<std::string>& images, size_t v, const StereoView& view) {
  return v < images.size() && !images[v].empty() ? images[v] : view.name;
}

json pose_table(const StereoCalibrationReport& r, json* metrics) {
  const Eigen::Vector3d t = r.rig.high_from_low.translation;
  const Eigen::AngleAxisd aa(r.rig.high_from_low.rotation);
  const Eigen::Vector3d rotation_deg = aa.axis() * aa.angle() * 180.0 / M_PI;
  json rows = json::array();
  const char* axes = "xyz";
  for (int i = 0; i < 3; ++i) {
    rows.push_back(
        {std::string("t") + axes[i] + " (mm)", t[i] * 1e3, number(r.translation_std_m[i] * 1e3)});
  }
  for (int i = 0; i < 3; ++i) {
    rows.push_back({std::string("rotation ") + axes[i] + " (deg)", rotation_deg[i],
                    number(r.rotation_std_rad[i] * 180.0 / M_PI)});
  }
  rows.push_back({"baseline |t| (mm)", r.rig.baseline_m() * 1e3, number(r.baseline_std_m * 1e3)});
  (*metrics)["baseline_m"] = r.rig.baseline_m();
  (*metrics)["baseline_std_m"] = number(r.baseline_std_m);
  (*metrics)["translation_std_m"] = {number(r.translation_std_m[0]), number(r.translation_std_m[1]),
                                     number(r.translation_std_m[2])};
  std::string note =
      "high_from_low: a point x in the low sensor's frame is R x + t in the high "
      "one's; rotation as a rotation vector. std: one standard deviation";
  note += r.covariance_ok ? "." : " (not available: " + r.covariance_message + ").";
  if (!r.order_note.empty()) note += " Board order: " + r.order_note + ".";
  return {{"title", "Relative pose of the two sensors"},
          {"columns", {"", "value", "std"}},
          {"rows", rows},
          {"note", note}};
}

json pair_table(const RigData& rig) {
  const std::vector<Eigen::Vector3d>& points = rig.views.front().board_points;
  json rows = json::array();
  for (size_t v = 0; v < rig.views.size(); ++v) {
    const StereoView& view = rig.views[v];
    const Rigid3d& low_pose = rig.report.low_from_board[v];
    const double low =
        view_residuals("", rig.report.rig.low, low_pose, view.corners_low, view.board_points)
            .rms_px;
    const double high =
        view_residuals("", rig.report.rig.high, rig.report.rig.high_from_low * low_pose,
                       high_corners(rig, v), view.board_points)
            .rms_px;
    rows.push_back({static_cast<int>(v + 1), image_of(rig.low_images, v, view),
                    image_of(rig.high_images, v, view), number(low), number(high)});
  }
  return {{"title", "Pairs used and left out"},
          {"columns", {"pair", "low image", "high image", "rms low (px)", "rms high (px)"}},
          {"rows", rows},
          {"note", std::to_string(points.size()) +
                       " corners per image; rms under the joint "
                       "solution (both cameras, each board's pose and high_from_low)."}};
}

// A panel of one image of the pair (or its frame) with overlays.
json pair_panel(const std::string& file, const RigData& rig, const json& overlays,
                const fs::path& stage_dir) {
  json panel = {{"kind", "image"}, {"overlays", overlays}};
  if (const std::string image = background_image(file, stage_dir); !image.empty()) {
    panel["image"] = image;
  } else {
    panel["image_size"] = {rig.width, rig.height};
  }
  return panel;
}

json epipolar_figure(const RigData& rig, const fs::path& stage_dir) {
  const StereoView& view = rig.views.front();
  const std::vector<Eigen::Vector2d> high = high_corners(rig, 0);
  const size_t n = view.corners_low.size();
  std::vector<Eigen::Vector2d> chosen_low, chosen_high;
  json curves = json::array();
  for (size_t k : {size_t{0}, n / 4, n / 2, 3 * n / 4, n - 1}) {
    chosen_low.push_back(view.corners_low[k]);
    chosen_high.push_back(high[k]);
    for (const Polyline& curve :
         epipolar_curve(rig.report.rig.low, rig.report.rig.high, rig.report.rig.high_from_low,
                        view.corners_low[k])) {
      curves.push_back(reports::points_json(curve));
    }
  }
  const json low_panel = pair_panel(image_of(rig.low_images, 0, view), rig,
                                    {{{"label", "corners"},
                                      {"points", reports::points_json(chosen_low)},
                                      {"marker", "x"},
                                      {"color", "#ff0000"}}},
                                    stage_dir);
  json high_overlays = {{{"label", "the same corners"},
                         {"points", reports::points_json(chosen_high)},
                         {"marker", "x"},
                         {"color", "#ff0000"}}};
  if (!curves.empty())
    high_overlays.push_back(
        {{"label", "their epipolar curves"}, {"polylines", curves}, {"color", "#2ca02c"}});
  const json high_panel =
      pair_panel(image_of(rig.high_images, 0, view), rig, high_overlays, stage_dir);
  return reports::figure(stage_dir, "epipolar", "Epipolar curves of the first pair",
                         "Five corners of the board in the low image (left) and their epipolar "
                         "curves under the calibrated rig in the high image (right): each curve "
                         "passes through the same corner when the rig is right.",
                         json::array({low_panel, high_panel}));
}

}  // namespace

SensorData rig_sensor_data(const RigData& rig, bool high, const Disc& disc) {
  const StereoCalibrationReport& r = rig.report;
  SensorData data;
  data.name = high ? "high" : "low";
  data.camera = high ? r.rig.high : r.rig.low;
  data.held = high ? r.high_fixed : r.low_fixed;
  data.std_dev = high ? r.high_intrinsics_std : r.low_intrinsics_std;
  data.width = rig.width;
  data.height = rig.height;
  data.disc = disc;
  for (size_t v = 0; v < rig.views.size(); ++v) {
    const StereoView& view = rig.views[v];
    const Rigid3d pose = high ? r.rig.high_from_low * r.low_from_board[v] : r.low_from_board[v];
    data.views.push_back(
        view_residuals(image_of(high ? rig.high_images : rig.low_images, v, view), data.camera,
                       pose, high ? high_corners(rig, v) : view.corners_low, view.board_points));
  }
  flag_high_views(&data.views);
  return data;
}

json rig_stage(const RigData& rig, const fs::path& stage_dir) {
  fs::create_directories(stage_dir);
  const StereoCalibrationReport& r = rig.report;
  json metrics = {{"rms_px", r.rms_px},
                  {"rms_px_low", r.rms_px_low},
                  {"rms_px_high", r.rms_px_high},
                  {"pairs_used", static_cast<int>(rig.views.size())},
                  {"pairs_left_out", static_cast<int>(rig.skipped.size())}};
  json tables = json::array({pose_table(r, &metrics), pair_table(rig)});
  if (!rig.skipped.empty()) {
    json rows = json::array();
    for (const std::string& why : rig.skipped) rows.push_back({why});
    tables.push_back({{"title", "Images left out (the pair is not used)"},
                      {"columns", {"image: reason"}},
                      {"rows", rows}});
  }
  return {{"type", "stereo calibration report"},
          {"metrics", metrics},
          {"tables", tables},
          {"figures", json::array({epipolar_figure(rig, stage_dir)})}};
}

}  // namespace omni3d::calib_report
