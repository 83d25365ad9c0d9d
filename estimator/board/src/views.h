#pragma once
// Internal to omni3d_board: the perspective views of the sensor's sphere in which
// cv::findChessboardCornersSB looks for boards, and where to centre them. Shared by the
// single-board detector (board_detect.cpp) and the multi-board one (multi_board.cpp).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "omni3d/board/board.h"
#include "omni3d/board/board_detect.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d::board_views {

using Camera = UnifiedCamera<double>;

cv::Mat to_8bit(const cv::Mat& gray_float);

// A perspective view of the sensor's sphere: camera frame columns x (right), y (down), z (ahead).
struct PerspectiveView {
  Eigen::Matrix3d sensor_from_view;
  double focal = 0, centre = 0;
  int size = 0;

  Eigen::Vector3d ray(double x, double y) const {
    return sensor_from_view * Eigen::Vector3d((x - centre) / focal, (y - centre) / focal, 1.0);
  }
};

PerspectiveView make_view(const Eigen::Vector3d& ahead, double fov_deg, int size);

// The unit direction of azimuth `azimuth` (radians) and sensor-frame z `zs`.
Eigen::Vector3d direction(double azimuth, double zs);

// The view's pixels sampled from the raw image through the camera model (0 off the model).
cv::Mat render_view(const cv::Mat& gray, const Camera& camera, const PerspectiveView& view);

// cv::findChessboardCornersSB for board.cols x board.rows inner corners, allowing a larger grid
// (CALIB_CB_LARGER), with CALIB_CB_EXHAUSTIVE and CALIB_CB_ACCURACY when `exhaustive` (much slower,
// finds more on poor images). The grid's size is returned (0 x 0 when none); *found holds its
// corners when it is exactly the board's size.
cv::Size find_grid(const cv::Mat& gray8, const BoardSpec& board, bool exhaustive,
                   std::vector<cv::Point2f>* found);

// Directions (sensor frame) where checkerboard-like saddle points cluster, strongest first.
std::vector<Eigen::Vector3d> candidate_directions(const cv::Mat& gray, const Camera& camera,
                                                  int max_candidates);

// The model the views are sampled through: options.camera when set, else approximate_camera()
// from the mirror circle (*circle, when found), else from the image's inscribed circle (*note
// says so).
Camera detection_camera(const cv::Mat& gray, const BoardDetectionOptions& options,
                        std::optional<MirrorCircle>* circle, std::string* note);

// px lies at least `margin` pixels inside the image.
bool inside(const cv::Mat& image, const Eigen::Vector2d& px, double margin);

}  // namespace omni3d::board_views
