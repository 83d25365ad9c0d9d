#pragma once
// The calibration reports of `omni3d calibrate --report DIR` and `omni3d stereo-calibrate
// --report DIR` (calib_report.h writes them: residuals, coverage, parameters with their std devs
// and correlations, the rig's epipolar curves), from the calibration's own outputs; the disc is
// the mirror's border in the first image used, when that image can be read.
//
//   write_calibrate_report("DIR", report, corners, board, {"9x6", 0.04, "CALIB.yaml"});
//   write_stereo_calibrate_report("DIR", pairs, run, {low, high, "", "", "stereo_calib.yaml"});
#include <filesystem>
#include <string>
#include <vector>

#include "omni3d/board/board.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/pipelines/calib_files.h"
#include "omni3d/pipelines/stereo_calibrate.h"
#include "omni3d/stereo/board_pairs.h"

namespace omni3d::pipelines {

// What the report says of the calibrate command's run: --board as given, --square, the --out
// file it describes.
struct CalibrateReportParams {
  std::string board;
  double square_m = 0.0;
  std::string out;
};

void write_calibrate_report(const std::filesystem::path& dir, const CalibrationReport& report,
                            const CornersFile& corners, const BoardSpec& board,
                            const CalibrateReportParams& params);

// The stereo-calibrate run's images (low[i], high[i]: pair i as the detection saw it), the
// sensors' calibration files (empty: calibrated here) and the --out file the report describes.
struct StereoCalibrateReportParams {
  std::vector<std::string> low, high;
  std::string calib_low, calib_high;
  std::string out;
};

// The rig (pose, baseline, pairs, epipolar curves) and each sensor.
void write_stereo_calibrate_report(const std::filesystem::path& dir, const BoardPairs& pairs,
                                   const StereoCalibrationRun& run,
                                   const StereoCalibrateReportParams& params);

}  // namespace omni3d::pipelines
