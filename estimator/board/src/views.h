#pragma once
// Internal to omni3d_board: the perspective views of the sensor's sphere in which
// cv::findChessboardCornersSB looks for boards, and where to centre them. Shared by the
// single-board detector (board_detect.cpp) and the multi-board one (multi_board.cpp).
#include <Eigen/Core>
#include <array>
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
  // ray's inverse: the view pixel of a sensor-frame ray, false behind the view.
  bool pixel(const Eigen::Vector3d& sensor_ray, Eigen::Vector2d* px) const {
    const Eigen::Vector3d v = sensor_from_view.transpose() * sensor_ray;
    if (!(v.z() > 0)) return false;
    *px = Eigen::Vector2d(centre + focal * v.x() / v.z(), centre + focal * v.y() / v.z());
    return true;
  }
};

PerspectiveView make_view(const Eigen::Vector3d& ahead, double fov_deg, int size);

// The unit direction of azimuth `azimuth` (radians) and sensor-frame z `zs`.
Eigen::Vector3d direction(double azimuth, double zs);

// The view's pixels sampled from the raw image through the camera model (0 off the model).
cv::Mat render_view(const cv::Mat& gray, const Camera& camera, const PerspectiveView& view);

// How find_grid searches: quick (no CALIB_CB_EXHAUSTIVE), wide (CALIB_CB_EXHAUSTIVE without
// CALIB_CB_ACCURACY) or exhaustive (both).
enum class GridMode { quick, wide, exhaustive };

// cv::findChessboardCornersSB for board.cols x board.rows inner corners, allowing a larger grid
// (CALIB_CB_LARGER), searched as `mode` says (the exhaustive search is much slower and finds more
// on poor images). The grid's size is returned (0 x 0 when none); *found holds its corners when it
// is exactly the board's size.
cv::Size find_grid(const cv::Mat& gray8, const BoardSpec& board, GridMode mode,
                   std::vector<cv::Point2f>* found);
// The same with findChessboardCornersSB's flags given (CALIB_CB_LARGER added).
cv::Size find_grid(const cv::Mat& gray8, const BoardSpec& board, int flags,
                   std::vector<cv::Point2f>* found);
// A row-major grid of `size` (findChessboardCornersSB's) with board.cols per row when it is the
// board transposed (*grid transposed; board.cols x board.rows returned), else `size`.
cv::Size in_board_rows(const BoardSpec& board, cv::Size size, std::vector<cv::Point2f>* grid);

// Directions (sensor frame) where checkerboard-like saddle points cluster, strongest first.
std::vector<Eigen::Vector3d> candidate_directions(const cv::Mat& gray, const Camera& camera,
                                                  int max_candidates);

// The model the views are sampled through: options.camera when set, else approximate_camera()
// from the mirror circle (*circle, when found), else the guess (guessed_camera: *note says so).
Camera detection_camera(const cv::Mat& gray, const BoardDetectionOptions& options,
                        std::optional<MirrorCircle>* circle, std::string* note);

// options.camera when set, else approximate_camera() from the image's inscribed circle (centred
// on the image): the model without the mirror circle.
Camera guessed_camera(cv::Size image, const BoardDetectionOptions& options);

// The homography from board units (one unit = one square; corner (r, c) at (c, r)) to the pixels
// of a row-major cols x rows grid.
cv::Mat grid_homography(int cols, int rows, const std::vector<cv::Point2f>& corners);
cv::Point2f apply(const cv::Mat& h, double x, double y);
// The image's value at `at` (bilinear).
double sample(const cv::Mat& gray, const cv::Point2f& at);

// Points (board units) on the rectangle `out` squares beyond the outer corners, about
// `per_square` per square side.
std::vector<cv::Point2d> ring(int cols, int rows, double out, int per_square);

// Empty when the board's light margin surrounds a cols x rows grid (homography h from board units
// to the view's pixels) in the view, else why not: every sample `out` squares beyond the outer
// corners must be lighter than the middle of the squares' light and dark levels inside the grid.
std::string margin_problem(const cv::Mat& view, int cols, int rows, const cv::Mat& h, double out);
inline constexpr const char* kMarginLeavesView = "its margin leaves the view";  // one such reason
// Another: the checker pattern (or something dark) goes on beyond the grid.
inline constexpr const char* kNoLightMargin = "no light margin around it (part of a larger board?)";

// Whether the checker pattern goes on beyond a grid (BoardSpec size, any corner order, raw
// pixels): on some side, the squares two rows beyond the outer corners (past the board's border
// squares; corners extrapolated from the outer two rows) alternate as the squares inside along
// that side do. A board's margin (light) or the background beyond it does not alternate so; a
// part of a larger board does.
bool grid_continues(const cv::Mat& gray, const BoardSpec& board,
                    const std::vector<Eigen::Vector2d>& corners);

// Per side of a grid (BoardSpec size as above), whether the checker pattern surely ends there: at
// least two pairs of the squares two rows beyond lie in the image, and none of them alternates as
// the squares inside do, even with a quarter of their contrast. Indexed by GridSide.
enum GridSide { kFirstRow, kLastRow, kFirstColumn, kLastColumn };
std::array<bool, 4> sides_ending(const cv::Mat& gray, const BoardSpec& board,
                                 const std::vector<Eigen::Vector2d>& corners);

// Per side of a grid (as sides_ending), whether the squares two rows beyond it show the image's
// light: at least two of them lie in the image, and each is lighter than the middle of the light
// and dark levels of the squares inside along that side (a board's light margin; not the black
// beyond a mirror's rim or an image circle). Indexed by GridSide.
std::array<bool, 4> sides_light_beyond(const cv::Mat& gray, const BoardSpec& board,
                                       const std::vector<Eigen::Vector2d>& corners);

// Whether the checker pattern surely ends at a grid's outer corners on every side (sides_ending).
// The grid is then a whole board of that size.
bool grid_ends_on_every_side(const cv::Mat& gray, const BoardSpec& board,
                             const std::vector<Eigen::Vector2d>& corners);

// px lies at least `margin` pixels inside the image.
bool inside(const cv::Mat& image, const Eigen::Vector2d& px, double margin);

}  // namespace omni3d::board_views
