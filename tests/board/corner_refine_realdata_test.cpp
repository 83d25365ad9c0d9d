// Corner refinement on real catadioptric images (tests/data/realdata, README there: OCamCalib's
// VMRImage set, 10 views of a 7 x 6 board, 1024 x 768 JPEG). No truth: on the same views, from
// the same starts (cv::findChessboardCorners in the raw image), the calibration rms through our
// solver with our corners must be no worse than with OpenCV's cv::cornerSubPix 5 x 5 corners.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "omni3d/board/board_detect.h"
#include "omni3d/board/corner_refine.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata/ocamcalib";
constexpr BoardSpec kBoard{7, 6, 0.03};

struct View {
  std::string name;
  cv::Mat gray;                         // float, to_gray_float
  std::vector<Eigen::Vector2d> start;   // findChessboardCorners, BoardSpec order
  std::vector<Eigen::Vector2d> opencv;  // + cv::cornerSubPix 5 x 5
  MirrorCircle circle;
};

std::vector<Eigen::Vector2d> to_eigen(const std::vector<cv::Point2f>& points) {
  std::vector<Eigen::Vector2d> out;
  for (const cv::Point2f& p : points) out.emplace_back(p.x, p.y);
  return out;
}

// The README's peer protocol: findChessboardCorners (adaptive threshold, normalisation), then
// cornerSubPix 5 x 5 on the 8-bit image; both put into BoardSpec order by the same reordering.
std::vector<View> load_views() {
  std::vector<View> views;
  for (int i = 0; i < 10; ++i) {
    View v;
    v.name = "VMRImage" + std::to_string(i) + ".jpg";
    const cv::Mat image = read_image(kData / v.name);
    v.gray = to_gray_float(image);
    cv::Mat gray8;
    v.gray.convertTo(gray8, CV_8U, 255.0);
    std::vector<cv::Point2f> found;
    if (!cv::findChessboardCorners(gray8, cv::Size(kBoard.cols, kBoard.rows), found,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      std::cout << v.name << ": no board (findChessboardCorners)\n";
      continue;
    }
    std::vector<cv::Point2f> refined = found;
    cv::cornerSubPix(gray8, refined, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
    // One reordering for both sets: order the start, then apply the same permutation to
    // OpenCV's refined corners (each ordered start corner is one of the unordered ones).
    v.start = to_eigen(found);
    const std::vector<Eigen::Vector2d> unordered = v.start;
    order_board_corners(v.gray, kBoard, true, &v.start);
    for (const Eigen::Vector2d& corner : v.start) {
      const size_t j = std::find(unordered.begin(), unordered.end(), corner) - unordered.begin();
      v.opencv.emplace_back(refined.at(j).x, refined.at(j).y);
    }
    // The detector's model: from the mirror circle, or the image centre when there is none
    // (board_detect.h).
    std::string why;
    const auto circle = find_mirror_circle(v.gray, &why);
    v.circle = circle
                   ? *circle
                   : MirrorCircle{Eigen::Vector2d((v.gray.cols - 1) / 2.0, (v.gray.rows - 1) / 2.0),
                                  0.5 * std::min(v.gray.cols, v.gray.rows), 0.0};
    if (!circle) std::cout << v.name << ": no mirror circle (" << why << "), image centre used\n";
    views.push_back(std::move(v));
  }
  return views;
}

double calibration_rms(const std::vector<View>& views,
                       const std::vector<std::vector<Eigen::Vector2d>>& corners) {
  std::vector<CalibrationView> calibration_views;
  for (size_t i = 0; i < views.size(); ++i)
    calibration_views.push_back({views[i].name, corners[i]});
  CalibrationOptions options;
  options.init.principal_point = views[0].circle.centre;
  options.threads = 1;
  return calibrate(calibration_views, kBoard, options).rms_px;
}

TEST(CornerRefineRealData, NoWorseThanCornerSubPixOnVmrImage) {
  const std::vector<View> views = load_views();
  ASSERT_EQ(views.size(), 10u) << "findChessboardCorners finds all 10 VMRImage boards (README)";
  std::vector<std::vector<Eigen::Vector2d>> opencv, subpix, gnomonic, chosen;
  int chosen_gnomonic = 0;
  BoardDetectionOptions always_gnomonic;
  always_gnomonic.choose_smoother = false;
  for (const View& v : views) {
    const UnifiedCamera<double> camera = approximate_camera(v.circle, -0.3, true);
    opencv.push_back(v.opencv);
    subpix.push_back(v.start);
    refine_corners(v.gray, kBoard, BoardDetectionOptions().max_subpix_window, &subpix.back());
    gnomonic.push_back(v.start);
    refine_detected_corners(v.gray, kBoard, always_gnomonic, camera, &gnomonic.back());
    chosen.push_back(v.start);
    chosen_gnomonic += refine_detected_corners(v.gray, kBoard, {}, camera, &chosen.back());
  }
  const double rms_opencv = calibration_rms(views, opencv);
  const double rms_subpix = calibration_rms(views, subpix);
  const double rms_gnomonic = calibration_rms(views, gnomonic);
  const double rms_chosen = calibration_rms(views, chosen);
  std::cout << "[ figure ] VMRImage, 10 views, calibration rms through our solver: OpenCV "
               "cornerSubPix 5x5 "
            << rms_opencv << " px; our raw cornerSubPix " << rms_subpix << " px; gnomonic "
            << rms_gnomonic << " px; the detector's default (gnomonic on " << chosen_gnomonic
            << "/10 boards) " << rms_chosen << " px\n";
  EXPECT_LE(rms_chosen, rms_opencv);
}

}  // namespace
}  // namespace omni3d
