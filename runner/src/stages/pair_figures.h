#pragma once
// Figures of the pair tables, from the stages' own results: Table 3's reprojection residuals of
// every board pair after the stereo calibration (arrows over each sensor's image, and each pair's
// rms), and Table 4's measured against true displacements along the rail.
//
//   result["figures"] = {stereo_residuals_figure(ctx.out_dir, report, views, {1024, 1024})};
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "omni3d/stereo/stereo_calibration.h"

namespace omni3d::stages {

// Reprojected minus observed corner in both images of every pair, with the calibration's rig and
// board poses (a pair whose high corners the calibration reversed is compared reversed).
nlohmann::json stereo_residuals_figure(const std::filesystem::path& out_dir,
                                       const StereoCalibrationReport& report,
                                       const std::vector<StereoView>& views,
                                       const Eigen::Vector2i& image_size);

// One rail position after the first: its label, the true and measured displacements (mm), the
// paper's measured value (NaN where the paper has none) and the calibration's rms (px).
struct RailStep {
  std::string label;
  double true_mm = 0, measured_mm = 0, paper_mm = 0, rms_px = 0;
};
nlohmann::json rail_displacement_figure(const std::filesystem::path& out_dir,
                                        const std::vector<RailStep>& steps);

}  // namespace omni3d::stages
