#include "report_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "omni3d/reports/figure_data.h"
#include "omni3d/reports/format.h"

namespace omni3d::calib_report {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json circle_json(const Disc& disc) { return {disc.centre.x(), disc.centre.y(), disc.radius_px}; }

// The arrows of one view over its image (or the image's frame) and their scatter.
json view_figure(const ViewResiduals& v, size_t index, const SensorData& s,
                 const fs::path& stage_dir) {
  json x = json::array(), y = json::array(), dx = json::array(), dy = json::array();
  double largest = 0.0;
  for (size_t k = 0; k < v.residual_px.size(); ++k) {
    const Eigen::Vector2d& r = v.residual_px[k];
    if (!r.allFinite()) continue;
    x.push_back(v.detected_px[k].x()), y.push_back(v.detected_px[k].y());
    dx.push_back(r.x()), dy.push_back(r.y());
    largest = std::max(largest, r.norm());
  }
  const double scale = largest > 0 ? 0.04 * s.width / largest : 1.0;
  json arrows = {{"kind", "quiver"},
                 {"x", x},
                 {"y", y},
                 {"dx", dx},
                 {"dy", dy},
                 {"scale", scale},
                 {"circle", circle_json(s.disc)},
                 {"image_size", {s.width, s.height}},
                 {"xlabel", "u (px)"},
                 {"ylabel", "v (px)"}};
  if (const std::string image = background_image(v.name, stage_dir); !image.empty()) {
    arrows["image"] = image;
  }
  const json scatter = {
      {"kind", "xy"},
      {"series", {{{"label", "residual"}, {"x", dx}, {"y", dy}, {"style", "points"}}}},
      {"equal", true},
      {"xlabel", "du (px)"},
      {"ylabel", "dv (px)"}};
  char name[32];
  std::snprintf(name, sizeof(name), "view_%03zu", index + 1);
  return reports::figure(stage_dir, name,
                         "View " + std::to_string(index + 1) + ": " + v.name + ", rms " +
                             reports::format_number(v.rms_px) + " px" +
                             (v.used ? "" : " (left out: " + v.reason + ")"),
                         "Reprojected minus detected corner: arrows magnified " +
                             reports::format_number(scale) +
                             " times (colour: length in px), and the same residuals as points.",
                         json::array({arrows, scatter}));
}

json histogram_figure(const std::vector<double>& lengths, const fs::path& stage_dir) {
  const Histogram h = histogram(lengths, 20);
  json labels = json::array();
  for (size_t b = 0; b + 1 < h.edges.size(); ++b) {
    labels.push_back(reports::format_number(h.edges[b]) + "-" +
                     reports::format_number(h.edges[b + 1]));
  }
  const json panel = {{"kind", "bars"},
                      {"labels", labels},
                      {"series", {{{"label", "corners"}, {"values", h.counts}}}},
                      {"xlabel", "residual length (px)"},
                      {"ylabel", "corners"}};
  return reports::figure(
      stage_dir, "residual_histogram", "Residual lengths",
      std::to_string(lengths.size()) + " corners of the views used, in 20 equal bins.", panel);
}

json rms_figure(const SensorData& s, const fs::path& stage_dir) {
  json series = json::array();
  std::vector<double> used_rms;
  const char* kinds[] = {"used", "used, rms above 3 x median", "left out"};
  for (int kind = 0; kind < 3; ++kind) {
    json x = json::array(), y = json::array();
    for (size_t k = 0; k < s.views.size(); ++k) {
      const ViewResiduals& v = s.views[k];
      const int of = !v.used ? 2 : v.high ? 1 : 0;
      if (of != kind || !std::isfinite(v.rms_px)) continue;
      x.push_back(static_cast<int>(k + 1)), y.push_back(v.rms_px);
      if (v.used) used_rms.push_back(v.rms_px);
    }
    if (!x.empty()) {
      series.push_back({{"label", kinds[kind]},
                        {"x", x},
                        {"y", y},
                        {"style", "points"},
                        {"marker", kind == 2 ? "x" : "o"}});
    }
  }
  std::sort(used_rms.begin(), used_rms.end());
  const double median = used_rms.empty() ? 0.0 : used_rms[used_rms.size() / 2];
  series.push_back({{"label", "median of the used"},
                    {"x", {1, static_cast<int>(s.views.size())}},
                    {"y", {median, median}}});
  const json panel = {
      {"kind", "xy"}, {"series", series}, {"xlabel", "view"}, {"ylabel", "rms (px)"}};
  return reports::figure(stage_dir, "view_rms", "Reprojection rms per view",
                         "The views are numbered as in the table of images.", panel);
}

json coverage_figure(const SensorData& s, const Coverage& c, const fs::path& stage_dir) {
  std::vector<Eigen::Vector2d> corners;
  std::string image;
  for (const ViewResiduals& v : s.views) {
    if (!v.used) continue;
    corners.insert(corners.end(), v.detected_px.begin(), v.detected_px.end());
    if (image.empty()) image = background_image(v.name, stage_dir);
  }
  json boxes = json::array();
  for (const auto& [low, high] : c.uncovered) {
    boxes.push_back({{low.x(), low.y()},
                     {high.x(), low.y()},
                     {high.x(), high.y()},
                     {low.x(), high.y()},
                     {low.x(), low.y()}});
  }
  json overlays = json::array({{{"label", "corners of every view used"},
                                {"points", reports::points_json(corners)},
                                {"marker", "."}}});
  if (!boxes.empty()) {
    overlays.push_back(
        {{"label", "no corner: more views here"}, {"polylines", boxes}, {"color", "#d62728"}});
  }
  json panel = {{"kind", "image"}, {"overlays", overlays}, {"circle", circle_json(s.disc)}};
  if (!image.empty()) {
    panel["image"] = image;
  } else {
    panel["image_size"] = {s.width, s.height};
  }
  return reports::figure(stage_dir, "coverage", "The board's coverage of the image disc",
                         "Corners of every view used; the dashed circle is the disc (" +
                             s.disc.source + "), cut into " + std::to_string(c.cells) + " x " +
                             std::to_string(c.cells) +
                             " cells; red: the disc's cells that no board reached.",
                         panel);
}

}  // namespace

std::string background_image(const std::string& file, const fs::path& stage_dir) {
  std::string ext = fs::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  std::error_code ec;
  if ((ext != ".png" && ext != ".jpg" && ext != ".jpeg") || !fs::is_regular_file(file, ec)) {
    return "";
  }
  return reports::relative_to(file, stage_dir);
}

json sensor_figures(const SensorData& s, const std::vector<double>& lengths,
                    const Coverage& coverage, const fs::path& stage_dir) {
  json figures = json::array();
  if (!lengths.empty()) figures.push_back(histogram_figure(lengths, stage_dir));
  if (!s.views.empty()) figures.push_back(rms_figure(s, stage_dir));
  figures.push_back(coverage_figure(s, coverage, stage_dir));
  for (size_t k : views_with_figures(s.views)) {
    figures.push_back(view_figure(s.views[k], k, s, stage_dir));
  }
  return figures;
}

json coverage_table(const Coverage& c, const Disc& disc) {
  const int uncovered = static_cast<int>(c.uncovered.size());
  return {{"title", "Coverage of the image disc"},
          {"columns", {"", "value"}},
          {"rows",
           {{"disc (centre u, v; radius, px)", reports::format_number(disc.centre.x()) + ", " +
                                                   reports::format_number(disc.centre.y()) + "; " +
                                                   reports::format_number(disc.radius_px)},
            {"cells of the disc", c.cells_to_cover},
            {"cells with a corner (%)", c.percent},
            {"cells without one", uncovered}}},
          {"note", uncovered == 0 ? "Every cell of the disc has a corner of some view."
                                  : "More views are needed with the board " + c.where + "."}};
}

}  // namespace omni3d::calib_report
