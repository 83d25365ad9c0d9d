#pragma once
// Plot data of the report's figures (figures.h, panel kinds in reports/plots/figures.py), written
// by whoever writes the report's data (the runner's stages, the calibration report) from their
// own outputs.
//
//   nlohmann::json panel = {{"kind", "image"}, {"image", "view.png"},
//                           {"overlays", {{{"label", "detected"}, {"points", points_json(px)}}}}};
//   result["figures"].push_back(figure(out_dir, "view", "A view", "caption", {panel}));
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace omni3d::reports {

// [[u, v], ...]
nlohmann::json points_json(const std::vector<Eigen::Vector2d>& points);
// Writes {"panels": panels} to out_dir/fig_<name>.json (one panel or a list); returns the stage
// result's figure entry.
nlohmann::json figure(const std::filesystem::path& out_dir, const std::string& name,
                      const std::string& title, const std::string& caption,
                      const nlohmann::json& panels);
// A file as the plotter finds it: relative to out_dir, whether either path is absolute or not.
std::string relative_to(const std::filesystem::path& file, const std::filesystem::path& out_dir);

}  // namespace omni3d::reports
