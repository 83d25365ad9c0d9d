#include "rail_table.h"

#include <cmath>

#include "omni3d/reports/paper_values.h"

namespace omni3d::stages {

void RailTable::add_step(double true_m, const std::vector<StereoView>& views,
                         const UnifiedCamera<double>& camera) {
  const size_t j = estimated_.size();
  const StereoCalibrationReport r = calibrate_stereo(camera, camera, views, {});
  const double est_mm = r.rig.high_from_low.translation.norm() * 1e3;
  const double true_mm = true_m * 1e3;
  const double err_pct = std::abs(est_mm - true_mm) / true_mm * 100.0;
  max_error_pct_ = std::max(max_error_pct_, err_pct);
  estimated_.push_back(est_mm);
  errors_.push_back(err_pct);
  const bool paper_step = j < paper::kTable4DisplacementMm.size() &&
                          std::abs(paper::kTable4DisplacementMm[j] - true_mm) < 1e-6;
  const std::string label = std::to_string(static_cast<int>(std::lround(true_mm))) + " mm";
  rows_.push_back({label + " (" + std::to_string(views.size()) + " boards)",
                   paper_step ? nlohmann::json(paper::kTable4EstimatedMm[j]) : nlohmann::json(),
                   est_mm, err_pct});
  steps_.push_back(
      {label, true_mm, est_mm, paper_step ? paper::kTable4EstimatedMm[j] : NAN, r.rms_px});
}

nlohmann::json RailTable::result(const std::string& note,
                                 const std::filesystem::path& out_dir) const {
  nlohmann::json metrics = metrics_;
  metrics["estimated_mm"] = estimated_;
  metrics["error_pct"] = errors_;
  metrics["max_error_pct"] = max_error_pct_;
  nlohmann::json table = {
      {"title", "Table 4: displacement along the rail"},
      {"columns", {"true displacement", "paper (mm)", "omni3d (mm)", "omni3d error (%)"}},
      {"rows", rows_},
      {"note", note}};
  return {{"metrics", metrics},
          {"tables", nlohmann::json::array({table})},
          {"figures", nlohmann::json::array({rail_displacement_figure(out_dir, steps_)})},
          {"files", nlohmann::json::array()}};
}

}  // namespace omni3d::stages
