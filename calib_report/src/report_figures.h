#pragma once
// The calibration report's figures and coverage table (panel kinds: reports/plots/figures.py).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "omni3d/calib_report/calib_report.h"

namespace omni3d::calib_report {

// The image as the plotter reads it from stage_dir (relative), or "" when it cannot be shown
// (missing, or a format other than PNG and JPEG).
std::string background_image(const std::string& file, const std::filesystem::path& stage_dir);

// Per view the residual arrows (on its image when it can be shown) and their scatter; the
// histogram of the residual lengths; the rms per view; the coverage of the disc.
nlohmann::json sensor_figures(const SensorData& sensor, const std::vector<double>& lengths,
                              const Coverage& coverage, const std::filesystem::path& stage_dir);

nlohmann::json coverage_table(const Coverage& coverage, const Disc& disc);

}  // namespace omni3d::calib_report
