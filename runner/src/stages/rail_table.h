#pragma once
// Paper Table 4, shared by the rail stages (exact projections and rendered images): each rail
// position's displacement from the first is the translation norm of the stereo calibration
// (omni3d_stereo calibrate_stereo: closed form eqs 8-9 + joint refinement) of "first position"
// and "this position" from the boards seen at both; scored against the true displacement.
//
//   RailTable table;
//   table.add_step(true_m, views, camera);   // per position after the first
//   return table.result(note, ctx.out_dir);  // {"metrics", "tables", "figures", "files"}
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "omni3d/model/unified_camera.h"
#include "omni3d/stereo/stereo_calibration.h"
#include "pair_figures.h"

namespace omni3d::stages {

class RailTable {
 public:
  // views: the boards seen at the first position (low) and at this one (high).
  void add_step(double true_m, const std::vector<StereoView>& views,
                const UnifiedCamera<double>& camera);
  // The figure (pair_figures.h) is written into out_dir.
  nlohmann::json result(const std::string& note, const std::filesystem::path& out_dir) const;
  nlohmann::json& metrics() { return metrics_; }  // extra metrics to add before result()

 private:
  nlohmann::json estimated_ = nlohmann::json::array(), errors_ = nlohmann::json::array(),
                 rows_ = nlohmann::json::array(), metrics_ = nlohmann::json::object();
  double max_error_pct_ = 0.0;
  std::vector<RailStep> steps_;
};

}  // namespace omni3d::stages
