#pragma once
// `omni3d calibrate --model physical` after the unified calibration: the physical (non-central)
// model of the mirror and camera (estimator/calib/include/omni3d/calib/physical_calibration.h)
// from the same views, written to --out with both fits and the information criterion's verdict
// in words (calib_files.h's physical_calibration_yaml).
//
//   PhysicalCalibrateOptions o;  // o.fit: the mirror, the held parameters; o.fit.rim: --rim-circle
//   calibrate_physical_views(unified, corners, board, o, "PHYSICAL.yaml", /*verbose=*/false);
#include <string>

#include "omni3d/board/board.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/calib/physical_calibration.h"
#include "omni3d/pipelines/calib_files.h"

namespace omni3d::pipelines {

struct PhysicalCalibrateOptions {
  PhysicalCalibrationOptions fit;  // fit.rim empty: the border circle found in the first image
  double rim_sigma_px = 0.2;       // the found circle's uncertainty
};

// The physical model from the unified calibration `unified` of `corners`, written to `out`; its
// summary on stdout (every parameter when `verbose`), its warnings and notes on stderr.
void calibrate_physical_views(const CalibrationReport& unified, const CornersFile& corners,
                              const BoardSpec& board, PhysicalCalibrateOptions options,
                              const std::string& out, bool verbose);

}  // namespace omni3d::pipelines
