#pragma once
// The calibration's files: the estimator (omni3d/calib/calibration.h) takes views and returns a
// report as data; these write and read them.
//
// CALIB.yaml (write_calibration_yaml), top-level named fields:
//   xi, gamma_u, gamma_v, u0, v0, skew, k: [k1..k5]   (camera_files/files.h's named form)
//   image_width, image_height
//   rms_px                                             over every corner of every used image
//   std: {xi, gamma_u, gamma_v, u0, v0, skew, k: [..]} standard deviations (0: held fixed;
//                                                      .nan: not observable)
//   images_used: [{image, rms_px}, ...]
//   images_rejected: [{image, reason}, ...]
//
// Corners file (read/write_corners_file; `omni3d calibrate --corners FILE`):
//   image_width: 1024
//   image_height: 1024
//   principal_point: [511.5, 511.5]   # optional guess (default: the image centre)
//   board: {cols: 9, rows: 6, square_m: 0.04}   # optional; checked against --board
//   views:
//     - {image: a.png, corners: [[u, v], ...]}    # BoardSpec order
//   rejected:                                     # optional: images without a board
//     - {image: b.png, reason: "..."}
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "omni3d/board/board.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/calib/physical_calibration.h"

namespace omni3d::pipelines {

struct CornersFile {
  int image_width = 0, image_height = 0;
  std::optional<Eigen::Vector2d> principal_point;
  std::optional<BoardSpec> board;
  std::vector<CalibrationView> views;
  std::vector<RejectedView> rejected;
};

std::string calibration_yaml(const CalibrationReport& report, int image_width, int image_height);
void write_calibration_yaml(const std::filesystem::path& file, const CalibrationReport& report,
                            int image_width, int image_height);

// The physical model's report as YAML (its parameters, std, both fits, the verdict), the --out of
// `calibrate --model physical`.
std::string physical_calibration_yaml(const PhysicalCalibrationReport& report, int image_width,
                                      int image_height);

CornersFile read_corners_file(const std::filesystem::path& file);
void write_corners_file(const std::filesystem::path& file, const CornersFile& corners);

}  // namespace omni3d::pipelines
