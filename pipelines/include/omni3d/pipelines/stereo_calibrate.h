#pragma once
// The stereo calibration of `omni3d stereo-calibrate` (apps/cmd_stereo_calibrate.cpp states the
// whole behaviour): the board pairs detected offline (detect_board_pairs) or as a sequence
// replayed at its recorded rate delivers them (detect_board_pairs_realtime), then each sensor
// without a calibration file calibrated from its own images, the joint refinement, and the
// refusals of a rig no real rig is.
//
//   const BoardPairs pairs = detect_board_pairs_realtime(seq, board, {}, {}, low, high, quiet,
//                                                        detection, stop);
//   const StereoCalibrationRun run = calibrate_stereo_pairs(pairs, low, high, board, {}, {}, o);
//   write_stereo_calib(out, run.report.rig, &run.report);
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "omni3d/board/board.h"
#include "omni3d/board/board_detect.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/io/sequence.h"
#include "omni3d/stereo/board_pairs.h"
#include "omni3d/stereo/stereo_calibration.h"

namespace omni3d::pipelines {

// The name of the StereoView of a pair of image files: "LOW_NAME + HIGH_NAME", each the file's
// name without its folders.
std::string board_pair_view_name(const std::filesystem::path& low_file,
                                 const std::filesystem::path& high_file);

// The pairs of image files low_files[i], high_files[i], read with read_image (InputError naming
// an unreadable one) and detected by one BoardPairDetector (its checks: stereo/board_pairs.h).
// The cameras, when given, guide the detector (else it uses its approximate model from the mirror
// circle); `detection`: the detector's other options (its camera is replaced by low_camera /
// high_camera). `on_pair`, when given, is called after each pair (a progress line).
BoardPairs detect_board_pairs(const std::vector<std::filesystem::path>& low_files,
                              const std::vector<std::filesystem::path>& high_files,
                              const BoardSpec& board,
                              const std::optional<UnifiedCamera<double>>& low_camera,
                              const std::optional<UnifiedCamera<double>>& high_camera,
                              const BoardDetectionOptions& detection = {},
                              const std::function<void()>& on_pair = nullptr);

// The pairs of `sequence` at its recorded rate, each detected as it comes (--realtime: a pair that
// comes while the detector is still busy is dropped and counted on stdout; `stop`, a signal's
// flag, ends the replay); the images of the pairs it delivered are appended to low_files /
// high_files.
BoardPairs detect_board_pairs_realtime(const Sequence& sequence, const BoardSpec& board,
                                       const std::optional<UnifiedCamera<double>>& low_camera,
                                       const std::optional<UnifiedCamera<double>>& high_camera,
                                       std::vector<std::string>& low_files,
                                       std::vector<std::string>& high_files, bool quiet,
                                       const BoardDetectionOptions& detection,
                                       const std::atomic<bool>& stop);

struct StereoCalibratePipelineOptions {
  int min_pairs = 2;               // fewer pairs with the board in both images: EstimationError
  bool refine_intrinsics = false;  // also refine a sensor given by its calibration file
  bool no_mirror = false;          // wide-angle lenses: no mirror circle, image centre
  double huber_px = 0.0;
  std::string stereo_calib_prior;  // a STEREO_CALIB.yaml whose high_from_low orders boards with
                                   // cols + rows even
  std::string out;                 // the output named in a refusal ("no OUT written")
  // false: a rig no real rig is (implausible_stereo_calibration, swapped_sensors_reason) is
  // returned as estimated, not refused: the scenario's stage scores what the estimator gives.
  bool refuse_implausible = true;
};

struct StereoCalibrationRun {
  StereoCalibrationReport report;
  std::optional<CalibrationReport> low_own, high_own;  // sensors calibrated here
};

// The rig from the detected pairs (`low`, `high`: their image files, in order). A sensor whose
// camera is not given is calibrated from its own images first (its report on stderr) and refined
// jointly with the pose; EstimationError for too few pairs, and (refuse_implausible) for an
// implausible rig or swapped sensors.
StereoCalibrationRun calibrate_stereo_pairs(const BoardPairs& pairs,
                                            const std::vector<std::string>& low,
                                            const std::vector<std::string>& high,
                                            const BoardSpec& board,
                                            std::optional<UnifiedCamera<double>> low_cam,
                                            std::optional<UnifiedCamera<double>> high_cam,
                                            const StereoCalibratePipelineOptions& options);

// `omni3d stereo-calibrate` after its flags (apps/cmd_stereo_calibrate.cpp checked the outputs,
// the image lists and the board first): the sensors' calibration files read and checked against
// the images' size, the pairs detected (a progress line on stderr unless quiet or realtime), the
// rig calibrated, STEREO_CALIB.yaml and the report written, the summary on stdout.
struct StereoCalibrateCommandOptions {
  std::vector<std::string> low, high;  // the pairs' images (a realtime replay appends to them)
  std::optional<Sequence> sequence;    // --sequence; with realtime, replayed at its recorded rate
  bool realtime = false;
  BoardSpec board;
  std::string calib_low, calib_high;  // a sensor's CALIB.yaml; empty: calibrated here
  bool quiet = false;
  StereoCalibratePipelineOptions calibration;  // its `out` is the STEREO_CALIB.yaml written
  std::string report;                          // the report's folder; empty: none
};

void run_stereo_calibrate_command(StereoCalibrateCommandOptions o, const std::atomic<bool>& stop);

}  // namespace omni3d::pipelines
