#pragma once
// The Table 3 result (metrics and the table beside the paper's values) of a stereo calibration
// scored against the true relative pose; shared by the stereo_relative_pose stages.
#include <string>

#include <nlohmann/json.hpp>

#include "omni3d/model/rigid3.h"
#include "omni3d/stereo/stereo_calibration.h"

namespace omni3d {

nlohmann::json table3_result(const StereoCalibrationReport& report,
                             const Rigid3d& true_high_from_low, const std::string& note);

}  // namespace omni3d
