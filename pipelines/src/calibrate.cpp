#include "omni3d/pipelines/calibrate.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "omni3d/camera_files/files.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/progress.h"
#include "omni3d/io/sequence.h"
#include "omni3d/pipelines/calibration_reports.h"
#include "omni3d/pipelines/detect_images.h"

namespace omni3d::pipelines {
namespace {

using Camera = UnifiedCamera<double>;

// A corners file's board, when it names one, is the board of the command line.
void check_corners_board(const CornersFile& corners, const BoardSpec& board,
                         const std::string& file) {
  if (corners.board && (corners.board->cols != board.cols || corners.board->rows != board.rows)) {
    throw InputError(file, 0, "board",
                     "the file's board is " + std::to_string(corners.board->cols) + "x" +
                         std::to_string(corners.board->rows) + ", --board says " +
                         std::to_string(board.cols) + "x" + std::to_string(board.rows));
  }
  // The file's own square size (as written, to 1e-9 relative) must be what --square says.
  if (corners.board && std::abs(corners.board->square_m - board.square_m) > 1e-9 * board.square_m) {
    std::ostringstream message;
    message << "the file's square_m is " << corners.board->square_m << ", --square says "
            << board.square_m;
    throw InputError(file, 0, "board.square_m", message.str());
  }
}

// The command's calibration options: the peers' formats cannot hold k5 (OpenCV, Kalibr) or skew
// (Kalibr), so they are held at 0.
CalibrationOptions command_calibration_options(CalibrationOptions options,
                                               const CalibrateCommandOptions& command) {
  if (!command.opencv_out.empty() || !command.kalibr_out.empty()) {
    if (!options.fixed[Camera::kK5]) std::cerr << "note: k5 held at 0 for the OpenCV/Kalibr file\n";
    options.fixed[Camera::kK5] = true;
  }
  if (!command.kalibr_out.empty()) {
    if (!options.fixed[Camera::kAlpha]) std::cerr << "note: skew held at 0 for the Kalibr file\n";
    options.fixed[Camera::kAlpha] = true;
  }
  options.init.mirror_reflection = command.mirror_reflection;
  // The physical model is compared with the unified one on the same views.
  if (command.physical) options.outlier_factor = 0.0;
  return options;
}

// CALIB.yaml, the peers' files, the summary and the report of a unified calibration.
void write_unified_outputs(const CalibrateCommandOptions& o, const CalibrationReport& report,
                           const CornersFile& corners) {
  write_calibration_yaml(o.out, report, corners.image_width, corners.image_height);
  const CameraFile file{report.camera, corners.image_width, corners.image_height};
  if (!o.opencv_out.empty()) write_omnidir_file(o.opencv_out, file);
  if (!o.kalibr_out.empty()) write_kalibr_file(o.kalibr_out, file);
  std::cout << (o.verbose ? report.full() : report.brief() + "\n");
  for (const std::string& w : report.correlation_warnings) std::cerr << "warning: " << w << "\n";
  for (const RejectedView& r : report.rejected)
    std::cout << "rejected " << r.name << ": " << r.reason << "\n";
  std::cout << "wrote " << o.out << "\n";
  if (!o.report.empty()) {
    write_calibrate_report(o.report, report, corners, o.board,
                           {o.board_text, o.board.square_m, o.out});
    std::cout << "wrote " << o.report << "/report.html\n";
  }
}

}  // namespace

std::vector<std::filesystem::path> expand_images(const std::vector<std::string>& args) {
  std::vector<std::filesystem::path> images;
  for (const std::string& arg : args) {
    if (!std::filesystem::is_directory(arg)) {
      images.emplace_back(arg);
      continue;
    }
    std::vector<std::filesystem::path> in_folder;
    for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(arg)) {
      if (is_image_file_name(entry.path())) in_folder.push_back(entry.path());
    }
    if (in_folder.empty()) throw InputError(arg, 0, "--images", "the folder holds no images");
    std::sort(in_folder.begin(), in_folder.end());
    images.insert(images.end(), in_folder.begin(), in_folder.end());
  }
  return images;
}

CalibrationReport calibrate_corners(const CornersFile& corners, const BoardSpec& board,
                                    CalibrationOptions options,
                                    const std::optional<Eigen::Vector2d>& principal_point) {
  options.init.principal_point =
      principal_point ? *principal_point
      : corners.principal_point
          ? *corners.principal_point
          : Eigen::Vector2d((corners.image_width - 1) / 2.0, (corners.image_height - 1) / 2.0);
  CalibrationReport report = calibrate(corners.views, board, options);
  report.rejected.insert(report.rejected.begin(), corners.rejected.begin(), corners.rejected.end());
  return report;
}

void check_boards_found(const CornersFile& corners, size_t min_views, const std::string& message) {
  if (corners.views.size() >= min_views) return;
  std::string why = message;
  for (const RejectedView& r : corners.rejected) why += "\n  " + r.name + ": " + r.reason;
  throw EstimationError(why);
}

CornersFile load_calibration_corners(const CalibrationSource& source, const BoardSpec& board,
                                     const BoardDetectionOptions& detection, int threads,
                                     bool progress, const std::string& corners_out) {
  if (source.images.empty() + source.corners.empty() + source.sequence.empty() != 2) {
    throw FlagError("--images", "give one of --images, --sequence or --corners");
  }
  if (!source.corners.empty()) {
    CornersFile corners = read_corners_file(source.corners);
    check_corners_board(corners, board, source.corners);
    return corners;
  }
  const std::vector<std::filesystem::path> images =
      source.sequence.empty() ? expand_images(source.images)
                              : sequence_images(read_sequence(source.sequence), source.sensor);
  if (images.empty()) throw InputError(source.sequence, 0, "--sensor", "no images of this sensor");
  ProgressLine line("calibrate", static_cast<std::int64_t>(images.size()), "images searched",
                    progress);
  CornersFile corners =
      detect_boards_in_images(images, board, detection, threads, [&line] { line.step(); });
  line.finish();
  if (!corners_out.empty()) write_corners_file(corners_out, corners);
  return corners;
}

void run_calibrate_command(const CalibrateCommandOptions& o) {
  const CalibrationOptions options = command_calibration_options(o.calibration, o);
  BoardDetectionOptions detection;
  detection.mirror_reflection = o.mirror_reflection;
  const CornersFile corners =
      load_calibration_corners(o.source, o.board, detection, o.threads, o.progress, o.corners_out);
  check_boards_found(corners, 1, "no board found in any image");
  const CalibrationReport report = calibrate_corners(corners, o.board, options, o.principal_point);
  if (!o.physical) return write_unified_outputs(o, report, corners);
  std::cout << "unified model: " << report.brief() << "\n";
  calibrate_physical_views(report, corners, o.board, *o.physical, o.out, o.verbose);
}

}  // namespace omni3d::pipelines
