// The versions of the software that produced a run, recorded in metrics.json for the report.
#include <ceres/version.h>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/core/version.hpp>
#include <string>

#include "software.h"

namespace omni3d {

nlohmann::json software_versions() {
  const std::string eigen = std::to_string(EIGEN_WORLD_VERSION) + "." +
                            std::to_string(EIGEN_MAJOR_VERSION) + "." +
                            std::to_string(EIGEN_MINOR_VERSION);
  const std::string json_version = std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                   std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                   std::to_string(NLOHMANN_JSON_VERSION_PATCH);
  return {{"omni3d", OMNI3D_VERSION},
          {"compiler", std::string("GCC-compatible ") + __VERSION__},
          {"Eigen", eigen},
          {"OpenCV", CV_VERSION},
          {"Ceres", CERES_VERSION_STRING},
          {"nlohmann_json", json_version}};
}

}  // namespace omni3d
