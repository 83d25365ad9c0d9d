// Boards found per real image set (tests/data/realdata, README there): our detector beside
// OpenCV's cv::findChessboardCorners (adaptive threshold + normalisation, cornerSubPix 5 x 5, as
// the README's peer figures) and cv::findChessboardCornersSB (normalise, exhaustive, accuracy), on
// the raw images; their union; and the calibration rms through our solver with our corners and
// with findChessboardCorners' on the same views. Not a test (no truth): a measuring tool.
//
//   build/tests/bench/realdata_detect [--threads 2] [--set MiniOmni] [--dir tests/data/realdata]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "omni3d/board/board_detect.h"
#include "omni3d/board/detect_images.h"
#include "omni3d/board/mirror_circle.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;
using Corners = std::vector<Eigen::Vector2d>;

struct RealSet {
  std::string prefix;
  BoardSpec board;
};

// tests/data/realdata/README.md.
const std::vector<RealSet> kSets = {
    {"MiniOmni", {11, 7, 0.03}}, {"KaidanOmni", {11, 7, 0.03}}, {"VMRImage", {7, 6, 0.03}}};

struct ImageResult {
  std::string name;
  std::optional<Corners> ours, opencv, opencv_sb;
  std::optional<MirrorCircle> circle;
  double ours_seconds = 0, opencv_seconds = 0, opencv_sb_seconds = 0;
  std::string reason;
  int width = 0, height = 0;
};

std::vector<fs::path> set_images(const fs::path& dir, const std::string& prefix) {
  std::vector<fs::path> images;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && e.path().extension() == ".jpg") images.push_back(e.path());
  }
  std::sort(images.begin(), images.end());
  return images;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CPU seconds of the calling thread (the machine may be loaded: wall times say little).
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// OpenCV's corners in BoardSpec order (order_board_corners: the raw image is mirrored).
Corners in_board_order(const cv::Mat& gray, const BoardSpec& board,
                       const std::vector<cv::Point2f>& found) {
  Corners corners;
  for (const cv::Point2f& p : found) corners.emplace_back(p.x, p.y);
  order_board_corners(gray, board, true, &corners);
  return corners;
}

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

  double start = thread_cpu_seconds();
  const BoardDetection d = BoardDetector(board, {}).detect(image);
  r.ours_seconds = thread_cpu_seconds() - start;
  if (d.found) r.ours = d.corners_px;
  r.reason = d.reason;
  r.circle = d.circle;

  start = thread_cpu_seconds();
  std::vector<cv::Point2f> found;
  if (cv::findChessboardCorners(gray8, size, found,
                                cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    cv::cornerSubPix(gray8, found, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
    r.opencv = in_board_order(gray, board, found);
  }
  r.opencv_seconds = thread_cpu_seconds() - start;

  start = thread_cpu_seconds();
  if (cv::findChessboardCornersSB(
          gray8, size, found,
          cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY)) {
    r.opencv_sb = in_board_order(gray, board, found);
  }
  r.opencv_sb_seconds = thread_cpu_seconds() - start;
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

void run_set(const fs::path& dir, const RealSet& set, int threads) {
  const std::vector<fs::path> images = set_images(dir, set.prefix);
  if (images.empty()) return;
  std::vector<ImageResult> results(images.size());
  const auto start = std::chrono::steady_clock::now();
  for_each_image_in_parallel(images.size(), threads,
                             [&](size_t i) { results[i] = measure(images[i], set.board); });
  const double wall = seconds_since(start);
  int ours = 0, opencv = 0, sb = 0, either = 0;
  double ours_s = 0, opencv_s = 0, sb_s = 0;
  std::vector<double> cu, cv;
  std::vector<CalibrationView> ours_views, common_ours, common_opencv;
  for (const ImageResult& r : results) {
    ours += r.ours.has_value();
    opencv += r.opencv.has_value();
    sb += r.opencv_sb.has_value();
    either += r.ours || r.opencv || r.opencv_sb;
    ours_s += r.ours_seconds;
    opencv_s += r.opencv_seconds;
    sb_s += r.opencv_sb_seconds;
    if (r.circle) {
      cu.push_back(r.circle->centre.x());
      cv.push_back(r.circle->centre.y());
    }
    if (r.ours) ours_views.push_back({r.name, *r.ours});
    if (r.ours && r.opencv) {
      common_ours.push_back({r.name, *r.ours});
      common_opencv.push_back({r.name, *r.opencv});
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
      set.prefix.c_str(), set.board.cols, set.board.rows, ours, images.size(), opencv, sb, either,
      ours_s / images.size(), opencv_s / images.size(), sb_s / images.size(), wall, threads);
  int used = 0;
  const double rms_ours = calibration_rms(ours_views, set.board, pp, &used);
  std::printf("  calibration with our corners: rms %.3f px (%d views used of %zu)\n", rms_ours,
              used, ours_views.size());
  const double common_a = calibration_rms(common_ours, set.board, pp, &used);
  int used_b = 0;
  const double common_b = calibration_rms(common_opencv, set.board, pp, &used_b);
  std::printf(
      "  same %zu views: rms with our corners %.3f px (%d used), with findChessboardCorners' "
      "%.3f px (%d used)\n",
      common_ours.size(), common_a, used, common_b, used_b);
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
  for (const omni3d::RealSet& set : omni3d::kSets) {
    if (only.empty() || only == set.prefix) omni3d::run_set(dir / "ocamcalib", set, threads);
  }
  return 0;
}
