#include "omni3d/calib_report/calib_report.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/reports/figures.h"

namespace omni3d::calib_report {

nlohmann::json report_metrics(const std::string& title, const std::string& description,
                              const std::string& output_file,
                              const std::vector<std::pair<std::string, nlohmann::json>>& stages) {
  nlohmann::json metrics = {{"title", title},
                            {"scenario", title},
                            {"description", description},
                            {"file", output_file},
                            {"stage_order", nlohmann::json::array()},
                            {"stages", nlohmann::json::object()}};
  for (const auto& [name, stage] : stages) {
    metrics["stage_order"].push_back(name);
    metrics["stages"][name] = stage;
  }
  return metrics;
}

void write_calibration_report(
    const std::filesystem::path& dir,
    const std::function<nlohmann::json(const std::filesystem::path&)>& fill) {
  StagingDir staging(dir, "--report");
  reports::write_report_folder(staging.path(), fill(staging.path()));
  staging.commit();
}

}  // namespace omni3d::calib_report
