#pragma once
// A calibration file as `stereo-calibrate --calib-low/--calib-high` reads it: our named fields
// (files.h) at the top level, or under `camera:` as CALIB.yaml embeds them. Other keys belong to
// the file's writer and are not checked. Defined in files.cpp (files.h declares it too).
//
//   UnifiedCamera<double> low = read_calibration_file("CALIB_low.yaml");   // InputError if bad
#include <filesystem>

#include "omni3d/model/unified_camera.h"

namespace omni3d {

UnifiedCamera<double> read_calibration_file(const std::filesystem::path& file);

}  // namespace omni3d
