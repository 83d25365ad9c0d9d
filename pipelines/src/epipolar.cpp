// `omni3d epipolar` after its flags (pipelines/epipolar.h).
#include "omni3d/pipelines/epipolar.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "omni3d/geometry/epipolar_curve.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/stereo_calib_file.h"

namespace omni3d::pipelines {
namespace {

// 8-bit RGB copy of an image for drawing on (16-bit and float are scaled, gray is replicated).
cv::Mat drawable(const cv::Mat& image) {
  cv::Mat eight;
  if (image.depth() == CV_16U) {
    image.convertTo(eight, CV_8U, 1.0 / 257.0);
  } else if (image.depth() == CV_32F) {
    image.convertTo(eight, CV_8U, 255.0);
  } else {
    eight = image.clone();
  }
  if (eight.channels() == 1) cv::cvtColor(eight, eight, cv::COLOR_GRAY2RGB);
  return eight;
}

cv::Point to_point(const Eigen::Vector2d& px) {
  return cv::Point(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
}

// Cross on `mark_on` at the pixel, its epipolar curve on `curve_on`.
void draw(const UnifiedCamera<double>& from, const UnifiedCamera<double>& to,
          const Rigid3d& to_from_from, const Eigen::Vector2d& px, int thickness, cv::Mat* mark_on,
          cv::Mat* curve_on) {
  const cv::Scalar red(255, 0, 0), green(0, 255, 0);  // RGB order (image_io.h)
  cv::drawMarker(*mark_on, to_point(px), red, cv::MARKER_CROSS, 15, thickness + 1);
  for (const Polyline& curve : epipolar_curve(from, to, to_from_from, px)) {
    std::vector<cv::Point> points;
    for (const Eigen::Vector2d& p : curve) points.push_back(to_point(p));
    cv::polylines(*curve_on, points, false, green, thickness, cv::LINE_AA);
  }
}

// A pixel of --pixels / --pixels-high must lie on its image (pixel centres 0 .. side - 1, so
// -0.5 .. side - 0.5 covers every pixel).
void check_on_image(const std::vector<Eigen::Vector2d>& pixels, const cv::Mat& image,
                    const std::string& file, const std::string& flag) {
  for (const Eigen::Vector2d& px : pixels) {
    if (px.x() >= -0.5 && px.x() <= image.cols - 0.5 && px.y() >= -0.5 &&
        px.y() <= image.rows - 0.5) {
      continue;
    }
    std::ostringstream message;
    message << px.x() << "," << px.y() << " is outside " << file << " (" << image.cols << " x "
            << image.rows << " pixels)";
    throw FlagError(flag, message.str());
  }
}

}  // namespace

void run_epipolar_command(const EpipolarCommandOptions& o) {
  const StereoRig rig = read_stereo_calib(o.stereo_calib);
  cv::Mat low = drawable(read_image(o.low));
  cv::Mat high = drawable(read_image(o.high));
  check_on_image(o.pixels_low, low, o.low, "--pixels");
  check_on_image(o.pixels_high, high, o.high, "--pixels-high");
  const Rigid3d low_from_high = rig.high_from_low.inverse();
  for (const Eigen::Vector2d& px : o.pixels_low) {
    draw(rig.low, rig.high, rig.high_from_low, px, o.thickness, &low, &high);
  }
  for (const Eigen::Vector2d& px : o.pixels_high) {
    draw(rig.high, rig.low, low_from_high, px, o.thickness, &high, &low);
  }
  StagingDir out(o.out);
  write_image(out.path() / "epipolar_low.png", low, ImageBits::k8);
  write_image(out.path() / "epipolar_high.png", high, ImageBits::k8);
  out.commit();
}

}  // namespace omni3d::pipelines
