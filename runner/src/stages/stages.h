#pragma once
// Declarations of the stage functions listed in registry.cpp.
#include "omni3d/runner/stage.h"

namespace omni3d {

nlohmann::json run_echo_stage(const ConfigNode& params, StageContext& ctx);  // echo.cpp
nlohmann::json run_mirror_fidelity_stage(const ConfigNode& params,
                                         StageContext& ctx);  // mirror_fidelity.cpp
nlohmann::json run_calibration_stage(const ConfigNode& params,
                                     StageContext& ctx);  // calibration.cpp

}  // namespace omni3d
