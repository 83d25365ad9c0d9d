// The real fisheye sets (tests/data/realdata/fisheye, README there) calibrated without a mirror:
// OpenCV's corners (findChessboardCorners with adaptive threshold and normalisation, cornerSubPix
// 5 x 5) through cv::omnidir::calibrate and through omni3d's calibrate (mirror_reflection off),
// on the same views in the same run: views kept and rms of each. Writes each set's corners as a
// corners file (`omni3d calibrate --no-mirror --corners FILE`) when --corners-out is given. Not a
// test (no truth): a measuring tool.
//
//   build/tests/bench/fisheye_calib [--set Fisheye1] [--dir tests/data/realdata/fisheye]
//                                   [--corners-out DIR] [--radial-terms-all]
// --radial-terms-all: k1 and k2 estimated (as calibrate --radial-terms all, and as cv::omnidir
// does) instead of chosen by the information criterion.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/ccalib/omnidir.hpp>
#include <opencv2/imgproc.hpp>

#include "omni3d/board/board_detect.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/stopwatch.h"
#include "omni3d/pipelines/calib_files.h"
#include "real_sets.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;

const std::vector<RealSet> kFisheyeSets = {{"Fisheye1_", {8, 6, 0.03}},
                                           {"Fisheye190deg", {7, 6, 0.03}}};

// OpenCV's corners of every image where findChessboardCorners finds the board (BoardSpec order,
// not mirrored), and the image size.
pipelines::CornersFile opencv_corners(const std::vector<fs::path>& images, const BoardSpec& board,
                                      double* seconds) {
  pipelines::CornersFile out;
  Stopwatch cpu(Stopwatch::kThreadCpu);
  for (const fs::path& file : images) {
    const cv::Mat gray = to_gray_float(read_image(file));
    cv::Mat gray8;
    gray.convertTo(gray8, CV_8U, 255.0);
    out.image_width = gray.cols;
    out.image_height = gray.rows;
    std::vector<cv::Point2f> found;
    if (!cv::findChessboardCorners(gray8, cv::Size(board.cols, board.rows), found,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      out.rejected.push_back({file.filename().string(), "findChessboardCorners: no board"});
      continue;
    }
    cv::cornerSubPix(gray8, found, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
    std::vector<Eigen::Vector2d> corners;
    for (const cv::Point2f& p : found) corners.emplace_back(p.x, p.y);
    order_board_corners(gray, board, false, &corners);
    out.views.push_back({file.filename().string(), corners});
  }
  *seconds = cpu.lap();
  return out;
}

// cv::omnidir::calibrate on the views: rms, and the number of views it kept.
double omnidir_rms(const pipelines::CornersFile& corners, const BoardSpec& board, int* used) {
  std::vector<cv::Mat> object_points, image_points;
  const std::vector<Eigen::Vector3d> points = board.points();
  for (const CalibrationView& view : corners.views) {
    cv::Mat object(1, board.corner_count(), CV_64FC3), image(1, board.corner_count(), CV_64FC2);
    for (int k = 0; k < board.corner_count(); ++k) {
      object.at<cv::Vec3d>(0, k) = cv::Vec3d(points[k].x(), points[k].y(), 0);
      image.at<cv::Vec2d>(0, k) = cv::Vec2d(view.corners_px[k].x(), view.corners_px[k].y());
    }
    object_points.push_back(object);
    image_points.push_back(image);
  }
  cv::Mat K, xi, D, idx;
  std::vector<cv::Mat> rvecs, tvecs;
  *used = 0;
  try {
    const double rms = cv::omnidir::calibrate(
        object_points, image_points, cv::Size(corners.image_width, corners.image_height), K, xi, D,
        rvecs, tvecs, 0,
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-8), idx);
    *used = static_cast<int>(idx.total());
    // Its rms as ours is defined (sqrt of the mean squared corner error over every corner used).
    double sum = 0;
    int count = 0;
    for (size_t i = 0; i < idx.total(); ++i) {
      const int v = idx.at<int>(static_cast<int>(i));
      std::vector<cv::Vec2d> projected;
      cv::omnidir::projectPoints(object_points[v], projected, rvecs[i], tvecs[i], K,
                                 xi.at<double>(0), D);
      for (size_t k = 0; k < projected.size(); ++k) {
        const cv::Vec2d e = projected[k] - image_points[v].at<cv::Vec2d>(0, static_cast<int>(k));
        sum += e.dot(e);
        ++count;
      }
    }
    std::printf("    cv::omnidir: returned rms %.5f, rms over its corners %.5f px\n", rms,
                std::sqrt(sum / count));
    std::printf("    cv::omnidir: xi %.4f fx %.2f fy %.2f cx %.2f cy %.2f\n", xi.at<double>(0),
                K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2), K.at<double>(1, 2));
    return rms;
  } catch (const cv::Exception& e) {
    std::printf("    cv::omnidir::calibrate failed: %s\n", e.what());
    return -1;
  }
}

// omni3d's calibrate on the same views, as `omni3d calibrate --no-mirror --corners FILE` runs it.
double omni3d_rms(const pipelines::CornersFile& corners, const BoardSpec& board,
                  bool all_radial_terms, int* used) {
  CalibrationOptions options;
  options.select_radial_terms = !all_radial_terms;
  options.init.mirror_reflection = false;
  options.init.principal_point =
      Eigen::Vector2d((corners.image_width - 1) / 2.0, (corners.image_height - 1) / 2.0);
  options.compute_covariance = false;
  *used = 0;
  try {
    const CalibrationReport report = calibrate(corners.views, board, options);
    *used = static_cast<int>(report.views.size());
    const Eigen::Matrix<double, 11, 1>& p = report.camera.params();
    std::printf("    omni3d: xi %.4f gamma_u %.2f gamma_v %.2f u0 %.2f v0 %.2f k1 %.4f k2 %.4f\n",
                p[0], p[7], p[8], p[9], p[10], p[1], p[2]);
    for (const RadialModel& m : report.radial_models) {
      std::printf("      radial terms %s: rms %.4f px, BIC %.1f\n", m.terms.c_str(), m.rms_px,
                  m.bic);
    }
    std::printf("      initial rms %.3f px, %d iterations\n", report.initial_rms_px,
                report.iterations);
    for (const ViewResult& view : report.views) {
      std::printf("      %-22s rms %.3f px\n", view.name.c_str(), view.rms_px);
    }
    for (const RejectedView& r : report.rejected) {
      std::printf("      rejected %s: %s\n", r.name.c_str(), r.reason.c_str());
    }
    return report.rms_px;
  } catch (const EstimationError& e) {
    std::printf("    omni3d calibrate failed: %s\n", e.what());
    return -1;
  }
}

void run_set(const fs::path& dir, const RealSet& set, const fs::path& corners_out,
             bool all_radial_terms) {
  const std::string folder =
      set.prefix.back() == '_' ? set.prefix.substr(0, set.prefix.size() - 1) : set.prefix;
  const std::vector<fs::path> images = real_set_images(dir / folder, set.prefix);
  double seconds = 0;
  const pipelines::CornersFile corners = opencv_corners(images, set.board, &seconds);
  std::printf("%s (%dx%d): findChessboardCorners + cornerSubPix finds %zu / %zu (%.2f s CPU)\n",
              folder.c_str(), set.board.cols, set.board.rows, corners.views.size(), images.size(),
              seconds);
  if (!corners_out.empty()) {
    fs::create_directories(corners_out);
    pipelines::write_corners_file(corners_out / (folder + "_opencv_corners.yaml"), corners);
  }
  int cv_used = 0, ours_used = 0;
  const double cv_rms = omnidir_rms(corners, set.board, &cv_used);
  const double ours = omni3d_rms(corners, set.board, all_radial_terms, &ours_used);
  std::printf("| %s | %zu | cv::omnidir %d views, rms %.5f px | omni3d %d views, rms %.5f px |\n",
              folder.c_str(), corners.views.size(), cv_used, cv_rms, ours_used, ours);
}

}  // namespace
}  // namespace omni3d

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::filesystem::path dir =
      std::filesystem::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata/fisheye";
  std::filesystem::path corners_out;
  std::string only;
  bool all_radial_terms = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--radial-terms-all")) all_radial_terms = true;
  }
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--set")) only = argv[i + 1];
    if (!std::strcmp(argv[i], "--dir")) dir = argv[i + 1];
    if (!std::strcmp(argv[i], "--corners-out")) corners_out = argv[i + 1];
  }
  for (const omni3d::RealSet& set : omni3d::kFisheyeSets) {
    if (only.empty() || set.prefix.rfind(only, 0) == 0) {
      omni3d::run_set(dir, set, corners_out, all_radial_terms);
    }
  }
  return 0;
}
