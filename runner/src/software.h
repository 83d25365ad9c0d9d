#pragma once
#include <nlohmann/json.hpp>

namespace omni3d {

// {"omni3d": "0.1", "compiler": ..., "Eigen": "3.4.0", "OpenCV": ..., "Ceres": ..., ...}
nlohmann::json software_versions();

}  // namespace omni3d
