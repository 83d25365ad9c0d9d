#pragma once
// The report's figures, drawn with matplotlib (reports/plots/figures.py) from a scenario's own
// outputs. A stage lists its figures in its result; the plot data lives in its folder (or inline):
//
//   "figures": [{"name": "residual_map",             // -> <stage folder>/residual_map.png
//                "title": "Calibration residuals",   // shown above the figure
//                "caption": "...",                   // under it in the report
//                "data": "fig_residual_map.json"}]   // {"panels": [...]}; or "panels": [...]
//
// figures.py documents the panel kinds (image with overlays, xy series, quiver, bars, a column
// plot of one of the stage's tables). The report links <stage>/<name>.png; draw_figures() makes
// them once metrics.json is written. Same metrics and data give the same PNG bytes.
#include <filesystem>

#include <nlohmann/json.hpp>

namespace omni3d::reports {

// True when some stage of the metrics lists a figure.
bool has_figures(const nlohmann::json& metrics);
// Runs the plotter on the scenario folder that holds metrics.json (nothing when no figure is
// listed); std::runtime_error naming the folder when it fails (its reason is on stderr).
void draw_figures(const std::filesystem::path& scenario_dir, const nlohmann::json& metrics);
// A report's folder from its data: dir/metrics.json, then, from what that file holds alone, the
// figures and report.md / report.html (report.h). Returns the content of metrics.json.
nlohmann::json write_report_folder(const std::filesystem::path& dir, const nlohmann::json& metrics);

}  // namespace omni3d::reports
