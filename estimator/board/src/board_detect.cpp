#include "omni3d/board/board_detect.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "omni3d/board/board_pose.h"
#include "omni3d/board/checker_box.h"
#include "omni3d/board/opencv_sb.h"
#include "omni3d/io/error.h"
#include "views.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;
using board_views::candidate_directions;
using board_views::detection_camera;
using board_views::direction;
using board_views::find_grid;
using board_views::GridMode;
using board_views::guessed_camera;
using board_views::inside;
using board_views::make_view;
using board_views::PerspectiveView;
using board_views::render_view;
using board_views::to_8bit;

// Mean of a few bilinear samples around a point (a square's centre).
double patch_mean(const cv::Mat& gray, const Eigen::Vector2d& centre, double half) {
  double sum = 0;
  int count = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      cv::Mat patch;
      const cv::Point2f at(static_cast<float>(centre.x() + dx * half),
                           static_cast<float>(centre.y() + dy * half));
      cv::getRectSubPix(gray, cv::Size(1, 1), at, patch, CV_32F);
      sum += patch.at<float>(0, 0);
      ++count;
    }
  }
  return sum / count;
}

}  // namespace

std::string BoardDetectionOptions::invalid_reason() const {
  if (!(rim_zs > -1 && rim_zs < 1)) return "rim_zs must be in (-1, 1)";
  if (view_count < 1) return "view_count must be >= 1";
  if (view_zs.empty()) return "view_zs must not be empty";
  if (!(view_fov_deg > 10 && view_fov_deg < 170)) return "view_fov_deg must be in (10, 170)";
  if (view_size_px < 64) return "view_size_px must be >= 64";
  if (candidates < 0) return "candidates must be >= 0";
  if (exhaustive_views < 0) return "exhaustive_views must be >= 0";
  if (!(candidate_fov_deg > 10 && candidate_fov_deg < 170)) {
    return "candidate_fov_deg must be in (10, 170)";
  }
  if (!(candidate_zoom > 0)) return "candidate_zoom must be > 0";
  if (max_subpix_window < 2) return "max_subpix_window must be >= 2";
  if (camera && !camera->is_valid()) return "camera: " + camera->invalid_reason();
  if (const std::string why = gnomonic.invalid_reason(); !why.empty()) return "gnomonic: " + why;
  return "";
}

Camera approximate_camera(const MirrorCircle& circle, double rim_zs, bool mirror_reflection) {
  // xi = 1: the rim's normalised radius is sqrt(1 - z^2) / (z + 1) (eq 2).
  const double m_rim = std::sqrt(1 - rim_zs * rim_zs) / (rim_zs + 1);
  const double gamma = circle.radius_px / m_rim;
  return Camera::ideal(1.0, gamma, mirror_reflection ? -gamma : gamma, circle.centre.x(),
                       circle.centre.y());
}

bool order_board_corners(const cv::Mat& gray, const BoardSpec& board, bool raw_mirrored,
                         std::vector<Eigen::Vector2d>* corners) {
  const int cols = board.cols, rows = board.rows;
  const auto at = [&](int r, int c) -> const Eigen::Vector2d& { return (*corners)[r * cols + c]; };
  // Handedness from the cell at the middle of the grid.
  const int r0 = (rows - 1) / 2, c0 = (cols - 1) / 2;
  const Eigen::Vector2d along = at(r0, c0 + 1) - at(r0, c0), down = at(r0 + 1, c0) - at(r0, c0);
  const double cross = along.x() * down.y() - along.y() * down.x();
  if ((cross > 0) == raw_mirrored) {
    std::vector<Eigen::Vector2d> flipped;
    for (int r = rows - 1; r >= 0; --r) {
      for (int c = 0; c < cols; ++c) flipped.push_back(at(r, c));
    }
    *corners = flipped;
  }
  if ((cols + rows) % 2 == 0) return false;
  // Square (0, 0) must be dark; compare it with its neighbour along the longer side.
  const Eigen::Vector2d square00 = (at(0, 0) + at(0, 1) + at(1, 0) + at(1, 1)) / 4;
  const Eigen::Vector2d neighbour = cols >= 3 ? (at(0, 1) + at(0, 2) + at(1, 1) + at(1, 2)) / 4
                                              : (at(1, 0) + at(1, 1) + at(2, 0) + at(2, 1)) / 4;
  const double half = 0.15 * (at(0, 1) - at(0, 0)).norm();
  if (patch_mean(gray, square00, half) > patch_mean(gray, neighbour, half)) {
    std::reverse(corners->begin(), corners->end());
  }
  return true;
}

namespace {

// Corner (r, c)'s distance to its nearest neighbour in the grid.
double nearest_spacing(const BoardSpec& board, const std::vector<Eigen::Vector2d>& corners, int r,
                       int c) {
  double nearest = 1e30;
  for (const auto& [dr, dc] : {std::pair{0, 1}, {0, -1}, {1, 0}, {-1, 0}}) {
    if (r + dr < 0 || r + dr >= board.rows || c + dc < 0 || c + dc >= board.cols) continue;
    nearest = std::min(nearest,
                       (corners[board.index(r + dr, c + dc)] - corners[board.index(r, c)]).norm());
  }
  return nearest;
}

// cornerSubPix on corner (r, c) with a window of ~0.35 x its distance to the nearest neighbour;
// false (the corner unchanged) when the window leaves the image or the corner runs more than half
// the window (cornerSubPix may run to another corner on a poor start).
bool refine_corner(const cv::Mat& gray, const BoardSpec& board, int max_window, int r, int c,
                   std::vector<Eigen::Vector2d>* corners) {
  Eigen::Vector2d& corner = (*corners)[board.index(r, c)];
  const double nearest = nearest_spacing(board, *corners, r, c);
  const int window = std::clamp(static_cast<int>(0.35 * nearest), 2, max_window);
  if (!inside(gray, corner, window + 2)) return false;
  std::vector<cv::Point2f> point = {
      cv::Point2f(static_cast<float>(corner.x()), static_cast<float>(corner.y()))};
  cv::cornerSubPix(gray, point, cv::Size(window, window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
  const Eigen::Vector2d refined(point[0].x, point[0].y);
  if (!((refined - corner).norm() < 0.5 * window)) return false;
  corner = refined;
  return true;
}

// The saddle response of the image at `px` at scale sigma: Ixy^2 - Ixx Iyy of the image blurred
// by sigma (the determinant of the Hessian, negated: positive at a checker corner, where the
// intensity rises along one diagonal and falls along the other; about 0 or negative inside a
// square, where the blurred intensity has an extremum or a plateau). NaN when the patch leaves
// the image (so that no comparison with it holds).
double saddle_response(const cv::Mat& gray, const Eigen::Vector2d& px, double sigma) {
  const int half = static_cast<int>(std::ceil(3 * sigma)) + 3;
  if (!inside(gray, px, half + 1)) return std::numeric_limits<double>::quiet_NaN();
  const int x0 = static_cast<int>(std::lround(px.x())) - half;
  const int y0 = static_cast<int>(std::lround(px.y())) - half;
  cv::Mat patch, ixx, iyy, ixy;
  cv::GaussianBlur(gray(cv::Rect(x0, y0, 2 * half + 1, 2 * half + 1)), patch, cv::Size(0, 0),
                   sigma);
  cv::Sobel(patch, ixx, CV_32F, 2, 0, 3);
  cv::Sobel(patch, iyy, CV_32F, 0, 2, 3);
  cv::Sobel(patch, ixy, CV_32F, 1, 1, 3);
  const cv::Mat response = ixy.mul(ixy) - ixx.mul(iyy);
  cv::Mat value;
  cv::getRectSubPix(response, cv::Size(1, 1),
                    cv::Point2f(static_cast<float>(px.x() - x0), static_cast<float>(px.y() - y0)),
                    value, CV_32F);
  return value.at<float>(0, 0);
}

// Whether a corner found from the prediction (`found`) may replace the grid's corner (`grid`):
// either it lies within 0.6 of a spacing of the grid's corner, or the grid's corner is at no
// saddle (its response under a quarter of the found corner's: a start in the middle of a square
// lies 0.71 of a spacing from its corner; on tests/data/realdata MiniOmni9, 7.4 px with squares of
// 11 px, the responses were -0.0023 there and 0.0054 at the corner found: of opposite signs, so
// the quarter is no fine setting) and the found corner is no other corner of the grid (farther
// than half a spacing from each). Otherwise the found corner
// is another saddle, which lies a whole spacing away (under a poor approximate model the
// prediction can be far off: the fisheye set Fisheye1 without a mirror moved corners by 70 px).
bool repair_accepted(const cv::Mat& gray, const BoardSpec& board,
                     const std::vector<Eigen::Vector2d>& trial, const Eigen::Vector2d& grid,
                     int k) {
  const Eigen::Vector2d& found = trial[k];
  const double spacing = nearest_spacing(board, trial, k / board.cols, k % board.cols);
  if ((found - grid).norm() < 0.6 * spacing) return true;
  for (size_t j = 0; j < trial.size(); ++j) {
    if (static_cast<int>(j) != k && (trial[j] - found).norm() < 0.5 * spacing) return false;
  }
  const double sigma = 0.25 * spacing;
  return saddle_response(gray, grid, sigma) < 0.25 * saddle_response(gray, found, sigma);
}

// Each corner's distance to its prediction from its neighbours (repair_grid_outliers; -1 where
// there is no prediction), and the predictions.
std::vector<double> neighbour_deviations(const BoardSpec& board, const Camera& camera,
                                         const std::vector<Eigen::Vector3d>& points,
                                         const std::vector<Eigen::Vector2d>& corners,
                                         std::vector<Eigen::Vector2d>* predicted) {
  std::vector<Eigen::Vector3d> bearings(corners.size());
  std::vector<bool> lifted(corners.size());
  for (size_t k = 0; k < corners.size(); ++k) lifted[k] = camera.lift(corners[k], &bearings[k]);
  std::vector<double> deviation(corners.size(), -1.0);
  predicted->assign(corners.size(), Eigen::Vector2d::Zero());
  std::vector<Eigen::Vector3d> near_bearings, near_points;
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      near_bearings.clear();
      near_points.clear();
      for (int rr = std::max(0, r - 2); rr <= std::min(board.rows - 1, r + 2); ++rr) {
        for (int cc = std::max(0, c - 2); cc <= std::min(board.cols - 1, c + 2); ++cc) {
          const int j = board.index(rr, cc);
          if ((rr == r && cc == c) || !lifted[j]) continue;
          near_bearings.push_back(bearings[j]);
          near_points.push_back(points[j]);
        }
      }
      if (near_points.size() < 6) continue;
      const int k = board.index(r, c);
      // sphere_homography's minimiser at under half its CPU (its 9 x 9 eigensolver was 4.4 of its
      // 6.4 us, 54 calls a view through a mirror; repaired_grid_consistent on realdata_detect's
      // renders 0.31 -> 0.12-0.16 ms): its predictions within 8e-12 px of sphere_homography's,
      // and the same repairs, accepted grids and corners, bit for bit, on every image of
      // tests/data/realdata and realdata_detect's renders, native and fitted to 1280 x 1024
      // (issue 26).
      const Eigen::Matrix3d h = local_sphere_homography(near_bearings, near_points);
      Eigen::Vector2d px = Eigen::Vector2d::Zero();
      if (!camera.project(h * Eigen::Vector3d(points[k].x(), points[k].y(), 1), &px)) continue;
      (*predicted)[k] = px;
      deviation[k] = (px - corners[k]).norm();
    }
  }
  return deviation;
}

// The distance to its neighbours' prediction beyond which a corner is an outlier
// (repair_grid_outliers): kRepairFactor x the median of `deviation` (neighbour_deviations'; -1
// entries left out), at least kRepairMinPx; -1 when no corner has a prediction.
double outlier_threshold(const std::vector<double>& deviation) {
  std::vector<double> valid;
  for (double d : deviation) {
    if (d >= 0) valid.push_back(d);
  }
  if (valid.empty()) return -1;
  std::nth_element(valid.begin(), valid.begin() + valid.size() / 2, valid.end());
  return std::max(kRepairMinPx, kRepairFactor * valid[valid.size() / 2]);
}

}  // namespace

void refine_corners(const cv::Mat& gray, const BoardSpec& board, int max_window,
                    std::vector<Eigen::Vector2d>* corners) {
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) refine_corner(gray, board, max_window, r, c, corners);
  }
}

namespace {

// repair_grid_outliers, and *deviation: neighbour_deviations' of the grid it leaves (computed
// again only after a corner moved: an attempt that moves none leaves them as they were).
int repair_outliers(const cv::Mat& gray, const BoardSpec& board, const Camera& camera,
                    int max_window, std::vector<Eigen::Vector2d>* corners,
                    std::vector<double>* deviation) {
  const std::vector<Eigen::Vector3d> points = board.points();
  std::vector<bool> tried(corners->size(), false);
  std::vector<Eigen::Vector2d> predicted;
  *deviation = neighbour_deviations(board, camera, points, *corners, &predicted);
  int moved = 0;
  for (int attempt = 0; attempt < board.corner_count() / 4; ++attempt) {
    const double threshold = outlier_threshold(*deviation);
    if (threshold < 0) return moved;
    int worst = -1;
    for (size_t k = 0; k < deviation->size(); ++k) {
      const double d = (*deviation)[k];
      if (!tried[k] && d > threshold && (worst < 0 || d > (*deviation)[worst])) {
        worst = static_cast<int>(k);
      }
    }
    if (worst < 0) return moved;
    tried[worst] = true;
    std::vector<Eigen::Vector2d> trial = *corners;
    trial[worst] = predicted[worst];
    // The spacing is the distance to the nearest neighbour at the corner found (the outlier
    // itself may sit close to a neighbour).
    if (refine_corner(gray, board, max_window, worst / board.cols, worst % board.cols, &trial) &&
        repair_accepted(gray, board, trial, (*corners)[worst], worst)) {
      (*corners)[worst] = trial[worst];
      ++moved;
      *deviation = neighbour_deviations(board, camera, points, *corners, &predicted);
    }
  }
  return moved;
}

}  // namespace

int repair_grid_outliers(const cv::Mat& gray, const BoardSpec& board, const Camera& camera,
                         int max_window, std::vector<Eigen::Vector2d>* corners) {
  std::vector<double> deviation;
  return repair_outliers(gray, board, camera, max_window, corners, &deviation);
}

bool repaired_grid_consistent(const cv::Mat& gray, const BoardSpec& board, const Camera& camera,
                              int max_window, std::vector<Eigen::Vector2d>* corners) {
  std::vector<Eigen::Vector2d> repaired = *corners;
  std::vector<double> deviation;
  repair_outliers(gray, board, camera, max_window, &repaired, &deviation);
  const double threshold = outlier_threshold(deviation);
  if (threshold < 0) return false;
  for (double d : deviation) {
    if (d > threshold) return false;
  }
  *corners = std::move(repaired);
  return true;
}

std::string undetectable_board_reason(const BoardSpec& board) {
  if (std::string reason = board.invalid_reason(); !reason.empty()) return reason;
  if (board.cols < 3 || board.rows < 3) {
    return "a board is found in images only with at least 3x3 inner corners (OpenCV's "
           "findChessboardCornersSB), got " +
           std::to_string(board.cols) + "x" + std::to_string(board.rows);
  }
  return "";
}

BoardDetector::BoardDetector(BoardSpec board, BoardDetectionOptions options)
    : board_(board), options_(std::move(options)) {
  if (const std::string reason = undetectable_board_reason(board_); !reason.empty()) {
    throw EstimationError("board detection: board: " + reason);
  }
  if (const std::string reason = options_.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("board detection options: " + reason);
  }
}

bool refine_detected_corners(const cv::Mat& gray, const BoardSpec& board,
                             const BoardDetectionOptions& options,
                             const UnifiedCamera<double>& camera,
                             std::vector<Eigen::Vector2d>* corners) {
  refine_corners(gray, board, options.max_subpix_window, corners);
  if (options.repair_outliers) {
    repair_grid_outliers(gray, board, camera, options.max_subpix_window, corners);
  }
  if (!options.gnomonic_refinement) return false;
  CornerRefineOptions gnomonic_options = options.gnomonic;
  gnomonic_options.max_window = options.max_subpix_window;
  // The bent pass only through a mirror: on clean renders of mirrors unlike ours it halved the
  // corner error (degradation_sweep.yaml), but without one (the real fisheye set Fisheye1, whose
  // lines the approximate lens model leaves far from straight) its calibration rms rose from 0.564
  // to 0.641 px (build/tests/bench/realdata_detect --set Fisheye1_).
  gnomonic_options.bend_lines = options.gnomonic.bend_lines && options.mirror_reflection;
  std::vector<Eigen::Vector2d> gnomonic = *corners;
  refine_corners_gnomonic(gray, board, camera, gnomonic_options, &gnomonic);
  // gnomonic keeps its corners on a tie, or takes cornerSubPix's when they are smoother.
  const bool subpix_kept =
      options.choose_smoother && choose_smoother_grid(board, *corners, &gnomonic);
  *corners = std::move(gnomonic);
  return !subpix_kept;
}

namespace {

struct NamedView {
  PerspectiveView view;
  std::string method;
  cv::Mat pixels;  // rendered on first use
};

// The views searched, in order: centred where saddle points cluster (sampled a little finer than
// the raw image; *candidates of them), then the ring around the mirror axis.
std::vector<NamedView> search_views(const cv::Mat& gray, const Camera& camera,
                                    const BoardDetectionOptions& options, size_t* candidates) {
  std::vector<NamedView> views;
  const double gamma = std::abs(camera.gamma_u());
  for (const Eigen::Vector3d& ahead : candidate_directions(gray, camera, options.candidates)) {
    const double fov = options.candidate_fov_deg;
    const int size =
        static_cast<int>(2 * options.candidate_zoom * gamma * std::tan(0.5 * fov * M_PI / 180));
    std::ostringstream method;
    method << "view at a saddle cluster (azimuth "
           << std::lround(std::atan2(ahead.y(), ahead.x()) * 180 / M_PI) << " deg, Zs "
           << std::setprecision(2) << ahead.z() << ")";
    views.push_back({make_view(ahead, fov, std::clamp(size, 64, 2048)), method.str(), {}});
  }
  *candidates = views.size();
  for (double zs : options.view_zs) {
    for (int i = 0; i < options.view_count; ++i) {
      const double azimuth = 2 * M_PI * i / options.view_count;
      std::ostringstream method;
      method << "perspective view (azimuth " << std::lround(azimuth * 180 / M_PI) << " deg, Zs "
             << zs << ")";
      views.push_back(
          {make_view(direction(azimuth, zs), options.view_fov_deg, options.view_size_px),
           method.str(),
           {}});
    }
  }
  return views;
}

// The corners a board can add to a grid of `size` (row-major, size.width per row) that is a part
// of it, along the grid's rows and along its columns, the board's sides laid along the grid's
// either way round, each at least as long as the grid's; nullopt when the grid fits neither way
// (or is empty).
std::optional<std::pair<int, int>> corners_board_can_add(const BoardSpec& board, cv::Size size) {
  if (size.area() == 0) return std::nullopt;
  int add_along = -1, add_across = -1;
  for (const auto& [along, across] :
       {std::pair{board.cols, board.rows}, {board.rows, board.cols}}) {
    if (along >= size.width && across >= size.height) {
      add_along = std::max(add_along, along - size.width);
      add_across = std::max(add_across, across - size.height);
    }
  }
  if (add_along < 0) return std::nullopt;
  return std::pair{add_along, add_across};
}

// The smallest distance between neighbouring corners of a row-major grid of `size`.
double smallest_spacing(cv::Size size, const std::vector<cv::Point2f>& grid) {
  double spacing = std::numeric_limits<double>::infinity();
  for (int r = 0; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c) {
      const cv::Point2f& p = grid[r * size.width + c];
      if (c + 1 < size.width) {
        spacing = std::min(spacing, cv::norm(grid[r * size.width + c + 1] - p));
      }
      if (r + 1 < size.height) {
        spacing = std::min(spacing, cv::norm(grid[(r + 1) * size.width + c] - p));
      }
    }
  }
  return spacing;
}

// The squares (grid spacing, raw pixels) from which the raw image's exhaustive search for the
// board runs without CALIB_CB_ACCURACY (try_raw_exhaustive): its upsampling is what finds small
// squares' grids (tests/data/realdata MiniOmni12, about 10 px at 752 x 480). Measured: the same
// boards found on every real set and render, native and fitted to 1280 x 1024; an absent board on
// Fisheye1 at 1280 x 1024 (squares of 31-73 px) 1.5 -> 1.1 CPU s.
constexpr double kLargeSquarePx = 30;

// board_roi's reach beyond the raw probe's grid, along each of its lines: (the corners the board
// can add there + kRoiMarginSquares) x kRoiGrowth x the spacing at the grid's border (the squares
// grow towards a mirror's rim); the whole image is searched when the region would cover more than
// kRoiMaxAreaFraction of it.
constexpr double kRoiGrowth = 1.5;
constexpr double kRoiMarginSquares = 2;
constexpr double kRoiMaxAreaFraction = 0.8;
// findChessboardCornersSB with CALIB_CB_ACCURACY samples the image at twice its resolution and
// takes corner candidates from grids of windows of 9, 17 and 33 samples laid from its top left
// (OpenCV's chessboard.cpp): a crop whose top left is on multiples of 153 px (306 samples, 34 x 9
// and 18 x 17) keeps the two finer grids the whole image's. Elsewhere the search's result changes
// with the crop's offset: on tests/data/realdata MiniOmni7 it found the board for 10 of 23
// offsets one pixel apart.
constexpr int kRoiAlignPx = 153;

// classic_in_checker_box's largest box, as a fraction of the image: beyond it the box saves
// little and a failure there costs its part again.
constexpr double kCheckerBoxMaxAreaFraction = 0.8;

// other_size_problem's answer when the grid has the board's size.
constexpr const char* kBoardsSize = "the board's size";

// The side of the views that whole_board_of_other_size probes, relative to the view's: a quarter
// of the pixels, where findChessboardCornersSB's CPU mostly goes (its corner detector's feature
// maps): 0.02-0.04 against 0.05-0.08 CPU s on tests/data/realdata KaidanOmni's 739 px views at
// saddle clusters (1280 x 960).
constexpr double kProbeScale = 0.5;

// One detection's search (BoardDetector::detect): the grids tried and what was seen.
class GridSearch {
 public:
  // raw8: gray in 8 bits (to_8bit). camera: the model, until use_model (no circle until then).
  GridSearch(const cv::Mat& gray, cv::Mat raw8, const Camera& camera, const BoardSpec& board,
             const BoardDetectionOptions& options)
      : gray_(gray),
        camera_(camera),
        board_(board),
        options_(options),
        raw8_(std::move(raw8)),
        rim_guessed_(!options.camera) {}

  // The classic detector's method where it finds the board (try_classic; corners() holds it),
  // else empty; it runs once: run() does not try it again.
  std::string classic();
  // The model for the rest of the search (BoardDetector::detect looks for the circle only where
  // the classic detector fails: detection_camera). circle: the mirror's (or image circle's)
  // border found in the image, if any; without it and without options.camera the model's rim is
  // the image's inscribed circle, a guess (rim_guessed_).
  void use_model(const Camera& camera, const std::optional<MirrorCircle>& circle) {
    camera_ = camera;
    circle_ = circle;
    rim_guessed_ = !options_.camera && !circle;
  }
  const Camera& camera() const { return camera_; }
  // The method of the grid found (corners() holds it, raw pixels), or empty.
  std::string run();
  std::vector<Eigen::Vector2d>& corners() { return corners_; }
  bool found_by_classic() const { return found_by_classic_; }
  // Whether corners() are refined already (refine_detected_corners with the search's options).
  bool corners_refined() const { return corners_refined_; }
  std::string failure_reason(const std::string& circle_note) const;

 private:
  // The views, made on first use (the classic detector needs none).
  std::vector<NamedView>& views() {
    if (!views_made_) views_ = search_views(gray_, camera_, options_, &candidates_);
    views_made_ = true;
    return views_;
  }
  bool try_grid(const cv::Mat& pixels8, const PerspectiveView* view, GridMode mode,
                const std::string& method);
  bool take_grid(cv::Size size, const PerspectiveView* view, const std::string& method);
  bool try_classic();
  bool classic_found(const cv::Mat& pixels8, cv::Point offset);
  bool classic_on(const cv::Mat& pixels8, cv::Point offset);
  bool classic_in_checker_box();
  bool classic_grid_kept();
  bool classic_on_local_threshold();
  bool classic_on_local_threshold_of(const cv::Rect& region);
  void start_from_classic();
  bool try_view(size_t i, bool exhaustive);
  bool view_can_hold_probe_grid(size_t i);
  bool try_raw(GridMode mode);
  std::string raw_wide_search();
  bool take_raw_probe_grid();
  double probe_spacing();
  bool try_raw_exhaustive();
  bool raw_exhaustive_around_part();
  std::string again_in_view_on_grid();
  std::string refined_or_again_in_view();
  std::string other_size_problem(const cv::Mat& pixels8, cv::Size* size,
                                 std::vector<cv::Point2f>* grid, int extra_flags = 0) const;
  bool whole_board_of_other_size(size_t i);
  std::array<bool, 4> sides_clear_of_rim(const BoardSpec& grid,
                                         const std::vector<Eigen::Vector2d>& corners) const;
  // The raw image's largest grid (other_size_problem with the exhaustive search), found once.
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-member-init): `ends`, below
  struct RawProbe {
    std::string problem;
    cv::Size size;
    std::vector<cv::Point2f> grid;
    // Per side of the grid (board_views::GridSide): the checker pattern surely ends there
    // (board_views::sides_ending), clear of the rim (sides_clear_of_rim) or, where the rim is
    // guessed, with the image's light beyond (board_views::sides_light_beyond). No default member
    // initializer: clang 14 then refuses std::optional<RawProbe>::emplace() inside GridSearch (its
    // nested class is not default-constructible until GridSearch is complete); emplace()
    // value-initializes it, all false.
    std::array<bool, 4> ends;
  };
  const RawProbe& raw_probe();
  cv::Rect board_roi();
  cv::Rect field_roi() const;
  bool board_of_other_size_in_raw();
  bool fallback_views_searched();
  bool raw_exhaustive_past_probe();
  bool saddle_views_searched();
  bool raw_wide_for_quick();

  const cv::Mat& gray_;
  Camera camera_;
  const BoardSpec& board_;
  const BoardDetectionOptions& options_;
  cv::Mat raw8_;
  std::optional<MirrorCircle> circle_;
  bool rim_guessed_;
  std::vector<NamedView> views_;
  bool views_made_ = false;
  size_t candidates_ = 0;  // the first views_, at saddle clusters
  std::vector<cv::Point2f> found_;
  std::vector<Eigen::Vector2d> corners_;
  int outside_count_ = 0;
  int parts_count_ = 0;  // grids refused as parts of a larger checker pattern
  bool classic_tried_ = false;
  bool found_by_classic_ = false;
  bool corners_refined_ = false;
  bool raw_exhaustive_tried_ = false;    // by raw_exhaustive_around_part
  bool raw_exhaustive_skipped_ = false;  // by raw_exhaustive_past_probe
  bool raw_wide_tried_ = false;          // the raw image's wide search failed (raw_wide_for_quick)
  std::optional<RawProbe> raw_probe_;
  bool probe_grid_tried_ = false;         // take_raw_probe_grid ran
  std::string method_suffix_;             // " for any grid" when the raw probe's grid is the board
  size_t views_searched_ = 0;             // views the quick search looked at
  size_t views_cutting_probe_grid_ = 0;   // views at saddle clusters left out for it
  std::vector<std::string> other_sizes_;  // grids of another size seen, e.g. "9x6 in view ..."
};

// The grid in the view (or the raw image when view is null), mapped back to raw pixels.
bool GridSearch::try_grid(const cv::Mat& pixels8, const PerspectiveView* view, GridMode mode,
                          const std::string& method) {
  return take_grid(find_grid(pixels8, board_, mode, &found_), view, method);
}

// The grid find_grid found (its size; found_: pixels of the view, or of the raw image when view is
// null), mapped back to raw pixels (corners_) when it is the board, inside the image and no part
// of a larger checker pattern; else what was seen is counted.
bool GridSearch::take_grid(cv::Size size, const PerspectiveView* view, const std::string& method) {
  if (size.area() == 0) return false;
  if (size != cv::Size(board_.cols, board_.rows)) {
    other_sizes_.push_back(std::to_string(size.width) + "x" + std::to_string(size.height) +
                           " in the " + method);
    return false;
  }
  corners_.clear();
  for (const cv::Point2f& p : found_) {
    Eigen::Vector2d px(p.x, p.y);
    if (view && !camera_.project(view->ray(p.x, p.y), &px)) break;
    if (!inside(gray_, px, 1)) break;
    corners_.push_back(px);
  }
  if (static_cast<int>(corners_.size()) != board_.corner_count()) {
    ++outside_count_;
    return false;
  }
  // A part of a larger board (cut by the view's edge): the board asked for may be smaller.
  if (board_views::grid_continues(gray_, board_, corners_)) {
    ++parts_count_;
    return false;
  }
  return true;
}

// cv::findChessboardCorners on the raw image (OpenCV's classic detector: milliseconds where the
// board is large and the distortion mild), its grid refused when the checker pattern continues
// beyond it (a part of a larger board: board_views::grid_continues) and, through a mirror, when
// it is not consistent under the approximate model once repaired (repaired_grid_consistent: a
// corner the repair could not bring back sends the search on to the views).
// Its flags: none first (its histogram and global thresholds only: 5-15 ms where it fails on
// tests/data/realdata's images, where CALIB_CB_ADAPTIVE_THRESH | CALIB_CB_NORMALIZE_IMAGE takes
// 70-500 ms; it finds 27 of the 31 boards that the adaptive one finds there, and MiniOmni2, which
// the adaptive one misses). Then, without a mirror only, the flagless call again on one
// binarisation of the whole image against its local mean (classic_on_local_threshold_of: the
// block a fifth of the image's smaller side, OpenCV's own first adaptive block, which scales with
// the board's squares wherever the lens's image fills much of the sensor, as a fisheye's does),
// in place of OpenCV's CALIB_CB_ADAPTIVE_THRESH | CALIB_CB_NORMALIZE_IMAGE call (up to six
// binarisations, each dilated up to seven times: 0.18-0.62 CPU s where it fails, every absent
// board without a mirror). It finds what that call found (Fisheye1_10, Fisheye190deg6: 0.046 ->
// 0.027 and 0.047 -> 0.017 s) and, at 1280 x 817, Fisheye190deg 4, 6 and 8, which that call
// missed. Through a mirror the adaptive call's failures would cost more than the views' search
// saves (MiniOmni: 0.24 s per image, for no board more; KaidanOmni4 and 16 are left to the
// views): there classic_on_local_threshold runs once the disc is found.
bool GridSearch::try_classic() {
  if (!options_.try_classic || (options_.mirror_reflection && !options_.classic_through_mirror)) {
    return false;
  }
  if (classic_in_checker_box()) return true;
  if (classic_found(raw8_, cv::Point(0, 0))) return classic_grid_kept();
  return !options_.mirror_reflection &&
         classic_on_local_threshold_of(cv::Rect(0, 0, raw8_.cols, raw8_.rows));
}

// findChessboardCorners (no flags) on `pixels8`, the raw image's pixels from `offset`: whether it
// finds a grid, in found_ in raw pixels.
bool GridSearch::classic_found(const cv::Mat& pixels8, cv::Point offset) {
  if (!cv::findChessboardCorners(pixels8, cv::Size(board_.cols, board_.rows), found_, 0)) {
    return false;
  }
  for (cv::Point2f& p : found_) p += cv::Point2f(offset);
  return true;
}

// classic_found's grid, checked as try_classic's (classic_grid_kept).
bool GridSearch::classic_on(const cv::Mat& pixels8, cv::Point offset) {
  return classic_found(pixels8, offset) && classic_grid_kept();
}

// The flagless classic detector on the box where the raw image can hold a checkerboard
// (checker_box) first, where the box leaves out more than a fifth of the image: its
// contours and quads cost in proportion to the pixels, and through a mirror the board is a small
// part of the disc (realdata_detect's renders: boxes of 7-15 % of the image). Where it fails or
// its grid is refused, the whole image follows (try_classic): the boards found are at least the
// whole image's. On the box the histogram OpenCV thresholds at is mostly the board's own two
// levels; it found the board the whole image's global thresholds missed on render2 (light that
// varies over the disc), before the disc's local threshold. Figures: docs/realdata.md "checkerbox".
bool GridSearch::classic_in_checker_box() {
  if (!options_.classic_in_checker_box) return false;
  const cv::Rect box = checker_box(raw8_, board_, kCheckerBoxMaxAreaFraction);
  return box.area() < raw8_.cols * raw8_.rows && classic_on(raw8_(box), box.tl());
}

// The classic detector's grid (found_) checked as try_classic's: the board's corner count, not a
// part of a larger checker pattern, through a mirror consistent under the model once repaired.
bool GridSearch::classic_grid_kept() {
  if (static_cast<int>(found_.size()) != board_.corner_count()) return false;
  start_from_classic();
  if (board_views::grid_continues(gray_, board_, corners_)) {
    ++parts_count_;
    return false;
  }
  return !options_.mirror_reflection ||
         repaired_grid_consistent(gray_, board_, camera_, options_.max_subpix_window, &corners_);
}

// Through a mirror, where the flagless classic detector failed and the mirror's disc is found:
// findChessboardCorners on one binarisation of the disc's box against its local mean
// (cv::adaptiveThreshold, as OpenCV's adaptive pass: the block a fifth of the smaller side, here
// the disc's, which the board's squares scale with through a mirror; the offset 5 of its third
// try, which keeps the noise of a flat square white: failures 15-25 % cheaper than offset 0 on
// tests/data/realdata and the renders). The flagless call keeps a binary image binary (its
// histogram and global thresholds fall between the two levels): one adaptive threshold where
// CALIB_CB_ADAPTIVE_THRESH runs up to six, each recomputed per dilation (MiniOmni: 0.2-0.8 s per
// failure, fastview). Light that varies over the disc defeats every global threshold
// (realdata_detect's render2: found by the wide search in 198 ms, by OpenCV's adaptive call in
// 66); a local mean over a block of many squares follows it on any optics. Without a disc
// nothing sets the block's scale: not run (the wide search follows, as before).
bool GridSearch::classic_on_local_threshold() {
  if (!options_.try_classic || !options_.classic_through_mirror || !circle_) return false;
  const double r = circle_->radius_px;
  const cv::Point2d c(circle_->centre.x(), circle_->centre.y());
  const cv::Rect disc =
      cv::Rect(cv::Point(static_cast<int>(c.x - r), static_cast<int>(c.y - r)),
               cv::Point(static_cast<int>(c.x + r) + 1, static_cast<int>(c.y + r) + 1)) &
      cv::Rect(0, 0, raw8_.cols, raw8_.rows);
  if (disc.area() == 0) return false;
  found_by_classic_ = classic_on_local_threshold_of(disc);
  return found_by_classic_;
}

// findChessboardCorners (no flags) on one binarisation of raw8_(region) against its local mean,
// the block a fifth of the region's smaller side, the offset 5 (classic_on_local_threshold), its
// grid in raw pixels and checked as try_classic's (classic_grid_kept).
bool GridSearch::classic_on_local_threshold_of(const cv::Rect& region) {
  const int block = cvRound(0.2 * std::min(region.width, region.height)) | 1;
  cv::Mat binary;
  cv::adaptiveThreshold(raw8_(region), binary, 255, cv::ADAPTIVE_THRESH_MEAN_C, cv::THRESH_BINARY,
                        block, 5);
  // Its two levels 236 and 246, not 0 and 255: the flagless call's histogram pass thresholds
  // between them (OpenCV 4.6 calibinit.cpp: two maxima, their mean), its fallback, a global
  // threshold at the mean - 10, then sees one level only and finds no quad in its 8 dilations (0
  // and 255 would give it the same binary image again): a failure 35 -> 20 ms on the renders and
  // KaidanOmni at 1280 x 1024, the same corners where it finds the board.
  binary.convertTo(binary, CV_8U, 10.0 / 255, 236);
  return classic_on(binary, region.tl());
}

// findChessboardCorners' corners sit where its dilated quads meet, up to a pixel or more from the
// corner on small blurred squares: farther than refine_corners lets a corner move (half its
// window). One cornerSubPix over the whole grid, its window ~0.35 x the smallest corner spacing,
// brings them to the saddle first (as OpenCV's users do); a corner that runs more than half a
// spacing keeps its start.
void GridSearch::start_from_classic() {
  const double spacing = smallest_spacing(cv::Size(board_.cols, board_.rows), found_);
  const int window = std::clamp(static_cast<int>(0.35 * spacing), 2, options_.max_subpix_window);
  std::vector<cv::Point2f> refined = found_;
  cv::cornerSubPix(gray_, refined, cv::Size(window, window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
  corners_.clear();
  for (size_t k = 0; k < found_.size(); ++k) {
    const cv::Point2f& p =
        cv::norm(refined[k] - found_[k]) < 0.5 * spacing ? refined[k] : found_[k];
    corners_.emplace_back(p.x, p.y);
  }
}

bool GridSearch::try_view(size_t i, bool exhaustive) {
  NamedView& v = views()[i];
  if (v.pixels.empty()) v.pixels = to_8bit(render_view(gray_, camera_, v.view));
  if (!exhaustive) ++views_searched_;
  return try_grid(v.pixels, &v.view, exhaustive ? GridMode::exhaustive : GridMode::quick, v.method);
}

// Whether view i (at a saddle cluster) can show the whole board asked, when the raw image's largest
// grid (raw_probe) can be a part of it (corners_board_can_add): only where every corner of that
// grid falls inside the view (lifted through the model the view is rendered through). The premise
// is board_roi's and board_of_other_size_in_raw's: the board, when present, contains that grid; so
// a view that cuts the grid cuts the board, and the quick search needs the whole board in view. It
// holds on any optics: it only compares the view's footprint with where the raw image shows the
// grid. Where the raw image shows no grid, or one the board cannot contain, every view is searched
// as before. Measured (docs/realdata.md, absent5): an absent board at 1280 x 1024 leaves out all 3
// views' quick searches on tests/data/realdata KaidanOmni 1, 3, 8, 15 (0.055-0.075 CPU s each), and
// no board found before is lost (native and fitted, every set and render).
bool GridSearch::view_can_hold_probe_grid(size_t i) {
  if (!options_.try_raw) return true;
  const RawProbe& probe = raw_probe();
  if (probe.size.area() == 0 || !corners_board_can_add(board_, probe.size)) return true;
  const PerspectiveView& view = views()[i].view;
  for (const cv::Point2f& p : probe.grid) {
    Eigen::Vector3d ray;
    if (!camera_.lift(Eigen::Vector2d(p.x, p.y), &ray)) return true;
    Eigen::Vector2d px;
    if (!view.pixel(ray, &px)) return false;
    if (!(px.x() >= 0 && px.y() >= 0 && px.x() <= view.size - 1 && px.y() <= view.size - 1)) {
      return false;
    }
  }
  return true;
}

bool GridSearch::try_raw(GridMode mode) {
  return options_.try_raw && try_grid(raw8_, nullptr, mode, "raw image");
}

// Through a mirror, the raw image's wide search (GridMode::wide) before the views at saddle
// clusters: on tests/data/realdata KaidanOmni it finds the 16 boards in 30-60 ms each, where
// those views find none and the quick search misses 9 after 60-90 ms (realdata_detect
// --classic-through-mirror 1: KaidanOmni 0.33 -> 0.14 CPU s per image, MiniOmni 0.27 -> 0.25);
// its failures cost about twice the quick search's (an absent board, --absent 2 --fit
// 1280x1024: KaidanOmni 1.00 -> 1.15 s). Its grid is refined at once, and looked for again in a
// view where the refinement could not reach a corner (refined_or_again_in_view: KaidanOmni17's
// corner 1.6 px off). A grid of another size is not taken as the size seen (it took VMRImage2's
// 7x6 for 6x8): the caller clears other_sizes_ and runs the quick search after the views, as
// without a mirror. Returns the method, or empty.
std::string GridSearch::raw_wide_search() {
  if (!try_raw(GridMode::wide)) return "";
  return "raw image, wide search" + refined_or_again_in_view();
}

// The raw probe's grid's spacing (raw pixels), the squares seen where the board can be: through a
// mirror its smallest (smallest_spacing), without one that of its interior (interior_grid_spacing:
// its border's corners off the board were 0-14 px apart on tests/data/realdata Fisheye190deg at
// 1280 x 817, which made the raw image's exhaustive search sample the whole image at twice its
// resolution, 0.4-0.5 CPU s more per absent board). Through a mirror not measured (the smallest
// is kept).
double GridSearch::probe_spacing() {
  const RawProbe& probe = raw_probe();
  return options_.mirror_reflection ? smallest_spacing(probe.size, probe.grid)
                                    : interior_grid_spacing(probe.size, probe.grid);
}

// The raw probe's grid (raw_probe) when it has the board's size and take_grid keeps it: the raw
// image's exhaustive search for any grid has then found the board. Tried once.
bool GridSearch::take_raw_probe_grid() {
  if (probe_grid_tried_ || raw_probe().problem != kBoardsSize) return false;
  probe_grid_tried_ = true;
  found_ = raw_probe().grid;
  if (!take_grid(board_views::in_board_rows(board_, raw_probe().size, &found_), nullptr,
                 "raw image")) {
    return false;
  }
  method_suffix_ = " for any grid";
  return true;
}

// The raw image's exhaustive search for the board, within board_roi when the raw probe's grid
// bounds where the board can lie: a crop of the raw image equalized whole (as
// CALIB_CB_NORMALIZE_IMAGE equalizes it), so that the crop's pixels are the whole image's. The
// search's CPU grows with the area searched (its CALIB_CB_ACCURACY samples the image at twice
// the resolution): 0.9 s on a wrong --board's 1280 x 1024 image (issue 26).
bool GridSearch::try_raw_exhaustive() {
  if (!options_.try_raw) return false;
  if (take_raw_probe_grid()) return true;
  // CALIB_CB_ACCURACY (the image sampled at twice its resolution: 3 x the CPU) finds the grids of
  // small squares; not where the board can be around the raw probe's grid and its squares are
  // large.
  const bool large_squares =
      corners_board_can_add(board_, raw_probe().size) && probe_spacing() >= kLargeSquarePx;
  // Without the upsampling over the whole image this is the raw image's wide search, which failed
  // (raw_wide_for_quick); over a part of it (board_roi, field_roi) it is that search confined to
  // bound its CPU, which the wide search has spent already.
  if (raw_wide_tried_ && large_squares) return false;
  const int flags = cv::CALIB_CB_EXHAUSTIVE | (large_squares ? 0 : cv::CALIB_CB_ACCURACY);
  cv::Rect roi = board_roi();
  if (roi.area() == 0) roi = cv::Rect(0, 0, raw8_.cols, raw8_.rows);
  roi &= field_roi();
  cv::Mat equalized;
  cv::equalizeHist(raw8_, equalized);
  const cv::Size size = find_grid(equalized(roi).clone(), board_, flags, &found_);
  for (cv::Point2f& p : found_) {
    p += cv::Point2f(static_cast<float>(roi.x), static_cast<float>(roi.y));
  }
  return take_grid(size, nullptr, "raw image");
}

// Through a mirror, right after the raw image's wide search failed: the raw image's exhaustive
// search for the board (try_raw_exhaustive) where the raw probe's grid is the board but for one
// line of corners (corners_board_can_add), the checker pattern going on beyond it (no light
// margin), and the search can be confined around it (board_roi). On tests/data/realdata MiniOmni 6
// and 12 (6x11 of 11x7: a line of squares of about 10 px, near the rim, that only the upsampling
// finds) it found the board after the views at saddle clusters and their probes of another size,
// which found nothing there for 0.15-0.2 CPU s. It runs after board_of_other_size_in_raw (a
// wrong --board named from that grid ends the search first), and not where the grid lacks more
// than one line (realdata_detect's absent boards, two columns and a row more than the board:
// render5's 9x6, whose raw probe sees no light margin, cost 0.24 -> 0.74 s searched here, before
// the view at a saddle cluster named it). A search that fails here is not run again at step 5b.
bool GridSearch::raw_exhaustive_around_part() {
  if (!options_.try_raw) return false;
  const RawProbe& probe = raw_probe();
  const std::optional<std::pair<int, int>> add = corners_board_can_add(board_, probe.size);
  if (probe.problem != board_views::kNoLightMargin || !add || add->first + add->second > 1 ||
      board_roi().area() == 0) {
    return false;
  }
  raw_exhaustive_tried_ = true;
  return try_raw_exhaustive();
}

// Where in the raw image the board can lie when the raw probe's grid (raw_probe) is a part of it:
// the grid extended along each of its lines by the most corners the board can add there (the
// board's sides laid along the grid's either way round, each at least as long as the grid's; none
// beyond a side where the checker pattern surely ends, RawProbe::ends: the board goes on only
// where its pattern does) and kRoiMarginSquares more for the board's margin, which
// findChessboardCornersSB needs, each kRoiGrowth x the spacing at the grid's border. Empty (the
// whole image is searched) when the probe saw no grid, when the grid fits the board neither way
// round (it is no part of it) or when the region is most of the image.
cv::Rect GridSearch::board_roi() {
  const RawProbe& probe = raw_probe();
  const int cols = probe.size.width, rows = probe.size.height;
  if (cols * rows == 0) return {};
  const std::optional<std::pair<int, int>> add = corners_board_can_add(board_, probe.size);
  if (!add) return {};
  const auto [add_along, add_across] = *add;
  using board_views::GridSide;
  const auto reach = [&](GridSide side, int corners) {
    return static_cast<float>(kRoiGrowth * ((probe.ends[side] ? 0 : corners) + kRoiMarginSquares));
  };
  const auto at = [&](int r, int c) { return probe.grid[r * cols + c]; };
  // Each corner on the grid's border pushed out along the line(s) that end there (the sides of a
  // board seen through a mirror are arcs: their middles reach beyond the outer corners).
  std::vector<cv::Point2f> reached;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const cv::Point2f p = at(r, c);
      cv::Point2f along(0, 0), across(0, 0);
      if (c == 0) along = (p - at(r, 1)) * reach(GridSide::kFirstColumn, add_along);
      if (c == cols - 1) along = (p - at(r, cols - 2)) * reach(GridSide::kLastColumn, add_along);
      if (r == 0) across = (p - at(1, c)) * reach(GridSide::kFirstRow, add_across);
      if (r == rows - 1) across = (p - at(rows - 2, c)) * reach(GridSide::kLastRow, add_across);
      for (const cv::Point2f& q : {p, p + along, p + across, p + along + across}) {
        reached.push_back(q);
      }
    }
  }
  cv::Rect roi = cv::boundingRect(reached) & cv::Rect(0, 0, raw8_.cols, raw8_.rows);
  // The region's top left on multiples of kRoiAlignPx.
  const int x0 = roi.x / kRoiAlignPx * kRoiAlignPx, y0 = roi.y / kRoiAlignPx * kRoiAlignPx;
  roi = cv::Rect(x0, y0, roi.br().x - x0, roi.br().y - y0);
  if (roi.area() > kRoiMaxAreaFraction * raw8_.size().area()) return {};
  return roi;
}

// The part of the raw image where a board can be seen: the bounding box of the circle found in the
// image (circle_: nothing is imaged beyond a mirror's border or a lens's image circle), 2 px
// wider, its top left on multiples of kRoiAlignPx (board_roi's reason); the whole image when no
// circle was found. The exhaustive search's CPU grows with the area it searches: on
// tests/data/realdata KaidanOmni at 1280 x 960 (circles of radius 446-480 px) a wrong --board's
// whole-image search (0.7-0.75 CPU s) covers about a quarter less.
cv::Rect GridSearch::field_roi() const {
  const cv::Rect image(0, 0, raw8_.cols, raw8_.rows);
  if (!circle_) return image;
  const double r = circle_->radius_px + 2;
  const int x0 = std::max(0, static_cast<int>(std::floor(circle_->centre.x() - r)));
  const int y0 = std::max(0, static_cast<int>(std::floor(circle_->centre.y() - r)));
  const int x1 = static_cast<int>(std::ceil(circle_->centre.x() + r)) + 1;
  const int y1 = static_cast<int>(std::ceil(circle_->centre.y() + r)) + 1;
  const int ax = x0 / kRoiAlignPx * kRoiAlignPx, ay = y0 / kRoiAlignPx * kRoiAlignPx;
  return cv::Rect(ax, ay, x1 - ax, y1 - ay) & image;
}

// The grid found in the raw image (corners_) looked for again, quickly, in a view as wide as the
// ring's centred on it, where its squares are larger and its lines straight: its corners are then
// the view's (the raw image's exhaustive search left a corner of tests/data/realdata KaidanOmni17,
// squares of 7 px, 1.5 px off, where the refinement's window cannot reach). Returns the method's
// suffix when the view's grid is kept, else keeps the raw grid.
std::string GridSearch::again_in_view_on_grid() {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector2d& px : corners_) {
    Eigen::Vector3d ray;
    if (!camera_.lift(px, &ray)) return "";
    sum += ray.normalized();
  }
  const PerspectiveView view =
      make_view(sum.normalized(), options_.view_fov_deg, options_.view_size_px);
  const std::vector<Eigen::Vector2d> raw = corners_;
  const std::string method = "view centred on it";
  if (try_grid(to_8bit(render_view(gray_, camera_, view)), &view, GridMode::quick, method)) {
    return ", then the " + method;
  }
  corners_ = raw;
  return "";
}

// The grid found in the raw image (corners_) refined as the detector refines every grid
// (refine_detected_corners, corners_refined_); where the refinement left a corner where it
// started (every fit refused it: a start farther than the windows reach), the grid is looked for
// again in a view centred on it instead (again_in_view_on_grid), whose corners detect refines.
// On tests/data/realdata only KaidanOmni17's wide grid keeps corners so (2, 1.5-1.6 px from the
// view's, squares of 7 px); the view was tried before on every grid not
// repaired_grid_consistent (7 of KaidanOmni's 16 wide grids, 2 of MiniOmni's, and every grid of
// the exhaustive search), where it moved no corner by more than 0.06 px once refined and cost
// 45-65 ms (KaidanOmni4 and 16: 0.11-0.12 s per image). Returns again_in_view_on_grid's suffix.
std::string GridSearch::refined_or_again_in_view() {
  // In BoardSpec order first, as detect refines every grid (the refinement's result depends a
  // little on the order: MiniOmni's calibration rms 0.4333 -> 0.4336 px refined in the search's).
  std::vector<Eigen::Vector2d> start = corners_;
  order_board_corners(gray_, board_, camera_.gamma_u() * camera_.gamma_v() < 0, &start);
  std::vector<Eigen::Vector2d> refined = start;
  refine_detected_corners(gray_, board_, options_, camera_, &refined);
  bool every_corner_moved = true;
  for (size_t k = 0; k < refined.size(); ++k) every_corner_moved &= refined[k] != start[k];
  std::string suffix = every_corner_moved ? "" : again_in_view_on_grid();
  if (suffix.empty()) {
    corners_ = std::move(refined);
    corners_refined_ = true;
  }
  return suffix;
}

// Where the light margin of a whole board is looked for, squares beyond its outer corners
// (MultiBoardOptions::margin_check_squares' default).
constexpr double kWholeBoardMargin = 1.25;

// Why the largest grid in the view (findChessboardCornersSB for any grid of at least 3 x 3) is not
// a whole board (its light margin all around) of another size than the one asked; empty when it
// is (*size, *grid: the grid; its size is empty when there is none).
std::string GridSearch::other_size_problem(const cv::Mat& pixels8, cv::Size* size,
                                           std::vector<cv::Point2f>* grid, int extra_flags) const {
  cv::Mat meta;
  *size = cv::Size();
  if (!find_chessboard_corners_sb(pixels8, cv::Size(3, 3), grid,
                                  cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_LARGER | extra_flags,
                                  &meta) ||
      meta.empty() || meta.total() != grid->size()) {
    return "no grid";
  }
  *size = cv::Size(meta.cols, meta.rows);
  if (*size == cv::Size(board_.cols, board_.rows) || *size == cv::Size(board_.rows, board_.cols)) {
    return kBoardsSize;
  }
  const cv::Mat h = board_views::grid_homography(size->width, size->height, *grid);
  if (h.empty()) return "no homography";
  return board_views::margin_problem(pixels8, size->width, size->height, h, kWholeBoardMargin);
}

// A whole board of another size than the one asked, in view i: the size asked is then wrong. A
// grid whose margin leaves the view (the views at saddle clusters are narrow) is looked at again
// in a view as wide as the ring's centred on it, through a mirror. Both are probed at kProbeScale
// of the view's side (the view downsampled, the wide view rendered so). Why that holds on other
// optics: the probe never finds the board asked, it only names a whole board of another size with
// its light margin all around, which ends the search; a board it misses at that sampling leaves
// the reason unnamed and the search goes on as before. The views at saddle clusters are sampled
// 1.5 x finer than the raw image (candidate_zoom), so at half their side still at 0.75 x the raw
// image's, where the raw probe (full resolution) has looked for grids already. Measured: the
// same boards found (the per-image method lines) on every real set and render, native and fitted
// to 1280 x 1024; an absent board (realdata_detect --absent 2) names the same boards and
// VMRImage0's 7x6 besides (its wide view), the probes 0.20-0.25 -> 0.03-0.08 CPU s on KaidanOmni
// 3, 8, 15 and VMRImage0 at 1280 x 960 (docs/realdata.md, absent4).
bool GridSearch::whole_board_of_other_size(size_t i) {
  NamedView& v = views()[i];
  if (v.pixels.empty()) v.pixels = to_8bit(render_view(gray_, camera_, v.view));
  cv::Size size;
  std::vector<cv::Point2f> grid;
  cv::Mat probed;
  cv::resize(v.pixels, probed, cv::Size(), kProbeScale, kProbeScale, cv::INTER_AREA);
  std::string problem = other_size_problem(probed, &size, &grid);
  std::string where = "the " + v.method;
  // Through a mirror only: without one the wide views of the approximate model cost more than
  // they name (tests/data/realdata Fisheye190deg: an absent board 2.8 -> 3.7 s, none named).
  if (problem == board_views::kMarginLeavesView && options_.mirror_reflection) {
    cv::Point2f middle(0, 0);
    for (const cv::Point2f& p : grid) middle += p / static_cast<float>(grid.size());
    // From the downsampled view's pixels to the view's (pixel centres: cv::INTER_AREA).
    const cv::Point2f centre(0.5F, 0.5F);
    middle = (middle + centre) / static_cast<float>(kProbeScale) - centre;
    const PerspectiveView wide =
        make_view(v.view.ray(middle.x, middle.y).normalized(), options_.view_fov_deg,
                  static_cast<int>(kProbeScale * options_.view_size_px));
    problem = other_size_problem(to_8bit(render_view(gray_, camera_, wide)), &size, &grid);
    where = "view centred on the grid seen in the " + v.method;
  }
  if (!problem.empty()) return false;
  other_sizes_.push_back(std::to_string(size.width) + "x" + std::to_string(size.height) +
                         " with its margin all around in the " + where);
  return true;
}

// Per side of a grid (raw pixels, BoardSpec order; indexed by board_views::GridSide), whether it
// lies clear of the rim: 1.5 squares beyond each of the side's two outer corners, away from the
// grid (the farthest that sides_ending looks), the model still sees a direction inside the
// mirror's field (Zs above rim_zs). A checker pattern seen to end at the rim may go on beyond it.
std::array<bool, 4> GridSearch::sides_clear_of_rim(
    const BoardSpec& grid, const std::vector<Eigen::Vector2d>& corners) const {
  const int last_r = grid.rows - 1, last_c = grid.cols - 1;
  const auto at = [&](int r, int c) { return corners[grid.index(r, c)]; };
  const auto beyond_in_field = [&](const Eigen::Vector2d& corner, const Eigen::Vector2d& inward) {
    const Eigen::Vector2d beyond = corner + 1.5 * (corner - inward);
    Eigen::Vector3d ray;
    return inside(gray_, beyond, 1) && camera_.lift(beyond, &ray) &&
           ray.normalized().z() > options_.rim_zs;
  };
  // Each side: its two outer corners, each with its neighbour inward across the side.
  const auto side = [&](int r0, int c0, int r1, int c1, int dr, int dc) {
    return beyond_in_field(at(r0, c0), at(r0 + dr, c0 + dc)) &&
           beyond_in_field(at(r1, c1), at(r1 + dr, c1 + dc));
  };
  return {side(0, 0, 0, last_c, 1, 0), side(last_r, 0, last_r, last_c, -1, 0),
          side(0, 0, last_r, 0, 0, 1), side(0, last_c, last_r, last_c, 0, -1)};
}

const GridSearch::RawProbe& GridSearch::raw_probe() {
  if (!raw_probe_) {
    raw_probe_.emplace();
    raw_probe_->problem =
        other_size_problem(raw8_, &raw_probe_->size, &raw_probe_->grid, cv::CALIB_CB_EXHAUSTIVE);
    if (raw_probe_->size.area() > 0) {
      const BoardSpec seen{raw_probe_->size.width, raw_probe_->size.height, 1.0};
      std::vector<Eigen::Vector2d> corners;
      for (const cv::Point2f& p : raw_probe_->grid) corners.emplace_back(p.x, p.y);
      const std::array<bool, 4> ends = board_views::sides_ending(gray_, seen, corners);
      const std::array<bool, 4> clear = sides_clear_of_rim(seen, corners);
      // Where no rim was seen (rim_guessed_: the image's inscribed circle; tests/data/realdata
      // VMRImage, MiniOmni and the fisheye sets), a side beyond that guess still ends where the
      // squares two rows out show the image's light: the rim test guards against the black beyond
      // a rim looking like the pattern's end, and light is no rim's black. At 1280 x 1024 this
      // names VMRImage6 and Fisheye1_ 12, 13 and 15 (whole 7x6 and 8x6 boards cut only by the
      // guess: 0.8-1.0 -> 0.3-0.35 CPU s each), MiniOmni12 (11x7, the light beyond its first
      // column).
      const std::array<bool, 4> light = board_views::sides_light_beyond(gray_, seen, corners);
      for (size_t k = 0; k < ends.size(); ++k) {
        raw_probe_->ends[k] = ends[k] && (clear[k] || (rim_guessed_ && light[k]));
      }
    }
  }
  return *raw_probe_;
}

// Whether the board can contain a grid (the raw probe's, of another size) whose checker pattern
// surely ends at the sides marked in `ends` (indexed by board_views::GridSide): laid along the
// grid either way round, each of its sides at least as long as the grid's, it must go on beyond
// the grid across each of the grid's lines it is longer on, which it cannot where the pattern ends
// on both sides. True when it fits the grid neither way round (it is then no part of it).
bool board_can_contain(const BoardSpec& board, cv::Size size, const std::array<bool, 4>& ends) {
  using board_views::GridSide;
  const bool columns_end = ends[GridSide::kFirstColumn] && ends[GridSide::kLastColumn];
  const bool rows_end = ends[GridSide::kFirstRow] && ends[GridSide::kLastRow];
  bool fits = false;
  for (const auto& [along, across] :
       {std::pair{board.cols, board.rows}, {board.rows, board.cols}}) {
    if (along < size.width || across < size.height) continue;
    fits = true;
    if (!(along > size.width && columns_end) && !(across > size.height && rows_end)) return true;
  }
  return !fits;
}

// Right after the classic detector and (through a mirror) the raw image's wide search fail: the
// largest grid in the raw image (raw_probe: findChessboardCornersSB's exhaustive search for any
// grid of at least 3 x 3) names a board of another size, and the search ends, where the board
// asked cannot be that grid or contain it: where the checker pattern surely ends at it
// (RawProbe::ends: board_views::sides_ending, clear of the rim or light beyond) on every side, or
// on both sides of each way the board is longer than it (board_can_contain). A wrong --board is
// then reported without the views (tests/data/realdata KaidanOmni and MiniOmni show no light margin
// around their boards, which the views' probe needs: whole_board_of_other_size). Measured on every
// real set and render, native and fitted to 1280 x 1024, with and without a mirror: no board found
// before is lost (docs/realdata.md; without a mirror the sides cut by the image circle are not
// clear of it).
bool GridSearch::board_of_other_size_in_raw() {
  const auto& [problem, size, grid, ends] = raw_probe();
  if (size.area() == 0 || problem == kBoardsSize) return false;
  const bool whole = std::all_of(ends.begin(), ends.end(), [](bool e) { return e; });
  if (!whole && board_can_contain(board_, size, ends)) return false;
  const std::string seen_size = std::to_string(size.width) + "x" + std::to_string(size.height);
  other_sizes_.push_back(
      seen_size +
      (whole ? ", the checker pattern ending there on every side, in the raw image"
             : " in the raw image, the checker pattern ending there on both sides of each way a "
               "board of " +
                   std::to_string(board_.cols) + "x" + std::to_string(board_.rows) +
                   " would go on beyond it"));
  return true;
}

// Whether the ring of views and the exhaustive search of views run, after the raw image's
// searches failed: only when the raw image was not searched (try_raw false) or shows no grid at
// all (raw_probe). Where the raw image shows a grid that its quick and exhaustive searches did not
// take for the board, the views found none either: on tests/data/realdata (65 images, with and
// without a mirror, the board asked and a wrong one), realdata_detect's renders and the tests'
// renders (catadioptric and wide-angle), no board the raw image's searches missed, and they cost
// 1.5-2.7 CPU s of a wrong --board's 2-4 s (issue 26).
bool GridSearch::fallback_views_searched() {
  return !options_.try_raw || raw_probe().size.area() == 0;
}

// Through a mirror, whether the raw image's exhaustive search for the board (upsampled:
// try_raw_exhaustive) runs once the classic detector, the raw image's wide search, its largest
// grid (raw_probe), the exhaustive search around a part of the board (raw_exhaustive_around_part)
// and the views at saddle clusters failed: as the ring (fallback_views_searched), only where the
// raw image was not searched or shows no grid at all. Where it shows a grid, that search found no
// board the others missed (natively and fitted to 1280 x 1024, with and without
// --classic-through-mirror, on tests/data/realdata's three catadioptric sets and realdata_detect's
// renders; the board tests' renders), and it was 0.4-0.8 CPU s of a wrong --board's 1.4-1.8 s
// at 1280 x 960 (KaidanOmni 1, 3, 8, 15, VMRImage0; docs/realdata.md, absentomni). Why on other
// optics too: it is the wide search (the same exhaustive findChessboardCornersSB on the same
// equalized pixels) with the image sampled at twice its resolution, which adds grids of small
// squares only; a board the wide search misses for its small squares shows its larger squares to
// the raw probe (the same search at the same resolution) as a part of it, and the exhaustive
// search around that part (raw_exhaustive_around_part, upsampled) finds it where the part lacks
// one line (MiniOmni 6, 8, 12, their rim's squares of about 10 px). Left: a board of which more
// than one line has squares too small for the wide search (none on the sets). Records the skip
// for failure_reason.
bool GridSearch::raw_exhaustive_past_probe() {
  raw_exhaustive_skipped_ = !fallback_views_searched();
  return !raw_exhaustive_skipped_;
}

// Whether the quick search in the views at saddle clusters runs (before the raw image's quick
// search). Through a mirror, or with a camera given (options.camera: the views are then true
// perspective views), always: through a mirror they find boards that the raw image's searches
// miss (tests/data/realdata VMRImage's, realdata_detect's renders). Without a mirror and without a
// camera only as the ring (fallback_views_searched: where the raw image shows no grid at all).
// There the raw image is the lens's own image and the model behind a view is a guess
// (approximate_camera: xi = 1, its rim on the image circle found or the image's inscribed circle),
// so a view straightens the board's lines only as far as the lens happens to fit that guess,
// while the raw image's own searches (findChessboardCornersSB, wide and exhaustive) take the
// lens's distortion as it is, whatever its law. Measured without a mirror (tests/data/realdata's
// fisheye sets natively and fitted to 1280 x 1024, the board asked and a wrong one; board_tests'
// and CliWideAngle's wide-angle renders): no board found by a view at a saddle cluster that the
// raw image's searches after it miss, and an absent board paid the three views 0.15-0.3 CPU s at
// 1280 x 1024 (docs/realdata.md, absentfish).
bool GridSearch::saddle_views_searched() {
  return options_.mirror_reflection || options_.camera || fallback_views_searched();
}

// Without a mirror, where no view at a saddle cluster was searched (saddle_views_searched), the raw
// image's wide search (GridMode::wide: findChessboardCornersSB with CALIB_CB_EXHAUSTIVE, as
// through a mirror) in place of its quick search: both search the same raw image for the board;
// where the wide search fails, it is the same call as the raw image's exhaustive search without
// CALIB_CB_ACCURACY over the whole image (the image equalized first, as CALIB_CB_NORMALIZE_IMAGE
// does: the same corners, bit for bit, on tests/data/realdata's fisheye images), which
// try_raw_exhaustive then does not repeat. Where the quick search found the board the wide one
// does too, at its cost (on tests/data/realdata the one such board, Fisheye190deg4 at 752 x 480:
// 0.046 s each); where it fails it costs more (0.12-0.13 against 0.07-0.10 s there), but an
// absent board no longer pays both (at 1280 x 817: the quick search 0.11-0.17 s before the
// exhaustive one). At 1280 x 817 it finds Fisheye190deg6, which no search found there before.
bool GridSearch::raw_wide_for_quick() {
  return !options_.mirror_reflection && !saddle_views_searched();
}

std::string GridSearch::classic() {
  if (classic_tried_) return "";
  classic_tried_ = true;
  found_by_classic_ = try_classic();
  return found_by_classic_ ? "raw image (findChessboardCorners)" : "";
}

std::string GridSearch::run() {
  // 1. OpenCV's classic detector on the raw image; 2. the quick search (findChessboardCornersSB)
  // in the views at saddle clusters (those that do not cut the raw image's largest grid:
  // view_can_hold_probe_grid), 3. in the raw image; each stops at the first grid larger than the
  // board (the board asked for is not the one in view).
  if (std::string method = classic(); !method.empty()) return method;
  // Through a mirror, 3 comes first as the wide search (raw_wide_search).
  bool raw_quick = !options_.mirror_reflection;
  // 1b. Through a mirror, the classic detector again on the disc's local threshold.
  if (!raw_quick && classic_on_local_threshold()) {
    return "raw image (findChessboardCorners, local threshold)";
  }
  if (!raw_quick) {
    if (std::string method = raw_wide_search(); !method.empty()) return method;
    raw_quick = !other_sizes_.empty();
    other_sizes_.clear();
  }
  // 5 (below) first: the raw image's largest grid naming a board of another size ends the search
  // before the views.
  if (options_.try_raw && board_of_other_size_in_raw()) return "";
  // 3b. Through a mirror, where that grid is the board but for one line, the raw image's
  // exhaustive search (5b) around it now (raw_exhaustive_around_part).
  if (options_.mirror_reflection && !raw_quick && raw_exhaustive_around_part()) {
    return "raw image, exhaustive search" + method_suffix_ + refined_or_again_in_view();
  }
  // Without a mirror, the raw probe's grid when it is the board (raw_probe's exhaustive search has
  // found it in the raw image): taken before the views and the raw image's quick search, which
  // searched for it again (tests/data/realdata Fisheye190deg5: 0.34 -> 0.17 CPU s). Through a
  // mirror it is taken after them (try_raw_exhaustive).
  if (!options_.mirror_reflection && options_.try_raw && take_raw_probe_grid()) {
    return "raw image, exhaustive search" + method_suffix_;
  }
  const size_t candidates = saddle_views_searched() ? (views(), candidates_) : 0;
  for (size_t i = 0; i < candidates && other_sizes_.empty(); ++i) {
    if (!view_can_hold_probe_grid(i)) {
      ++views_cutting_probe_grid_;
      continue;
    }
    if (try_view(i, false)) return views_[i].method;
  }
  if (raw_quick && other_sizes_.empty()) {
    if (raw_wide_for_quick()) {
      raw_wide_tried_ = true;
      if (try_raw(GridMode::wide)) return "raw image, wide search";
    } else if (try_raw(GridMode::quick)) {
      return "raw image";
    }
  }
  // 4. A whole board of another size at a saddle cluster ends the search (a --board larger than
  // the board is reported without the ring of views and the exhaustive search: issue 26; the same
  // probe of the raw image named no more boards on tests/data/realdata VMRImage).
  // Without a mirror it stays after the ring (before it, Fisheye190deg's unfound views cost more).
  const bool probe_first = options_.mirror_reflection;
  for (size_t i = 0; i < candidates && other_sizes_.empty() && probe_first; ++i) {
    if (whole_board_of_other_size(i)) return "";
  }
  // 5. Through a mirror, the raw image's largest grid (an exhaustive search for any grid, a tenth
  // of the CPU of the exhaustive search for the board: 0.05 s against 0.55 s on
  // tests/data/realdata MiniOmni), a board of another size, has ended it right after the wide
  // search (a wrong --board on boards without a light margin, issue 26:
  // board_of_other_size_in_raw); 5b. else the raw image's exhaustive search for the board, only
  // where the raw image shows no grid (raw_exhaustive_past_probe; where it shows one, only the
  // probe's grid when it has the board's size): in a fifth of the ring's CPU (KaidanOmni: 0.3 s
  // against 1.5 s).
  const bool raw_exhaustive_first = options_.mirror_reflection;
  if (raw_exhaustive_first && other_sizes_.empty() && !raw_exhaustive_tried_ &&
      (raw_exhaustive_past_probe() ? try_raw_exhaustive() : take_raw_probe_grid())) {
    return "raw image, exhaustive search" + method_suffix_ + refined_or_again_in_view();
  }
  // 6. The quick search in the ring of views (when fallback_views_searched); 7. without a mirror
  // the probe of 4, only where the raw image shows no grid (fallback_views_searched: where it
  // shows one, the probe named no board on tests/data/realdata's fisheye sets, native or fitted to
  // 1280 x 1024, and cost 0.12-0.22 CPU s of a wrong --board's there); 8. the exhaustive search of
  // the first exhaustive_views views (when fallback_views_searched) and (without a mirror) of the
  // raw image.
  const bool fallback = other_sizes_.empty() && fallback_views_searched();
  for (size_t i = candidates; i < views_.size() && other_sizes_.empty() && fallback; ++i) {
    if (try_view(i, false)) return views_[i].method;
  }
  if (!other_sizes_.empty()) return "";
  for (size_t i = 0; i < candidates && !probe_first && fallback; ++i) {
    if (whole_board_of_other_size(i)) return "";
  }
  const size_t count =
      fallback ? std::min(views_.size(), static_cast<size_t>(options_.exhaustive_views)) : 0;
  for (size_t i = 0; i < count && other_sizes_.empty(); ++i) {
    if (try_view(i, true)) return views_[i].method + ", exhaustive search";
  }
  if (!raw_exhaustive_first && other_sizes_.empty() && try_raw_exhaustive()) {
    return "raw image, exhaustive search" + method_suffix_;
  }
  return "";
}

std::string GridSearch::failure_reason(const std::string& circle_note) const {
  std::ostringstream reason;
  reason << "no checkerboard of " << board_.cols << "x" << board_.rows << " inner corners found";
  if (!other_sizes_.empty()) {
    reason << ", but a checkerboard of " << other_sizes_[0]
           << ": is the board size (inner corners, --board) right?";
    return reason.str();
  }
  if (views_cutting_probe_grid_ > 0) {
    // Views at saddle clusters left out by view_can_hold_probe_grid.
    reason << " in " << views_searched_ << " of " << candidates_
           << " perspective views at saddle-point clusters (" << views_cutting_probe_grid_
           << " of them cutting the raw image's largest grid) nor in the raw image";
  } else if (views_searched_ == 0 && options_.try_raw) {
    reason << " in the raw image";  // no view searched (saddle_views_searched)
  } else {
    reason << " in " << views_searched_ << " perspective views (at saddle-point clusters"
           << (views_searched_ > candidates_ ? " and around the axis" : "")
           << (options_.try_raw ? ") nor in the raw image" : ")");
  }
  if (raw_exhaustive_skipped_) {
    reason << ", whose largest grid, " << raw_probe_->size.width << "x" << raw_probe_->size.height
           << ", is no whole board (its exhaustive search for the board not run)";
  }
  if (outside_count_ > 0) reason << " (" << outside_count_ << " found but outside the image)";
  if (parts_count_ > 0) {
    reason << " (" << parts_count_
           << " found as part of a larger checker pattern: is the board size right?)";
  }
  reason << circle_note << "; check the board size (inner corners), that the whole board is "
         << "visible, and that it is not too small";
  return reason.str();
}

}  // namespace

double interior_grid_spacing(cv::Size size, const std::vector<cv::Point2f>& grid) {
  if (size.width < 3 || size.height < 3 || (size.width - 2) * (size.height - 2) < 2) {
    return smallest_spacing(size, grid);
  }
  std::vector<cv::Point2f> inner;
  for (int r = 1; r + 1 < size.height; ++r) {
    for (int c = 1; c + 1 < size.width; ++c) inner.push_back(grid[r * size.width + c]);
  }
  return smallest_spacing(cv::Size(size.width - 2, size.height - 2), inner);
}

BoardDetection BoardDetector::detect(const cv::Mat& image) const {
  BoardDetection result;
  // to_8bit(gray), the same bits, made in the pass that scales gray (realdata_detect --repeat 5,
  // render0: 4.9 -> 4.5 ms with nth_value_bracketed's faster gathering; issue 26).
  cv::Mat gray8;
  const cv::Mat gray = to_gray_float(image, &gray8);
  // The contrast of the 8-bit image, which the search needs anyway: a fortieth of the float
  // image's CPU (0.04 against 1-2 ms at 1024 x 1024, issue 26); its rounding moves the standard
  // deviation by 0.5 / 255 at most.
  cv::Scalar mean, stddev;
  cv::meanStdDev(gray8, mean, stddev);
  if (stddev[0] < 0.01 * 255) {
    result.reason = "the image has no contrast (blank or saturated)";
    return result;
  }
  // The classic detector first, under the guessed model (guessed_camera: the mirror circle, 1.4-1.7
  // ms of a 4-11 ms detection on tests/data/realdata's small views, is looked for only where it
  // fails; result.circle is then empty). The classic detector itself needs no model; the model
  // only predicts a corner from its neighbours within 2 rows and columns (repaired_grid_consistent,
  // its threshold relative to the grid's own median distance) and straightens the board's lines
  // in a patch around each corner (refine_corners_gnomonic, whose bend_lines pass bends out the
  // curve a model leaves, from the corner's neighbours). Both are local: where the optics'
  // principal point is off the image centre or its rim not the inscribed circle (optics unlike
  // ours, a shifted sensor), the guess's error over a patch is a smooth map close to a
  // homography, which the refinement absorbs. Measured on renders with the principal point 0, 18
  // and 31 px off the centre (seeds 40-51, fastview): the mean corner error with the guess within
  // 0.00009 px of that with the circle's model (TheGuessedModelKeepsTheClassicCornersAccuracy).
  std::string circle_note;
  GridSearch search(gray, std::move(gray8), guessed_camera(gray.size(), options_), board_,
                    options_);
  std::string method = search.classic();
  if (method.empty()) {
    search.use_model(detection_camera(gray, options_, &result.circle, &circle_note), result.circle);
    method = search.run();
  }
  if (method.empty()) {
    result.reason = search.failure_reason(circle_note);
    return result;
  }
  const Camera& camera = search.camera();
  const bool mirrored = camera.gamma_u() * camera.gamma_v() < 0;
  std::vector<Eigen::Vector2d>& corners = search.corners();
  result.order_unambiguous = order_board_corners(gray, board_, mirrored, &corners);
  // The classic detector's grid is not repaired again: through a mirror try_classic has repaired
  // it (and refine_corners then moved no corner of tests/data/realdata's or realdata_detect's
  // renders far enough for the repair to act: the same calibration rms and corners; issue 26,
  // 0.25 ms per image); without one the approximate model is far off, and
  // repair_grid_outliers' predictions through it moved the classic corners of the fisheye set
  // Fisheye1 by up to 70 px to other saddles.
  BoardDetectionOptions refine_options = options_;
  if (search.found_by_classic()) refine_options.repair_outliers = false;
  if (!search.corners_refined()) {
    refine_detected_corners(gray, board_, refine_options, camera, &corners);
  }
  result.found = true;
  result.corners_px = std::move(corners);
  result.method = std::move(method);
  return result;
}

BoardDetection BoardDetector::from_outer_corners(
    const cv::Mat& image, const Camera& camera,
    const std::vector<Eigen::Vector2d>& outer_corners_px) const {
  if (outer_corners_px.size() != 4) {
    throw EstimationError("manual board: 4 outer corners are needed, got " +
                          std::to_string(outer_corners_px.size()));
  }
  const std::vector<Eigen::Vector3d> points = board_.points();
  const int last = board_.corner_count() - 1;
  const std::vector<Eigen::Vector3d> outer_points = {
      points[0], points[board_.cols - 1], points[last], points[board_.index(board_.rows - 1, 0)]};
  std::vector<Eigen::Vector3d> bearings(4);
  for (int k = 0; k < 4; ++k) {
    if (!camera.lift(outer_corners_px[k], &bearings[k])) {
      throw EstimationError("manual board: outer corner " + std::to_string(k) +
                            " does not lift to a ray under the camera model");
    }
  }
  BoardDetection result;
  const cv::Mat gray = to_gray_float(image);
  // Predict from the four corners and refine; then once more from the homography of every
  // refined corner, which corrects most of the model's error between the four.
  std::vector<Eigen::Vector3d> fit_bearings = bearings, fit_points = outer_points;
  for (int pass = 0; pass < 2; ++pass) {
    const Eigen::Matrix3d homography = sphere_homography(fit_bearings, fit_points);
    result.corners_px.clear();
    for (const Eigen::Vector3d& p : points) {
      Eigen::Vector2d px;
      if (!camera.project(homography * Eigen::Vector3d(p.x(), p.y(), 1), &px)) {
        result.reason = "the predicted grid leaves the model's image";
        return result;
      }
      result.corners_px.push_back(px);
    }
    refine_detected_corners(gray, board_, options_, camera, &result.corners_px);
    fit_bearings.assign(points.size(), Eigen::Vector3d::Zero());
    for (size_t k = 0; k < points.size(); ++k) {
      if (!camera.lift(result.corners_px[k], &fit_bearings[k])) {
        result.reason = "a refined corner does not lift under the camera model";
        return result;
      }
    }
    fit_points = points;
  }
  result.found = true;
  result.method = "manual (four outer corners)";
  result.order_unambiguous = true;  // the user's order
  return result;
}

}  // namespace omni3d
