// omni3d stereo-calibrate: the relative pose of the two sensors of a rig from pairs of images of
// a board (paper section 3.3), written as RIG.yaml (rig_file.h).
//
//   omni3d stereo-calibrate --low a_low.png b_low.png --high a_high.png b_high.png
//       --board 9x6 --square 0.04 [--calib-low L.yaml --calib-high H.yaml] --out RIG.yaml
//
// Each pair: the board is detected in both images (omni3d_board); pairs where either detection
// fails or the corner order stays ambiguous are left out, with the reason on stderr. Without
// --calib-*, each sensor is first calibrated from its own images (omni3d_calib, principal point
// from the mirror's border circle). Then calibrate_stereo: closed form (eqs 8-9) and joint
// refinement with standard deviations.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "omni3d/board/board_detect.h"
#include "omni3d/board/mirror_circle.h"
#include "omni3d/calib/board.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/camera_files/files.h"
#include "omni3d/io/config.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/stereo/rig_file.h"
#include "omni3d/stereo/stereo_calibration.h"

namespace omni3d::apps {
namespace {

struct StereoCalibrateArgs {
  std::vector<std::string> low, high;
  std::string board, calib_low, calib_high, out;
  double square = 0.0;
  bool refine_intrinsics = false;
  double huber_px = 0.0;
};

// The unified model of a calibration file: our named fields at the top level, or under
// `camera:` (as CALIB.yaml embeds them). Other keys of the file belong to its writer.
UnifiedCamera<double> read_calibration(const std::string& file) {
  const ConfigNode root = ConfigNode::load(file);
  if (root.has("camera")) return read_unified_camera(root.at("camera"));
  return read_unified_camera(root);
}

struct Detected {
  std::vector<std::optional<std::vector<Eigen::Vector2d>>> corners;  // per image
  cv::Mat first_image;
};

Detected detect_all(const std::vector<std::string>& files, const BoardSpec& board,
                    const std::optional<UnifiedCamera<double>>& camera) {
  BoardDetectionOptions options;
  options.camera = camera;
  const BoardDetector detector(board, options);
  Detected out;
  for (const std::string& file : files) {
    const cv::Mat image = read_image(file);
    if (out.first_image.empty()) out.first_image = image;
    const BoardDetection d = detector.detect(image);
    if (!d.found) {
      std::cerr << "stereo-calibrate: " << file << ": no board: " << d.reason << "\n";
      out.corners.emplace_back();
    } else if (!d.order_unambiguous) {
      std::cerr << "stereo-calibrate: " << file
                << ": corner order ambiguous (use a board with cols + rows odd)\n";
      out.corners.emplace_back();
    } else {
      out.corners.emplace_back(d.corners_px);
    }
  }
  return out;
}

// Calibrates one sensor from its detections when no calibration file is given.
UnifiedCamera<double> calibrate_sensor(const std::string& which, const Detected& detected,
                                       const std::vector<std::string>& files,
                                       const BoardSpec& board) {
  std::vector<CalibrationView> views;
  for (size_t i = 0; i < files.size(); ++i) {
    if (detected.corners[i]) views.push_back({files[i], *detected.corners[i]});
  }
  std::string why;
  const auto circle = find_mirror_circle(to_gray_float(detected.first_image), &why);
  if (!circle) {
    throw EstimationError(which + " sensor: no mirror border circle for the principal point (" +
                          why + "); give --calib-" + which);
  }
  CalibrationOptions options;
  options.init.principal_point = circle->centre;
  const CalibrationReport report = calibrate(views, board, options);
  std::cerr << "stereo-calibrate: " << which << " sensor: " << report.brief() << "\n";
  return report.camera;
}

void run(const StereoCalibrateArgs& args) {
  if (args.low.size() != args.high.size()) {
    throw InputError("command line", 0, "--high",
                     "needs as many images as --low (" + std::to_string(args.low.size()) + ")");
  }
  const BoardSpec board = parse_board_size(args.board, args.square, "--board");
  std::optional<UnifiedCamera<double>> low_cam, high_cam;
  if (!args.calib_low.empty()) low_cam = read_calibration(args.calib_low);
  if (!args.calib_high.empty()) high_cam = read_calibration(args.calib_high);
  const Detected low = detect_all(args.low, board, low_cam);
  const Detected high = detect_all(args.high, board, high_cam);
  if (!low_cam) low_cam = calibrate_sensor("low", low, args.low, board);
  if (!high_cam) high_cam = calibrate_sensor("high", high, args.high, board);

  std::vector<StereoView> views;
  for (size_t i = 0; i < args.low.size(); ++i) {
    if (low.corners[i] && high.corners[i]) {
      views.push_back(
          {args.low[i] + " + " + args.high[i], board.points(), *low.corners[i], *high.corners[i]});
    }
  }
  if (views.empty()) throw EstimationError("no pair with the board detected in both images");
  StereoCalibrationOptions options;
  options.refine_intrinsics = args.refine_intrinsics;
  options.huber_px = args.huber_px;
  const StereoCalibrationReport report = calibrate_stereo(*low_cam, *high_cam, views, options);
  write_rig_yaml(args.out, report.rig, &report);
  std::cout << report.brief() << " (" << views.size() << " of " << args.low.size()
            << " pairs)\nwrote " << args.out << "\n";
}

}  // namespace

void add_stereo_calibrate_command(CLI::App& app) {
  auto args = std::make_shared<StereoCalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "stereo-calibrate", "Relative pose of the two sensors from pairs of board images (RIG.yaml)");
  cmd->add_option("--low", args->low, "images of the low sensor")->required();
  cmd->add_option("--high", args->high, "images of the high sensor, same order")->required();
  cmd->add_option("--board", args->board, "inner corners COLSxROWS, e.g. 9x6")->required();
  cmd->add_option("--square", args->square, "square side, metres")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--calib-low", args->calib_low, "calibration of the low sensor (YAML)");
  cmd->add_option("--calib-high", args->calib_high, "calibration of the high sensor (YAML)");
  cmd->add_flag("--refine-intrinsics", args->refine_intrinsics,
                "also refine both sensors' intrinsics in the joint refinement");
  cmd->add_option("--huber", args->huber_px, "Huber loss scale, pixels (0: least squares)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", args->out, "output RIG.yaml")->required();
  cmd->callback([args] { run(*args); });
}

}  // namespace omni3d::apps
