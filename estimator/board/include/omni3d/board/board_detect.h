#pragma once
// Checkerboard detection in raw omnidirectional images (strongly distorted, small, any
// orientation, near the rim).
//
// 1. An approximate unified model: principal point at the mirror circle's centre, xi = 1, gamma
//    such that the rim (direction with Zs = rim_zs) falls on the circle (approximate_camera());
//    for the classic detector (step 2's first) the image's inscribed circle instead, the mirror
//    circle looked for only where it fails (BoardDetection::circle).
// 2. The search, in order (GridSearch in board_detect.cpp): cv::findChessboardCorners on the raw
//    image (OpenCV's classic detector, without flags: first on the box where the image can hold
//    a checkerboard where that box is small, checker_box.h, then on the whole image; then,
//    without a mirror only, with its
//    adaptive threshold; through a mirror too unless classic_through_mirror is off; its grid
//    refused when the checker pattern goes on beyond it, board_views::grid_continues, and through a
//    mirror when a corner still stands out from its neighbours' prediction once repaired,
//    repaired_grid_consistent: issue 26); through a mirror, cv::findChessboardCornersSB's wide
//    search on the raw image (CALIB_CB_EXHAUSTIVE without CALIB_CB_ACCURACY: as quick as the quick
//    search where both find the board, and it finds more; its grid refined at once
//    (refine_detected_corners) and looked for again in a view centred on it only where the
//    refinement left a corner where it started; a grid of another size it finds is left to the
//    quick search below: issue 26). Where they fail (with a mirror or without), the raw
//    image's largest grid (below) names a board of another size when the board asked cannot
//    contain it: the checker pattern ending there on every side, clear of the rim (where no rim
//    is seen, the image's light beyond it: issue 26), or on both
//    sides of each way the board is longer than it (a wrong --board in half a CPU second at 1280
//    x 1024 through a mirror, without the views: issue 26); through a mirror, where that grid is
//    the board but for one line, the checker pattern going on beyond it, the raw image's
//    exhaustive search confined around it (below) comes next (issue 26); without a mirror that
//    grid is then taken when it has the board's size (issue 26); then
//    cv::findChessboardCornersSB, quickly, on perspective
//    views rendered through that model centred where checker-like saddle points (negative Hessian
//    determinant) cluster, on the raw image itself (without a mirror, or where the wide search saw
//    a grid of another size), and on a ring of views around the mirror axis.
//    A grid larger than the board (CALIB_CB_LARGER) ends the search at once with its size in the
//    reason (a wrong --board is reported in a fraction of a second). A whole board of another size
//    (its light margin all around) in a view at a saddle cluster ends it too: through a mirror
//    before the ring of views, the grid looked at again in a wider view centred on it when its
//    margin leaves the view (without a mirror after the ring) (a --board larger than the board,
//    without the ring and the exhaustive search: issue 26). Through a mirror the raw image's
//    largest grid (an exhaustive search for any grid of at least 3 x 3, named above) is then
//    taken when it has the board's size; else the raw image's exhaustive search for the board,
//    confined to where the board can lie when that grid is a part of it, without the upsampling
//    (CALIB_CB_ACCURACY) where its squares are large (a grid it finds is refined, and looked for
//    again, quickly, in a view centred on it where a corner was left where it started, the view's
//    corners kept when it is found there). The
//    ring of views, and when the quick search saw no grid at all the exhaustive search of the first
//    few views, run only when the raw image shows no grid at all (or is not searched, try_raw
//    false): where it shows one that its searches did not take for the board, they found none on
//    the real sets and renders measured (issue 26). Without a mirror the raw image's exhaustive
//    search comes last.
// 3. The corners are mapped back to raw pixels through the same model and refined there with
//    cv::cornerSubPix, a window sized from the local corner spacing; then, by default, again in
//    local perspective patches under the same model (corner_refine.h), where the board's edges
//    are straight, and the gnomonic grid is kept (measured better at every point of
//    scenarios/corners/degradation_sweep.yaml; the former choice of the smoother grid,
//    choose_smoother_grid, is an option: near the rim the third differences of raw pixels measure
//    the mirror's curvature, and it kept cornerSubPix's grid on a board where it was 4 x worse,
//    issue 26). Between the two,
//    a corner far from its neighbours' prediction (a start off by more than cornerSubPix's window:
//    the quick search's corners are not always good) is refined again from that prediction
//    (repair_grid_outliers).
// 4. Order (order_board_corners): corner k = row * cols + col of BoardSpec, the board frame's z
//    pointing away from the viewer (x, y, z right-handed as seen from the front: in a non-mirrored
//    view x -> y turns clockwise on screen; the model's sign of gamma_u * gamma_v says whether the
//    raw image is mirrored). The 180-degree ambiguity is resolved by colour when cols + rows is
//    odd: the square between corners 0, 1, cols and cols + 1 is DARK (the sim's boards are so);
//    when cols + rows is even it remains (harmless for calibration, not for stereo).
//
//   const BoardSpec board{9, 6, 0.04};
//   BoardDetector detector(board, {});                 // options: views, mirror_reflection, ...
//   BoardDetection d = detector.detect(image);          // image: any cv::Mat from read_image
//   if (!d.found) std::cerr << d.reason;  else use d.corners_px (BoardSpec order)
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "omni3d/board/board.h"
#include "omni3d/board/corner_refine.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d {

struct BoardDetectionOptions {
  bool mirror_reflection = true;  // the raw image is seen through one mirror (gamma_v < 0)
  double rim_zs = -0.3;           // Zs of the rim's direction, for the approximate model
  int candidates = 3;  // views centred on the strongest saddle-point clusters, tried first
  double candidate_fov_deg = 70;               // their field of view
  double candidate_zoom = 1.5;                 // their focal length / the approximate model's gamma
  int view_count = 8;                          // then perspective views around the mirror axis
  std::vector<double> view_zs = {0.15, 0.55};  // Zs of the views' centres, tried in order
  double view_fov_deg = 100.0;                 // field of view of each perspective view
  int view_size_px = 640;                      // side of each perspective view
  // Also search the raw image: through a mirror its wide search before the views at saddle
  // clusters, and its quick search after them (without a mirror, or where the wide search saw a
  // grid of another size).
  bool try_raw = true;
  // First of all, cv::findChessboardCorners on the raw image (fast where the board is large and
  // the distortion mild: the boards OpenCV's classic detector finds are found at about its
  // speed). Through a mirror too unless classic_through_mirror is off, its grid kept there only
  // when repaired_grid_consistent (a render's classic grid had a corner 10 px off: CliStereo's
  // renders).
  bool try_classic = true;
  // On tests/data/realdata's catadioptric sets it gives the same boards and calibration rms as the
  // views at a fraction of their CPU (docs/realdata.md). It was off until the walkthrough
  // (tests/walkthrough) refined its rig's intrinsics jointly: with its two 3-view calibrations
  // held, corners a thousandth of a pixel apart moved its 5-frame SLAM drive from 7.8 % to 12.1 %
  // distance error (gate 10 %); jointly refined, 0.1 % with it and without (docs/walkthrough.md).
  bool classic_through_mirror = true;
  // The classic detector first on the box where the image can hold a checkerboard (its blocks
  // that look like checker corners, and a margin), where that box is small: the same boards, a
  // box's share of its CPU (issue 26).
  bool classic_in_checker_box = true;
  // Views (in the order above) searched a second time with CALIB_CB_EXHAUSTIVE when the quick
  // pass finds no grid at all and the raw image shows none (or try_raw is false), as the ring of
  // view_count views; it costs about a second per view (fail fast: issue 12).
  int exhaustive_views = 3;
  int max_subpix_window = 7;        // half-size limit of cornerSubPix's window, pixels
  bool repair_outliers = true;      // repair_grid_outliers after cornerSubPix
  bool gnomonic_refinement = true;  // then refine_corners_gnomonic under the detection's model
  CornerRefineOptions gnomonic;     // its options (its max_window: max_subpix_window)
  bool choose_smoother = false;     // keep the smoother of the two grids (choose_smoother_grid)
  // When set, used instead of the approximate model from the mirror circle.
  std::optional<UnifiedCamera<double>> camera;
  std::string invalid_reason() const;
};

struct BoardDetection {
  bool found = false;
  std::vector<Eigen::Vector2d> corners_px;  // BoardSpec order, raw pixels
  std::string method;                       // e.g. "perspective view 3 (azimuth 135 deg)"
  std::string reason;                       // why not found (empty when found)
  bool order_unambiguous = false;           // false when the 180-degree ambiguity remains
  // The mirror's border circle (find_mirror_circle), when looked for and found. BoardDetector
  // looks for it only where the classic detector (cv::findChessboardCorners, step 2's first)
  // does not find the board: where it does, circle is empty and the detection's model is the
  // guess (the image's inscribed circle). A set's circle (the principal point's start, a coverage
  // disc) is pipelines::set_mirror_circle's (pipelines/detect_images.h), looked for there in a
  // few images. MultiBoardDetector always looks for it (empty with options.camera).
  std::optional<MirrorCircle> circle;
};

// The approximate model of step 1.
UnifiedCamera<double> approximate_camera(const MirrorCircle& circle, double rim_zs,
                                         bool mirror_reflection);

// Empty when `board` can be searched for in images, else why not: OpenCV's
// findChessboardCornersSB needs more than 2 inner corners each way.
std::string undetectable_board_reason(const BoardSpec& board);

class BoardDetector {
 public:
  // Throws EstimationError for an invalid or undetectable board, std::invalid_argument for
  // invalid options (io/include/omni3d/io/error.h).
  BoardDetector(BoardSpec board, BoardDetectionOptions options);

  BoardDetection detect(const cv::Mat& image) const;

  // Manual mode (the paper's tool): the four outer corners in raw pixels, in the order corner 0,
  // corner cols-1, the last corner, corner (rows-1)*cols. The grid is predicted through a
  // homography on the sphere under `camera` and refined with cornerSubPix (and in gnomonic
  // patches under `camera` when gnomonic_refinement).
  BoardDetection from_outer_corners(const cv::Mat& image, const UnifiedCamera<double>& camera,
                                    const std::vector<Eigen::Vector2d>& outer_corners_px) const;

  const BoardSpec& board() const { return board_; }

 private:
  BoardSpec board_;
  BoardDetectionOptions options_;
};

// Reorders a row-major cols x rows grid (as findChessboardCornersSB returns it, from any of its
// corners) into BoardSpec order as described above. gray: float image of the same pixels.
// raw_mirrored: the pixels are seen through a mirror. Returns whether the 180-degree ambiguity was
// resolved.
bool order_board_corners(const cv::Mat& gray, const BoardSpec& board, bool raw_mirrored,
                         std::vector<Eigen::Vector2d>* corners);

// cornerSubPix on each corner with a window of ~0.35 x its distance to the nearest neighbour.
void refine_corners(const cv::Mat& gray, const BoardSpec& board, int max_window,
                    std::vector<Eigen::Vector2d>* corners);

// Corners (BoardSpec order, raw pixels, refined by refine_corners) that are far from where their
// neighbours put them are refined again by cornerSubPix from there, worst first. The prediction
// of corner (r, c): the homography on the sphere under `camera` (the detection's approximate
// model) through the corners within 2 rows and 2 columns of it, itself left out. Far: more than
// kRepairFactor times the grid's median distance to the predictions and more than kRepairMinPx.
// A corner whose cornerSubPix from the prediction is refused (it runs more than half its window)
// keeps its position: a corner is moved only to where cornerSubPix finds one, never to a
// prediction; and not to another saddle: a corner found more than 0.6 of a spacing from the
// grid's is taken only where the grid's had no saddle (a start in the middle of a square, 0.71 of
// a spacing off). At most a quarter of the corners; returns how many were moved. Needs no truth: on
// tests/data/realdata MiniOmni the quick search's start of a corner at a board's end is off by up
// to 8 px (docs/realdata.md).
inline constexpr double kRepairFactor = 3.0;
inline constexpr double kRepairMinPx = 2.0;
int repair_grid_outliers(const cv::Mat& gray, const BoardSpec& board,
                         const UnifiedCamera<double>& camera, int max_window,
                         std::vector<Eigen::Vector2d>* corners);

// Whether a grid (raw pixels, BoardSpec order or any of the board's row-major orders, as the
// detectors find it) is consistent under `camera` once repaired:
// repair_grid_outliers, then no corner farther from its neighbours' prediction than the repair's
// threshold (kRepairFactor x the median distance, at least kRepairMinPx). *corners is repaired
// when true, unchanged when false. Through a mirror the classic detector's grid is kept only so (a
// render's classic grid had a corner 10 px off: CliStereo).
bool repaired_grid_consistent(const cv::Mat& gray, const BoardSpec& board,
                              const UnifiedCamera<double>& camera, int max_window,
                              std::vector<Eigen::Vector2d>* corners);

// The smallest distance between neighbouring corners of a row-major grid of `size` (cols x rows)
// among its interior corners (those with a neighbour on every side), or among all of its corners
// when fewer than two lie inside. cv::findChessboardCornersSB grows its grid from a seed outward
// and, with CALIB_CB_LARGER, adds rows and columns on its border that it checks from one side
// only: there its grids leave the board (tests/data/realdata Fisheye190deg 2, 6 and 7 asked as
// 9x7 at 1280 x 817: the raw image's largest grids, 3x8 and 3x5, have border corners 0-14 px from
// a neighbour, two of them on one point, off the board, where the corners between lie 55-130 px
// apart on its squares). Such corners measure no square (two corners of a board never coincide).
// Without a mirror the detector takes the squares seen near that grid from it (whether the raw
// image's exhaustive search samples the image at twice its resolution).
double interior_grid_spacing(cv::Size size, const std::vector<cv::Point2f>& grid);

// The detectors' whole refinement of a found grid (BoardSpec order, raw pixels): refine_corners
// with options.max_subpix_window, repair_grid_outliers when options.repair_outliers, then, when
// options.gnomonic_refinement, refine_corners_gnomonic
// under `camera` (the detection's model) with options.gnomonic, kept when options.choose_smoother
// finds its grid the smoother (corner_refine.h). Returns whether the gnomonic corners are kept.
bool refine_detected_corners(const cv::Mat& gray, const BoardSpec& board,
                             const BoardDetectionOptions& options,
                             const UnifiedCamera<double>& camera,
                             std::vector<Eigen::Vector2d>* corners);

}  // namespace omni3d
