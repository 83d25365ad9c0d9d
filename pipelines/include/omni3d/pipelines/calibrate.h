#pragma once
// The calibration of one sensor from images, a sequence's images or a corners file, as
// `omni3d calibrate` and the scenario's calibration stage run it: the images (a folder stands for
// its image files in name order), the boards detected in them (detect_boards_in_images,
// pipelines/detect_images.h), then calibrate() from the principal point guess.
//
//   const CornersFile corners = detect_boards_in_images(expand_images(args), board, {}, threads);
//   check_boards_found(corners, 1, "no board found in any image");
//   const CalibrationReport report = calibrate_corners(corners, board, options, std::nullopt);
//
// The whole command (apps/cmd_calibrate.cpp parses its flags and checks its outputs first):
//
//   CalibrateCommandOptions o;   // source, board, calibration options, outputs
//   run_calibrate_command(o);    // the corners, the solve, CALIB.yaml and the peers' files
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "omni3d/board/board_detect.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/pipelines/calib_files.h"
#include "omni3d/pipelines/calibrate_physical.h"

namespace omni3d::pipelines {

// The --images arguments with each folder replaced by its image files (is_image_file_name) in
// name order; InputError naming a folder that holds none.
std::vector<std::filesystem::path> expand_images(const std::vector<std::string>& args);

// calibrate() on the corners' views from `principal_point`, else the corners' own guess (the
// mirror's border circle), else the image centre; the views the detection rejected are listed
// first in the report's rejected ones.
CalibrationReport calibrate_corners(const CornersFile& corners, const BoardSpec& board,
                                    CalibrationOptions options,
                                    const std::optional<Eigen::Vector2d>& principal_point);

// EstimationError `message` followed by every rejected image and its reason, one a line, when
// the corners hold fewer than `min_views` views.
void check_boards_found(const CornersFile& corners, size_t min_views, const std::string& message);

// Where the calibrate command's corners come from: exactly one of them (else a FlagError).
struct CalibrationSource {
  std::vector<std::string> images;  // --images: files, or folders standing for their images
  std::string sequence;             // --sequence: a sequence folder (io/SEQUENCE.md) ...
  int sensor = 0;                   // ... and its sensor's images: 0 low (cam0), 1 high (cam1)
  std::string corners;              // --corners: a corners file (calib_files.h)
};

// The corners of `source`: detected in its images (a progress line on stderr when `progress`;
// written to `corners_out` when not empty) or read from the corners file, whose board, when it
// names one, must be `board` (InputError naming the file and key).
CornersFile load_calibration_corners(const CalibrationSource& source, const BoardSpec& board,
                                     const BoardDetectionOptions& detection, int threads,
                                     bool progress, const std::string& corners_out);

// `omni3d calibrate` after its flags: every output was checked (io/output_path.h) before this
// runs, and each is written whole (write_file_atomic, StagingDir) or not at all.
struct CalibrateCommandOptions {
  CalibrationSource source;
  BoardSpec board;
  std::string board_text;                          // --board as given (the report says it)
  CalibrationOptions calibration;                  // fixed, radial terms, Huber, solver threads
  std::optional<Eigen::Vector2d> principal_point;  // else the corners' guess, else the centre
  bool mirror_reflection = true;                   // false: a fisheye (--no-mirror)
  int threads = 1;                                 // detection
  bool progress = true;                            // the detection's progress line
  bool verbose = false;  // every parameter with its std and every view on stdout
  std::string out;       // CALIB.yaml (or, physical, the physical model's YAML)
  std::string opencv_out, kalibr_out, corners_out, report;  // empty: not written
  std::optional<PhysicalCalibrateOptions> physical;         // --model physical
};

// The corners, the calibration (k5 held at 0 when a peer's file is written, skew too for
// Kalibr's, each with a note on stderr), then its files and the summary on stdout; with
// `physical`, the physical model from the unified calibration instead of the unified files.
// EstimationError when no board was found in any image.
void run_calibrate_command(const CalibrateCommandOptions& options);

}  // namespace omni3d::pipelines
