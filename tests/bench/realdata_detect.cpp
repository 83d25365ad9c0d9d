// Boards found per real image set (tests/data/realdata, README there): our detector beside
// OpenCV's cv::findChessboardCorners (adaptive threshold + normalisation, cornerSubPix 5 x 5, as
// the README's peer figures) and cv::findChessboardCornersSB (normalise, exhaustive, accuracy), on
// the raw images; their union; the calibration rms through our solver with our corners and with
// OpenCV's on the same views (our grid refined by cornerSubPix 5 x 5 instead; SB's corners;
// findChessboardCorners + cornerSubPix), and the time of what `omni3d calibrate` runs. Ends with
// a Markdown table (docs/realdata.md). Not a test (no truth): a measuring tool.
//
//   build/tests/bench/realdata_detect [--threads 2] [--set MiniOmni] [--dir tests/data/realdata]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "omni3d/board/board_detect.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/calib/detect_images.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/stopwatch.h"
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
  std::string reason;
  int width = 0, height = 0;
};

ImageResult measure(const fs::path& file, const BoardSpec& board) {
  ImageResult r;
  r.name = file.filename().string();
  const cv::Mat image = read_image(file);
  r.width = image.cols;
  r.height = image.rows;
  const cv::Mat gray = to_gray_float(image);
  cv::Mat gray8;
  gray.convertTo(gray8, CV_8U, 255.0);
  const cv::Size size(board.cols, board.rows);

  // CPU seconds of this thread (the machine may be loaded: wall times say little).
  Stopwatch cpu(Stopwatch::kThreadCpu);
  const BoardDetection d = BoardDetector(board, {}).detect(image);
  r.ours_seconds = cpu.lap();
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
  r.circle = d.circle;

  cpu.lap();
  std::vector<cv::Point2f> found;
  if (cv::findChessboardCorners(gray8, size, found,
                                cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    cv::cornerSubPix(gray8, found, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
    r.opencv = in_board_order(gray, board, found);
  }
  r.opencv_seconds = cpu.lap();

  if (cv::findChessboardCornersSB(
          gray8, size, found,
          cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY)) {
    r.opencv_sb = in_board_order(gray, board, found);
  }
  r.opencv_sb_seconds = cpu.lap();
  return r;
}

// Our solver on the given views; rms, or -1 when it cannot calibrate.
double calibration_rms(const std::vector<CalibrationView>& views, const BoardSpec& board,
                       const Eigen::Vector2d& principal_point, int* used) {
  *used = 0;
  if (views.size() < 2) return -1;
  CalibrationOptions options;
  options.init.principal_point = principal_point;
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
  double calibrate_seconds = 0;  // detect_boards_in_images + calibrate: what omni3d calibrate runs
};

// Calibration rms of two corner sets on the views where both exist.
void common_rms(const std::vector<ImageResult>& results, const BoardSpec& board,
                const Eigen::Vector2d& pp, std::optional<Corners> ImageResult::*other, int* count,
                double* rms_ours, double* rms_other) {
  std::vector<CalibrationView> a, b;
  for (const ImageResult& r : results) {
    if (!r.ours || !(r.*other)) continue;
    a.push_back({r.name, *r.ours});
    b.push_back({r.name, *(r.*other)});
  }
  *count = static_cast<int>(a.size());
  int used = 0;
  *rms_ours = calibration_rms(a, board, pp, &used);
  *rms_other = calibration_rms(b, board, pp, &used);
}

SetFigures run_set(const fs::path& dir, const RealSet& set, int threads) {
  SetFigures f;
  f.name = set.prefix;
  const std::vector<fs::path> images = real_set_images(dir, set.prefix);
  f.images = images.size();
  if (images.empty()) return f;
  std::vector<ImageResult> results(images.size());
  Stopwatch wall_clock;
  for_each_image_in_parallel(images.size(), threads,
                             [&](size_t i) { results[i] = measure(images[i], set.board); });
  const double wall = wall_clock.lap();
  double ours_s = 0, opencv_s = 0, sb_s = 0;
  std::vector<double> cu, cv;
  std::vector<CalibrationView> ours_views, ours_subpix_views;
  for (const ImageResult& r : results) {
    f.ours += r.ours.has_value();
    f.opencv += r.opencv.has_value();
    f.sb += r.opencv_sb.has_value();
    f.either += r.ours || r.opencv || r.opencv_sb;
    ours_s += r.ours_seconds;
    opencv_s += r.opencv_seconds;
    sb_s += r.opencv_sb_seconds;
    if (r.circle) {
      cu.push_back(r.circle->centre.x());
      cv.push_back(r.circle->centre.y());
    }
    if (r.ours) {
      ours_views.push_back({r.name, *r.ours});
      ours_subpix_views.push_back({r.name, *r.ours_subpix});
    }
    std::printf("  %-18s ours %s (%.2f s)  findChessboardCorners %s (%.2f s)  SB %s (%.2f s)%s%s\n",
                r.name.c_str(), r.ours ? "yes" : "no ", r.ours_seconds, r.opencv ? "yes" : "no ",
                r.opencv_seconds, r.opencv_sb ? "yes" : "no ", r.opencv_sb_seconds,
                r.ours ? "" : "  ", r.ours ? "" : r.reason.substr(0, 90).c_str());
  }
  // As detect_boards_in_images: the median mirror-circle centre, else the image centre.
  Eigen::Vector2d pp((results[0].width - 1) / 2.0, (results[0].height - 1) / 2.0);
  if (!cu.empty()) {
    std::nth_element(cu.begin(), cu.begin() + cu.size() / 2, cu.end());
    std::nth_element(cv.begin(), cv.begin() + cv.size() / 2, cv.end());
    pp = Eigen::Vector2d(cu[cu.size() / 2], cv[cv.size() / 2]);
  }
  std::printf(
      "%s (%dx%d): boards found ours %d/%zu, findChessboardCorners %d, findChessboardCornersSB "
      "%d, union %d; CPU s per image ours %.2f, findChessboardCorners %.2f, SB %.2f; wall %.1f s "
      "on %d threads\n",
      set.prefix.c_str(), set.board.cols, set.board.rows, f.ours, images.size(), f.opencv, f.sb,
      f.either, ours_s / images.size(), opencv_s / images.size(), sb_s / images.size(), wall,
      threads);
  int used = 0;
  f.rms_ours = calibration_rms(ours_views, set.board, pp, &used);
  f.rms_ours_subpix = calibration_rms(ours_subpix_views, set.board, pp, &used);
  common_rms(results, set.board, pp, &ImageResult::opencv_sb, &f.common_sb, &f.rms_common_sb_ours,
             &f.rms_common_sb);
  common_rms(results, set.board, pp, &ImageResult::opencv, &f.common_fcc, &f.rms_common_fcc_ours,
             &f.rms_common_fcc);
  // What omni3d calibrate --images ... --threads N runs, timed on its own.
  Stopwatch calibrate_clock;
  try {
    const CornersFile corners = detect_boards_in_images(images, set.board, {}, threads);
    CalibrationOptions options;
    options.init.principal_point = *corners.principal_point;
    options.threads = threads;
    calibrate(corners.views, set.board, options);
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

}  // namespace
}  // namespace omni3d

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a line at a time: the sets take minutes
  std::filesystem::path dir = std::filesystem::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata";
  int threads = 2;
  std::string only;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--set")) only = argv[i + 1];
    if (!std::strcmp(argv[i], "--dir")) dir = argv[i + 1];
  }
  std::vector<omni3d::SetFigures> figures;
  for (const omni3d::RealSet& set : omni3d::kRealSets) {
    if (only.empty() || only == set.prefix) {
      figures.push_back(omni3d::run_set(dir / "ocamcalib", set, threads));
    }
  }
  omni3d::print_table(figures, threads);
  return 0;
}
