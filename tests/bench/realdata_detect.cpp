// Boards found per real image set (tests/data/realdata, README there: the catadioptric sets and,
// without a mirror, the fisheye ones) and per set of renders (tests/board/synthetic_image.h): our
// detector beside OpenCV's cv::findChessboardCorners (adaptive threshold + normalisation,
// cornerSubPix 5 x 5, as the README's peer figures) and cv::findChessboardCornersSB (normalise,
// exhaustive, accuracy), on the raw images, in one process, CPU seconds of each per image; their
// union; with --absent, each set again searched for a board that is not in it (a wrong --board:
// two more columns and one more row than the set's; --absent 2: that alone). OpenCV runs on the
// calling thread (cv::setNumThreads(0)), so the thread CPU times count all of each detector's
// work. fCC's time includes the conversion its user makes of the image as read (the input our
// detector gets) to one 8-bit channel, which cornerSubPix needs: cv::cvtColor of a colour image,
// convertTo of a float render (user_gray8); fCC itself still runs on the gray image made from our
// to_gray_float outside the timing, so what it finds is unchanged (--fcc-conversion 0: the
// conversion not timed, the rule before issue 26's classicfast). Without --detect-only, also the
// calibration rms through our solver with our corners and with OpenCV's on the same views (our
// grid refined by cornerSubPix 5 x 5 instead; SB's corners; findChessboardCorners +
// cornerSubPix), and the time of what `omni3d calibrate` runs. Ends with Markdown tables
// (docs/realdata.md). Not a test (no truth): a measuring tool.
//
//   build/tests/bench/realdata_detect [--threads 2] [--set MiniOmni] [--dir tests/data/realdata]
//                                     [--detect-only 1] [--absent 1|2] [--renders 6]
//                                     [--opencv 0 (ours alone, to profile it)]
//                                     [--classic-through-mirror 0|1]
//                                     [--fcc-conversion 0|1 (fCC's time includes the conversion
//                                      of the image as read to 8-bit gray; default 1)]
//                                     [--fit 1280x1024 (each image resized to fit, aspect kept;
//                                      no calibration then: the files are not the images)]
//                                     [--repeat N (ours and fCC + cornerSubPix each timed as the
//                                      minimum over N runs on the image, taking turns: a view of
//                                      2-3 ms is otherwise within the load's noise; SB runs once)]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "../board/synthetic.h"
#include "../board/synthetic_image.h"
#include "omni3d/board/board_detect.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/calib/view_checks.h"
#include "omni3d/features/stereo_front_end.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/stopwatch.h"
#include "omni3d/pipelines/detect_images.h"
#include "real_sets.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;
using Corners = std::vector<Eigen::Vector2d>;

struct ImageResult {
  std::string name;
  std::optional<Corners> ours, opencv, opencv_sb;
  std::optional<Corners> ours_subpix;  // our grid refined by cv::cornerSubPix 5 x 5 instead
  std::optional<MirrorCircle> circle;
  double ours_seconds = 0, opencv_seconds = 0, opencv_sb_seconds = 0;
  double opencv_conversion_seconds = 0;  // user_gray8's, within opencv_seconds
  std::string reason, method;
  int width = 0, height = 0;
};

// --opencv 0 (profiling ours alone: perf record -g): OpenCV's detectors are not run.
bool g_run_opencv = true;
// --classic-through-mirror 0|1: BoardDetectionOptions::classic_through_mirror (default: the
// option's own default).
int g_classic_through_mirror = -1;
// --fcc-conversion 0|1: whether fCC's time includes user_gray8 (default 1).
bool g_time_fcc_conversion = true;
// --repeat N: ours and fCC's CPU per image the minimum over N runs (the same input each time, the
// same result: every detector here is deterministic).
int g_repeat = 1;

BoardDetectionOptions detection_options(bool mirror) {
  BoardDetectionOptions options;
  options.mirror_reflection = mirror;
  if (g_classic_through_mirror >= 0) options.classic_through_mirror = g_classic_through_mirror != 0;
  return options;
}

// What a user of findChessboardCorners + cornerSubPix does to the image as read: one 8-bit
// channel (cornerSubPix takes one channel; fCC 8-bit images).
cv::Mat user_gray8(const cv::Mat& image) {
  cv::Mat gray = image;
  if (image.channels() == 3) cv::cvtColor(image, gray, cv::COLOR_RGB2GRAY);
  if (image.channels() == 4) cv::cvtColor(image, gray, cv::COLOR_RGBA2GRAY);
  if (gray.depth() == CV_8U) return gray;
  cv::Mat out;
  gray.convertTo(out, CV_8U, gray.depth() == CV_16U ? 1.0 / 257 : 255.0);
  return out;
}

// Run `run` of fCC (its user's conversion to 8-bit gray when timed, findChessboardCorners and
// cornerSubPix) on the image: its grid in r->opencv, its CPU the minimum so far in
// r->opencv_seconds.
void time_fcc(const cv::Mat& image, const cv::Mat& gray, const cv::Mat& gray8,
              const BoardSpec& board, bool mirror, int run, std::vector<cv::Point2f>* found,
              ImageResult* r) {
  Stopwatch cpu(Stopwatch::kThreadCpu);
  double conversion = 0;
  if (g_time_fcc_conversion) {
    const cv::Mat user_gray = user_gray8(image);
    conversion = cpu.lap();
  }
  found->clear();
  r->opencv.reset();
  if (cv::findChessboardCorners(gray8, cv::Size(board.cols, board.rows), *found,
                                cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    cv::cornerSubPix(gray8, *found, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
    r->opencv = in_board_order(gray, board, *found, mirror);
  }
  const double seconds = cpu.lap() + conversion;
  if (run == 0 || seconds < r->opencv_seconds) {
    r->opencv_seconds = seconds;
    r->opencv_conversion_seconds = conversion;
  }
}

ImageResult measure(const std::string& name, const cv::Mat& image, const BoardSpec& board,
                    bool mirror) {
  ImageResult r;
  r.name = name;
  r.width = image.cols;
  r.height = image.rows;
  const cv::Mat gray = to_gray_float(image);
  cv::Mat gray8;
  gray.convertTo(gray8, CV_8U, 255.0);
  const cv::Size size(board.cols, board.rows);

  // CPU seconds of this thread (the machine may be loaded: wall times say little), the minimum
  // over g_repeat runs. Ours and fCC take turns, one run each, so that a slow spell of the
  // machine (another process on the other core, its memory traffic) falls on both alike: run
  // one after the other, 20 of ours then 20 of fCC's, the worst view's ratio moved by up to 0.7
  // between two runs under load (Fisheye1_9 1.38 / 2.09, --repeat 20).
  Stopwatch cpu(Stopwatch::kThreadCpu);
  BoardDetection d;
  std::vector<cv::Point2f> found;
  for (int run = 0; run < g_repeat; ++run) {
    cpu.lap();
    d = BoardDetector(board, detection_options(mirror)).detect(image);
    const double seconds = cpu.lap();
    r.ours_seconds = run == 0 ? seconds : std::min(r.ours_seconds, seconds);
    if (g_run_opencv) time_fcc(image, gray, gray8, board, mirror, run, &found, &r);
  }
  if (d.found) {
    r.ours = d.corners_px;
    std::vector<cv::Point2f> grid;
    for (const Eigen::Vector2d& p : d.corners_px) grid.emplace_back(p.x(), p.y());
    cv::cornerSubPix(gray8, grid, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
    r.ours_subpix.emplace();
    for (const cv::Point2f& p : grid) r.ours_subpix->emplace_back(p.x, p.y);
  }
  r.reason = d.reason;
  r.method = d.method;
  r.circle = d.circle;

  if (!g_run_opencv) return r;
  cpu.lap();
  if (cv::findChessboardCornersSB(
          gray8, size, found,
          cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY)) {
    r.opencv_sb = in_board_order(gray, board, found, mirror);
  }
  r.opencv_sb_seconds = cpu.lap();
  return r;
}

// Our solver on the given views; rms, or -1 when it cannot calibrate.
double calibration_rms(const std::vector<CalibrationView>& views, const BoardSpec& board,
                       const Eigen::Vector2d& principal_point, int* used, bool mirror = true) {
  *used = 0;
  if (views.size() < 2) return -1;
  CalibrationOptions options;
  options.init.principal_point = principal_point;
  options.init.mirror_reflection = mirror;
  options.compute_covariance = false;
  try {
    const CalibrationReport report = calibrate(views, board, options);
    *used = static_cast<int>(report.views.size());
    return report.rms_px;
  } catch (const EstimationError& e) {
    std::printf("    calibration failed: %s\n", e.what());
    return -1;
  }
}

// One set's figures, for the table at the end.
struct SetFigures {
  std::string name;
  size_t images = 0;
  int ours = 0, opencv = 0, sb = 0, either = 0;
  double rms_ours = -1, rms_ours_subpix = -1;  // every view we found: our corners, cornerSubPix's
  int common_sb = 0, common_fcc = 0;           // views found by us and by SB / by fCC
  double rms_common_sb_ours = -1, rms_common_sb = -1, rms_common_fcc_ours = -1, rms_common_fcc = -1;
  double calibrate_seconds =
      0;  // pipelines::detect_boards_in_images + calibrate: what omni3d calibrate runs
  int width = 0, height = 0;
  double ours_cpu = 0, fcc_cpu = 0, sb_cpu = 0;  // CPU seconds per image
  int missed = 0;  // views findChessboardCorners or findChessboardCornersSB finds and we do not
  // On the views findChessboardCorners finds: our CPU over its (fCC + cornerSubPix), in all and
  // at the worst view.
  double fcc_views_ratio = -1, worst_view_ratio = -1;
};

// An image of a set: its name, the file (empty for a render) and its pixels.
struct Input {
  std::string name;
  fs::path file;
  cv::Mat image;
};

// Calibration rms of two corner sets on the views where both exist.
void common_rms(const std::vector<ImageResult>& results, const BoardSpec& board,
                const Eigen::Vector2d& pp, std::optional<Corners> ImageResult::*other, int* count,
                double* rms_ours, double* rms_other, bool mirror) {
  std::vector<CalibrationView> a, b;
  for (const ImageResult& r : results) {
    if (!r.ours || !(r.*other)) continue;
    a.push_back({r.name, *r.ours});
    b.push_back({r.name, *(r.*other)});
  }
  *count = static_cast<int>(a.size());
  int used = 0;
  *rms_ours = calibration_rms(a, board, pp, &used, mirror);
  *rms_other = calibration_rms(b, board, pp, &used, mirror);
}

// Two decimals: the views of goal (a) are timed to 0.1 ms (of 1-3 ms for fCC), the ratio to 2x.
std::string ratio_cell(double ratio) {
  if (ratio < 0) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", ratio);
  return text;
}

// The detection figures of one set (recall, CPU per image, ratios), one line per image.
void detection_figures(const std::vector<ImageResult>& results, SetFigures* f) {
  double fcc_views_ours = 0, fcc_views_fcc = 0;
  for (const ImageResult& r : results) {
    f->ours += r.ours.has_value();
    f->opencv += r.opencv.has_value();
    f->sb += r.opencv_sb.has_value();
    f->either += r.ours || r.opencv || r.opencv_sb;
    f->missed += !r.ours && (r.opencv || r.opencv_sb);
    f->ours_cpu += r.ours_seconds / static_cast<double>(results.size());
    f->fcc_cpu += r.opencv_seconds / static_cast<double>(results.size());
    f->sb_cpu += r.opencv_sb_seconds / static_cast<double>(results.size());
    if (r.opencv) {
      fcc_views_ours += r.ours_seconds;
      fcc_views_fcc += r.opencv_seconds;
      f->worst_view_ratio =
          std::max(f->worst_view_ratio, r.ours_seconds / std::max(1e-6, r.opencv_seconds));
    }
    // 0.1 ms: the views of goal (a) take 1-10 ms; the ratio on the views fCC finds.
    std::printf(
        "  %-18s ours %s (%.4f s)  findChessboardCorners %s (%.4f s)  SB %s (%.4f s)  %s  %s\n",
        r.name.c_str(), r.ours ? "yes" : "no ", r.ours_seconds, r.opencv ? "yes" : "no ",
        r.opencv_seconds, r.opencv_sb ? "yes" : "no ", r.opencv_sb_seconds,
        r.opencv ? ("ratio " + ratio_cell(r.ours_seconds / r.opencv_seconds)).c_str() : "-",
        r.ours ? r.method.c_str() : r.reason.substr(0, 90).c_str());
  }
  if (fcc_views_fcc > 0) f->fcc_views_ratio = fcc_views_ours / fcc_views_fcc;
  f->width = results.empty() ? 0 : results[0].width;
  f->height = results.empty() ? 0 : results[0].height;
}

SetFigures run_set(const std::string& name, const std::vector<Input>& inputs,
                   const BoardSpec& board, bool mirror, int threads, bool detect_only) {
  SetFigures f;
  f.name = name;
  f.images = inputs.size();
  if (inputs.empty()) return f;
  std::vector<ImageResult> results(inputs.size());
  Stopwatch wall_clock;
  for_each_image_in_parallel(inputs.size(), threads, [&](size_t i) {
    results[i] = measure(inputs[i].name, inputs[i].image, board, mirror);
  });
  const double wall = wall_clock.lap();
  detection_figures(results, &f);
  std::printf(
      "%s (%dx%d): boards found ours %d/%zu, findChessboardCorners %d, findChessboardCornersSB "
      "%d, union %d; CPU s per image ours %.4f, findChessboardCorners %.4f, SB %.4f; wall %.1f s "
      "on %d threads\n",
      name.c_str(), board.cols, board.rows, f.ours, inputs.size(), f.opencv, f.sb, f.either,
      f.ours_cpu, f.fcc_cpu, f.sb_cpu, wall, threads);
  if (detect_only || inputs[0].file.empty()) return f;
  std::vector<CalibrationView> ours_views, ours_subpix_views;
  std::vector<std::optional<MirrorCircle>> circles;
  for (const ImageResult& r : results) {
    circles.push_back(pipelines::image_circle(r.circle, inputs[circles.size()].image,
                                              circles.size(), detection_options(mirror)));
    if (r.ours) {
      ours_views.push_back({r.name, *r.ours});
      ours_subpix_views.push_back({r.name, *r.ours_subpix});
    }
  }
  // As pipelines::detect_boards_in_images: the set's mirror circle's centre, else the image centre.
  const std::optional<MirrorCircle> circle = pipelines::set_mirror_circle(circles);
  const Eigen::Vector2d pp =
      circle ? circle->centre
             : Eigen::Vector2d((results[0].width - 1) / 2.0, (results[0].height - 1) / 2.0);
  int used = 0;
  f.rms_ours = calibration_rms(ours_views, board, pp, &used, mirror);
  f.rms_ours_subpix = calibration_rms(ours_subpix_views, board, pp, &used, mirror);
  common_rms(results, board, pp, &ImageResult::opencv_sb, &f.common_sb, &f.rms_common_sb_ours,
             &f.rms_common_sb, mirror);
  common_rms(results, board, pp, &ImageResult::opencv, &f.common_fcc, &f.rms_common_fcc_ours,
             &f.rms_common_fcc, mirror);
  // What omni3d calibrate --images ... --threads N runs, timed on its own.
  Stopwatch calibrate_clock;
  try {
    std::vector<fs::path> images;
    for (const Input& in : inputs) images.push_back(in.file);
    const pipelines::CornersFile corners =
        pipelines::detect_boards_in_images(images, board, detection_options(mirror), threads);
    CalibrationOptions options;
    options.init.principal_point = *corners.principal_point;
    options.init.mirror_reflection = mirror;
    options.threads = threads;
    calibrate(corners.views, board, options);
  } catch (const EstimationError& e) {
    std::printf("    omni3d calibrate failed: %s\n", e.what());
  }
  f.calibrate_seconds = calibrate_clock.lap();
  return f;
}

std::string rms_cell(double rms) {
  if (rms < 0) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", rms);
  return text;
}

void print_table(const std::vector<SetFigures>& sets, int threads) {
  std::printf(
      "\n| set | boards: ours | findChessboardCorners | findChessboardCornersSB | union | rms, "
      "our views: ours / cornerSubPix 5x5 of our grid (px) | views with SB: n, ours / SB's (px) | "
      "views with fCC: n, ours / fCC + cornerSubPix (px) | detect + calibrate, %d threads (s) "
      "|\n|---|---|---|---|---|---|---|---|---|\n",
      threads);
  for (const SetFigures& f : sets) {
    std::printf("| %s | %d / %zu | %d | %d | %d | %s / %s | %d: %s / %s | %d: %s / %s | %.1f |\n",
                f.name.c_str(), f.ours, f.images, f.opencv, f.sb, f.either,
                rms_cell(f.rms_ours).c_str(), rms_cell(f.rms_ours_subpix).c_str(), f.common_sb,
                rms_cell(f.rms_common_sb_ours).c_str(), rms_cell(f.rms_common_sb).c_str(),
                f.common_fcc, rms_cell(f.rms_common_fcc_ours).c_str(),
                rms_cell(f.rms_common_fcc).c_str(), f.calibrate_seconds);
  }
}

// Recall and CPU per image of the three detectors (issue 26's goals: ours at most 2x fCC +
// cornerSubPix where fCC finds the board, at most SB on the catadioptric sets, the union found).
void print_speed_table(const std::vector<SetFigures>& sets) {
  std::printf(
      "\n| set | size | boards: ours / fCC / SB / union (missed) | CPU s per image: ours / fCC + "
      "cornerSubPix / SB | views fCC finds: ours / fCC CPU, all (worst view) |\n"
      "|---|---|---|---|---|\n");
  for (const SetFigures& f : sets) {
    std::printf("| %s | %dx%d | %d / %d / %d / %d of %zu (%d) | %.4f / %.4f / %.4f | %s (%s) |\n",
                f.name.c_str(), f.width, f.height, f.ours, f.opencv, f.sb, f.either, f.images,
                f.missed, f.ours_cpu, f.fcc_cpu, f.sb_cpu, ratio_cell(f.fcc_views_ratio).c_str(),
                ratio_cell(f.worst_view_ratio).c_str());
  }
}

// --fit WxH: each image resized (cv::INTER_LINEAR, its aspect kept) to the largest size within
// W x H, so that sets of other sizes are timed at one size (issue 26's goal is per 1280 x 1024
// image). 0 x 0: as read.
cv::Size g_fit(0, 0);

cv::Mat fitted(const cv::Mat& image) {
  if (g_fit.area() == 0) return image;
  const double scale = std::min(static_cast<double>(g_fit.width) / image.cols,
                                static_cast<double>(g_fit.height) / image.rows);
  cv::Mat out;
  cv::resize(image, out,
             cv::Size(static_cast<int>(std::lround(scale * image.cols)),
                      static_cast<int>(std::lround(scale * image.rows))),
             0, 0, cv::INTER_LINEAR);
  return out;
}

std::vector<Input> file_inputs(const fs::path& dir, const std::string& prefix) {
  std::vector<Input> inputs;
  for (const fs::path& file : real_set_images(dir, prefix)) {
    inputs.push_back(
        {file.filename().string(), g_fit.area() ? fs::path() : file, fitted(read_image(file))});
  }
  return inputs;
}

// `count` renders of a 9x6 board through the paper-like model (as detect_bench: 1024 x 1024,
// blur 0.8 px, noise 0.01), random visible poses.
std::vector<Input> render_inputs(int count, const BoardSpec& board) {
  UnifiedCamera<double> camera = UnifiedCamera<double>::ideal(0.9612, 347.6, -347.6, 511.5, 511.5);
  camera.params()[UnifiedCamera<double>::kK1] = -0.02;
  constexpr double kRimZs = -0.3;
  std::mt19937 rng(7);
  std::vector<Input> inputs;
  while (static_cast<int>(inputs.size()) < count) {
    const Rigid3d pose = testing::random_board_pose(rng, board, -0.15, 0.45, 0.45, 0.8, 0.6);
    if (!testing::board_above_zs(pose, board, kRimZs + 0.05)) continue;
    const cv::Mat clean = testing::render_board_image(camera, board, pose, 1024, kRimZs);
    const unsigned seed = static_cast<unsigned>(inputs.size());
    inputs.push_back({"render" + std::to_string(inputs.size()),
                      {},
                      fitted(testing::degrade(clean, 0.8, 0.01, seed))});
  }
  return inputs;
}

// A board that is not in the set's images: two more columns and one more row.
BoardSpec absent_board(const BoardSpec& board) {
  return BoardSpec{board.cols + 2, board.rows + 1, board.square_m};
}

}  // namespace
}  // namespace omni3d

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a line at a time: the sets take minutes
  // glibc's heap kept for reuse, as omni3d does at its start (apps/main.cpp): without it a new
  // image buffer of a few MB costs its page faults again every time, for OpenCV's detectors as
  // for ours (both run in this process under the same setting).
  omni3d::keep_freed_memory_for_reuse();
  // OpenCV's own worker threads (TBB) would run parts of every detector on threads whose CPU
  // the per-image thread CPU times below do not count: none (OpenCV runs on the calling thread).
  cv::setNumThreads(0);
  std::filesystem::path dir = std::filesystem::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata";
  int threads = 2, renders = 6;
  bool detect_only = false;
  int absent = 0;  // 1: each set and its absent board; 2: the absent board alone
  std::string only, fit;
  // CLI11, as omni3d's own flags: an unknown flag or a bad value is an error naming it (a typo
  // once ran every set for minutes instead).
  CLI::App app{"Boards found per real image set, ours beside OpenCV's detectors (CPU s per image)"};
  app.add_option("--threads", threads, "worker threads (each image on one)")
      ->check(CLI::Range(1, 64));
  app.add_option("--set", only, "only this set (its file prefix, or renders)");
  app.add_option("--dir", dir, "the real sets' folder")->check(CLI::ExistingDirectory);
  app.add_option("--detect-only", detect_only, "1: detection only, no calibration");
  app.add_option("--absent", absent, "1: each set and its absent board; 2: the absent board alone")
      ->check(CLI::Range(0, 2));
  app.add_option("--renders", renders, "rendered views added as a set")->check(CLI::Range(0, 64));
  app.add_option("--opencv", omni3d::g_run_opencv, "0: OpenCV's detectors not run");
  app.add_option("--fcc-conversion", omni3d::g_time_fcc_conversion,
                 "1: fCC's time counts its user's conversion to 8-bit gray");
  app.add_option("--classic-through-mirror", omni3d::g_classic_through_mirror,
                 "the classic detector through a mirror (0/1)");
  app.add_option("--repeat", omni3d::g_repeat,
                 "ours and fCC timed as the minimum over this many runs per image")
      ->check(CLI::Range(1, 100));
  app.add_option("--fit", fit, "each image fitted into WxH first (e.g. 1280x1024)");
  CLI11_PARSE(app, argc, argv);
  if (!fit.empty() &&
      std::sscanf(fit.c_str(), "%dx%d", &omni3d::g_fit.width, &omni3d::g_fit.height) != 2) {
    std::fprintf(stderr, "--fit: expected WxH (e.g. 1280x1024), got '%s'\n", fit.c_str());
    return 2;
  }
  using omni3d::Input;
  std::vector<omni3d::SetFigures> figures;
  const auto run = [&](const std::string& name, const std::vector<Input>& inputs,
                       const omni3d::BoardSpec& board, bool mirror) {
    if (absent != 2) {
      figures.push_back(omni3d::run_set(name, inputs, board, mirror, threads, detect_only));
    }
    if (absent != 0) {
      figures.push_back(omni3d::run_set(name + " (absent board)", inputs,
                                        omni3d::absent_board(board), mirror, threads, true));
    }
  };
  std::vector<omni3d::RealSet> sets = omni3d::kRealSets;
  sets.insert(sets.end(), omni3d::kFisheyeSets.begin(), omni3d::kFisheyeSets.end());
  for (const omni3d::RealSet& set : sets) {
    if (only.empty() || only == set.prefix) {
      run(set.prefix, omni3d::file_inputs(dir / set.folder, set.prefix), set.board, set.mirror);
    }
  }
  if (renders > 0 && (only.empty() || only == "renders")) {
    const omni3d::BoardSpec board{9, 6, 0.04};
    run("renders", omni3d::render_inputs(renders, board), board, true);
  }
  if (!detect_only) omni3d::print_table(figures, threads);
  omni3d::print_speed_table(figures);
  return 0;
}
