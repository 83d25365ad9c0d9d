#include "omni3d/pipelines/stereo_calibrate.h"

#include <array>
#include <iostream>
#include <string>
#include <vector>

#include "omni3d/calib/view_checks.h"
#include "omni3d/camera_files/calibration_file.h"
#include "omni3d/camera_files/files.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/error.h"
#include "omni3d/io/frame_source.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/progress.h"
#include "omni3d/pipelines/calibration_reports.h"
#include "omni3d/pipelines/stereo_calib_file.h"

namespace omni3d::pipelines {
namespace {

// Calibrates one sensor from its detections when no calibration file is given.
CalibrationReport calibrate_sensor(const std::string& which,
                                   const std::vector<std::optional<Corners>>& corners,
                                   const cv::Mat& first_image,
                                   const std::vector<std::string>& files, const BoardSpec& board,
                                   bool no_mirror) {
  std::vector<CalibrationView> views;
  for (size_t i = 0; i < files.size(); ++i) {
    if (corners[i]) views.push_back({files[i], *corners[i]});
  }
  std::string why = "--no-mirror";
  const auto circle =
      no_mirror ? std::nullopt : find_mirror_circle(to_gray_float(first_image), &why);
  CalibrationOptions options;
  options.init.mirror_reflection = !no_mirror;
  if (circle) {
    options.init.principal_point = circle->centre;
  } else {
    const cv::Mat& image = first_image;
    options.init.principal_point = Eigen::Vector2d((image.cols - 1) / 2.0, (image.rows - 1) / 2.0);
    if (!no_mirror) {
      std::cerr << "stereo-calibrate: " << which << " sensor: no mirror border circle (" << why
                << "); principal point guess = image centre\n";
    }
  }
  const CalibrationReport report = calibrate(views, board, options);
  std::cerr << "stereo-calibrate: " << which << " sensor: " << report.brief() << "\n";
  return report;
}

// The joint refinement of the intrinsics with the rig is the default when a sensor was calibrated
// here, with its skew and tangential terms chosen by the information criterion
// (StereoCalibrationOptions::select_tangential; issue 26: on 6 pairs of an unseen mirror, 0.12 %
// baseline error with the sensors' own calibrations held, 0.197 % refined jointly with their
// 6-view skews held and tangential terms free, 0.015 % with the selection:
// tests/stereo/stereo_unseen.sh); a sensor read from --calib-* is then held as given, and refined
// too only with --refine-intrinsics.
void set_joint_refinement(bool refine_intrinsics, bool low_from_file, bool high_from_file,
                          StereoCalibrationOptions* options) {
  options->refine_intrinsics = refine_intrinsics || !low_from_file || !high_from_file;
  if (refine_intrinsics) return;
  std::array<bool, 11> all;
  all.fill(true);
  if (low_from_file) options->low_held = all;
  if (high_from_file) options->high_held = all;
}

// The boards found in one image of a pair only: they refine that sensor's intrinsics in the joint
// refinement (every board view of both sensors counts, as in their own calibrations).
std::vector<SingleSensorView> single_sensor_views(const BoardPairs& pairs,
                                                  const std::vector<std::string>& low,
                                                  const std::vector<std::string>& high,
                                                  const BoardSpec& board) {
  std::vector<SingleSensorView> single;
  for (size_t i = 0; i < pairs.low.size() && i < pairs.high.size(); ++i) {
    if (pairs.low[i] && !pairs.high[i])
      single.push_back({low[i], false, board.points(), *pairs.low[i]});
    if (!pairs.low[i] && pairs.high[i])
      single.push_back({high[i], true, board.points(), *pairs.high[i]});
  }
  return single;
}

}  // namespace

std::string board_pair_view_name(const std::filesystem::path& low_file,
                                 const std::filesystem::path& high_file) {
  return low_file.filename().string() + " + " + high_file.filename().string();
}

BoardPairs detect_board_pairs(const std::vector<std::filesystem::path>& low_files,
                              const std::vector<std::filesystem::path>& high_files,
                              const BoardSpec& board,
                              const std::optional<UnifiedCamera<double>>& low_camera,
                              const std::optional<UnifiedCamera<double>>& high_camera,
                              const BoardDetectionOptions& detection,
                              const std::function<void()>& on_pair) {
  if (low_files.size() != high_files.size()) {
    throw EstimationError("board pairs: " + std::to_string(low_files.size()) + " low images but " +
                          std::to_string(high_files.size()) + " high images");
  }
  check_view_count(low_files.size(), "--low");
  BoardPairDetector detector(board, low_camera, high_camera, detection);
  for (size_t i = 0; i < low_files.size(); ++i) {
    detector.add(low_files[i].string(), high_files[i].string(), read_image(low_files[i]),
                 read_image(high_files[i]), board_pair_view_name(low_files[i], high_files[i]));
    if (on_pair) on_pair();
  }
  return detector.pairs();
}

// The pairs of `sequence` at its recorded rate, each detected as it comes (--realtime); the
// images of the pairs it delivered are appended to low_files / high_files.
BoardPairs detect_board_pairs_realtime(const Sequence& sequence, const BoardSpec& board,
                                       const std::optional<UnifiedCamera<double>>& low_camera,
                                       const std::optional<UnifiedCamera<double>>& high_camera,
                                       std::vector<std::string>& low_files,
                                       std::vector<std::string>& high_files, bool quiet,
                                       const BoardDetectionOptions& detection,
                                       const std::atomic<bool>& stop) {
  RealtimePacer pacer(steady_clock(), LateFrames::kDrop, &stop);
  ProgressLine progress("stereo-calibrate", static_cast<std::int64_t>(sequence.frames.size()),
                        "pairs", !quiet);
  BoardPairDetector detector(board, low_camera, high_camera, detection);
  int late = 0;
  const std::vector<SequenceFrame>& frames = sequence.frames;
  for (size_t k = 0; k < frames.size(); ++k) {
    const std::optional<std::int64_t> next =
        k + 1 < frames.size() ? std::optional<std::int64_t>(frames[k + 1].t_ns) : std::nullopt;
    const RealtimePacer::Verdict verdict = pacer.pace(frames[k].t_ns, next);
    if (verdict == RealtimePacer::Verdict::kStopped) {
      std::cout << "realtime: replay stopped by a signal after " << k << " of " << frames.size()
                << " pairs\n";
      break;
    }
    if (verdict == RealtimePacer::Verdict::kDropped) {
      ++late;
      progress.step("(late: dropped)");
      continue;
    }
    detector.add(frames[k].low, frames[k].high, read_image(frames[k].low),
                 read_image(frames[k].high), board_pair_view_name(frames[k].low, frames[k].high));
    progress.step();
    low_files.push_back(frames[k].low);
    high_files.push_back(frames[k].high);
  }
  progress.finish();
  std::cout << "realtime: " << late << " of " << frames.size()
            << " pairs late (dropped: the detector was busy)\n";
  return detector.pairs();
}

StereoCalibrationRun calibrate_stereo_pairs(const BoardPairs& pairs,
                                            const std::vector<std::string>& low,
                                            const std::vector<std::string>& high,
                                            const BoardSpec& board,
                                            std::optional<UnifiedCamera<double>> low_cam,
                                            std::optional<UnifiedCamera<double>> high_cam,
                                            const StereoCalibratePipelineOptions& options_in) {
  if (static_cast<int>(pairs.views.size()) < options_in.min_pairs) {
    // One pair fits the relative pose exactly (nothing checks it): refuse, before any output.
    throw EstimationError("only " + std::to_string(pairs.views.size()) + " of " +
                          std::to_string(low.size()) +
                          " pairs have the board detected in both images; at least " +
                          std::to_string(options_in.min_pairs) + " are needed (--min-pairs)");
  }
  // The joint refinement (--refine-intrinsics) holds what each sensor's calibration held (k5;
  // k1 / k2 when the information criterion left them out); for a --calib file, its radial terms
  // at exactly 0.
  StereoCalibrationOptions options;
  std::optional<CalibrationReport> low_own, high_own;
  if (!low_cam) {
    low_own = calibrate_sensor("low", pairs.low, pairs.first_low, low, board, options_in.no_mirror);
    low_cam = low_own->camera;
    options.low_held = low_own->fixed;
  }
  if (!high_cam) {
    high_own =
        calibrate_sensor("high", pairs.high, pairs.first_high, high, board, options_in.no_mirror);
    high_cam = high_own->camera;
    options.high_held = high_own->fixed;
  }
  const std::vector<StereoView>& views = pairs.views;
  set_joint_refinement(options_in.refine_intrinsics, !low_own, !high_own, &options);
  options.huber_px = options_in.huber_px;
  if (!options_in.stereo_calib_prior.empty()) {
    options.order_prior = read_stereo_calib(options_in.stereo_calib_prior).high_from_low;
  }
  StereoCalibrationRun run{calibrate_stereo(*low_cam, *high_cam, views, options,
                                            single_sensor_views(pairs, low, high, board)),
                           low_own, high_own};
  const StereoCalibrationReport& report = run.report;
  if (!options_in.refuse_implausible) return run;
  for (const std::string& why :
       {implausible_stereo_calibration(report), swapped_sensors_reason(report.rig)}) {
    if (!why.empty()) throw EstimationError(why + "; no " + options_in.out + " written");
  }
  return run;
}

void run_stereo_calibrate_command(StereoCalibrateCommandOptions o, const std::atomic<bool>& stop) {
  std::optional<UnifiedCamera<double>> low_cam, high_cam;
  const bool listed = !o.low.empty();  // else the realtime replay of a stereo sequence
  if (!o.calib_low.empty()) {
    low_cam = read_calibration_file(o.calib_low);
    check_calibration_image_size(o.calib_low, listed ? std::filesystem::path(o.low.front())
                                                     : o.sequence->frames.front().low);
  }
  if (!o.calib_high.empty()) {
    high_cam = read_calibration_file(o.calib_high);
    check_calibration_image_size(o.calib_high, listed ? std::filesystem::path(o.high.front())
                                                      : o.sequence->frames.front().high);
  }
  ProgressLine progress("stereo-calibrate", static_cast<std::int64_t>(o.low.size()), "pairs",
                        !o.quiet && !o.realtime);
  BoardDetectionOptions detection;
  detection.mirror_reflection = !o.calibration.no_mirror;
  const BoardPairs pairs =
      o.realtime ? detect_board_pairs_realtime(*o.sequence, o.board, low_cam, high_cam, o.low,
                                               o.high, o.quiet, detection, stop)
                 : detect_board_pairs({o.low.begin(), o.low.end()}, {o.high.begin(), o.high.end()},
                                      o.board, low_cam, high_cam, detection,
                                      [&progress] { progress.step(); });
  progress.finish();
  for (const std::string& why : pairs.skipped) std::cerr << "stereo-calibrate: " << why << "\n";
  const StereoCalibrationRun calibrated =
      calibrate_stereo_pairs(pairs, o.low, o.high, o.board, low_cam, high_cam, o.calibration);
  const StereoCalibrationReport& report = calibrated.report;
  const std::string& out = o.calibration.out;
  write_stereo_calib(out, report.rig, &report);
  std::cout << report.brief() << " (" << pairs.views.size() << " of " << o.low.size()
            << " pairs)\nwrote " << out << "\n";
  if (!o.report.empty()) {
    write_stereo_calibrate_report(o.report, pairs, calibrated,
                                  {o.low, o.high, o.calib_low, o.calib_high, out});
    std::cout << "wrote " << o.report << "/report.html\n";
  }
}

}  // namespace omni3d::pipelines
