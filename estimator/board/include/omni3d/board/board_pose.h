#pragma once
// Pose of a planar board seen by one omnidirectional sensor with known intrinsics.
//
// 1. The corners are lifted to unit bearings (eq 6).
// 2. Linear start: the bearings b_k and the board points (X_k, Y_k, 0) satisfy
//    b_k ~ H (X_k, Y_k, 1) with H = [r1 r2 t] (a homography onto the sphere); H is the null vector
//    of the stacked b_k x (H p_k) = 0 (normalised DLT), then [r1 r2 r1 x r2] is projected onto
//    SO(3) and the sign is chosen so that the points lie in front of the bearings.
// 3. Ceres refinement of the pixel reprojection error (eq 7 with the intrinsics held constant),
//    rotation on ceres::EigenQuaternionManifold, Levenberg-Marquardt.
//
//   BoardSpec board{8, 6, 0.03};
//   BoardPoseReport report;
//   Rigid3d sensor_from_board = estimate_board_pose(camera, corners_px, board.points(), {},
//   &report);
//   // report.rms_px: reprojection rms after refinement
//
// Throws EstimationError (with the reason) for fewer than 4 corners, mismatched sizes, non-planar
// board points, corners that do not lift, degenerate geometry or a failed refinement.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "omni3d/model/rigid3.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d {

struct BoardPoseOptions {
  bool refine = true;                 // run the Ceres refinement after the linear start
  int max_iterations = 50;            // Levenberg-Marquardt iterations
  double huber_px = 0.0;              // > 0: Huber loss with this scale (pixels); 0: plain squares
  double function_tolerance = 1e-12;  // Ceres' relative cost-change stopping tolerance
  std::string invalid_reason() const;
};

struct BoardPoseReport {
  double initial_rms_px = 0.0;  // reprojection rms of the linear start
  double rms_px = 0.0;          // reprojection rms of the returned pose
  int iterations = 0;           // Ceres iterations used
  std::string brief() const;    // one line: rms before/after, iterations
};

// The 3x3 H with bearing_k ~ H (X_k, Y_k, 1) (normalised DLT on the sphere, step 2 above), sign
// chosen so that H (X, Y, 1) points along the bearings. Not forced to be a rigid motion: used to
// predict a board's corners from four (board_detect.h). Needs >= 4 points not all on a line.
Eigen::Matrix3d sphere_homography(const std::vector<Eigen::Vector3d>& bearings,
                                  const std::vector<Eigen::Vector3d>& board_points);

// sphere_homography's H (the same minimiser, to rounding), cheaper: the normal matrix from its
// Kronecker structure and its smallest eigenvector by inverse iteration; where that does not
// converge (two near-null directions: a degenerate set), sphere_homography itself. For many
// small sets, e.g. each corner predicted from its grid neighbours (board_detect.cpp).
Eigen::Matrix3d local_sphere_homography(const std::vector<Eigen::Vector3d>& bearings,
                                        const std::vector<Eigen::Vector3d>& board_points);

// Pose from unit bearings (sensor frame) of planar board points (z = 0 in the board frame),
// linear only (step 2 above). Needs >= 4 points not all on a line.
Rigid3d board_pose_from_bearings(const std::vector<Eigen::Vector3d>& bearings,
                                 const std::vector<Eigen::Vector3d>& board_points);

// Full estimate (steps 1-3). corners_px[k] is the image of board_points[k].
Rigid3d estimate_board_pose(const UnifiedCamera<double>& camera,
                            const std::vector<Eigen::Vector2d>& corners_px,
                            const std::vector<Eigen::Vector3d>& board_points,
                            const BoardPoseOptions& options = {},
                            BoardPoseReport* report = nullptr);

// Reprojection rms (pixels, sqrt of the mean squared 2-D distance per corner) of board points
// through a camera and pose; +inf when any point does not project. Any camera with
// `bool project(const Eigen::Vector3d&, Eigen::Vector2d*) const` (the unified model, the physical
// one).
template <typename Camera>
double board_reprojection_rms(const Camera& camera, const Rigid3d& sensor_from_board,
                              const std::vector<Eigen::Vector2d>& corners_px,
                              const std::vector<Eigen::Vector3d>& board_points) {
  double sum = 0.0;
  for (size_t k = 0; k < corners_px.size(); ++k) {
    Eigen::Vector2d px;
    if (!camera.project(sensor_from_board * board_points[k], &px)) {
      return std::numeric_limits<double>::infinity();
    }
    sum += (px - corners_px[k]).squaredNorm();
  }
  return corners_px.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(corners_px.size()));
}

}  // namespace omni3d
