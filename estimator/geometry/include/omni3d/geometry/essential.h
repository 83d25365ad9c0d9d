#pragma once
// Epipolar geometry of two central sensors on their equivalence spheres (paper section 4.1).
// Everything takes unit bearing vectors (lifted points, eq 6), never pixels.
//
// Convention: the pose is high_from_low (x_high = R x_low + t, names say "2 from 1") and
//   E = [t]x R,   X_S2^T E X_S1 = 0   (eq 11).
// The paper writes E = R S with S = [t']x (eq 12) for the translation t' = R^T t expressed in the
// first frame; the two are the same matrix. t is the left null vector of E (t^T E = 0).
//
//   std::vector<Eigen::Vector3d> low = ..., high = ...;   // matched bearings
//   RelativePoseReport r = estimate_relative_pose(low, high, RelativePoseOptions{});
//   Rigid3d high_from_low = r.high_from_low;              // |t| = 1: scale is unknown
//
// Degenerate input throws EstimationError with the reason: fewer than 8 pairs, all points in
// one epipolar plane (coplanar with the baseline), a zero baseline (pure rotation), or a planar
// scene for the linear eight-point algorithm.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omni3d/geometry/ransac.h"
#include "omni3d/model/rigid3.h"

namespace omni3d {

using Bearings = std::vector<Eigen::Vector3d>;

// The eight-point algorithm on the sphere (eqs 13-14) with conditioning (each set whitened by
// its second-moment matrix), followed by the constraint enforcement of eq 15. Needs >= 8 pairs;
// throws EstimationError when A has more than a one-dimensional null space (degenerate set).
Eigen::Matrix3d essential_eight_point(const Bearings& low, const Bearings& high);

// Eq 15: the closest essential matrix in Frobenius norm, U diag((a+b)/2, (a+b)/2, 0) V^T.
Eigen::Matrix3d enforce_essential_constraints(const Eigen::Matrix3d& e);

// Eq 16: the angle between X_S2 and the epipolar plane of normal N2 = E X_S1,
// asin(|X_S2 . N2| / |N2|), in radians. pi/2 when N2 = 0 (X_S1 is an epipole).
double epipolar_angular_error(const Eigen::Matrix3d& e, const Eigen::Vector3d& bearing_low,
                              const Eigen::Vector3d& bearing_high);

// E = [t]x R of a known pose (E from a calibrated rig). Throws EstimationError for a zero
// baseline, where E vanishes and there is no epipolar geometry.
Eigen::Matrix3d essential_from_pose(const Rigid3d& high_from_low);

// The four (R, t) of eq 17 (the two rotations with det = +1, each with t = +-u3, |t| = 1).
std::array<Rigid3d, 4> decompose_essential(const Eigen::Matrix3d& e);

struct PoseChoice {
  int chosen = -1;                    // index into candidates
  std::array<Rigid3d, 4> candidates;  // eq 17
  // Mean angular reprojection error (radians, both spheres) of the triangulated points for each
  // candidate (Fig 9): the right one is near zero, the others are aberrant.
  std::array<double, 4> mean_error_rad{};
};

// Fig 9: triangulates every pair with each candidate, reprojects onto both spheres and keeps the
// candidate with the smallest mean angular error. Works for points all around the sphere (no
// "in front of the camera" test). Throws EstimationError when no pair can be triangulated.
PoseChoice choose_pose(const Eigen::Matrix3d& e, const Bearings& low, const Bearings& high);

// The estimator contract of Ransac (ransac.h) for E from bearing pairs.
struct EssentialEightPointEstimator {
  using X_t = Eigen::Vector3d;  // bearing in the low sensor
  using Y_t = Eigen::Vector3d;  // bearing in the high sensor
  using M_t = Eigen::Matrix3d;  // E
  static constexpr int kMinNumSamples = 8;
  // No model (empty) for a degenerate sample.
  static std::vector<M_t> Estimate(const Bearings& low, const Bearings& high);
  // Eq 16, radians.
  static void Residuals(const Bearings& low, const Bearings& high, const M_t& e,
                        std::vector<double>* residuals);
};

struct RelativePoseOptions {
  double max_error_rad = 1e-3;    // RANSAC inlier threshold on eq 16's angle
  double confidence = 0.9999;     // RANSAC confidence
  int max_iterations = 20000;     // RANSAC trial cap
  std::uint64_t random_seed = 0;  // RANSAC sampler seed
  bool refit_on_inliers = true;   // re-run the eight-point algorithm on all inliers at the end

  std::string invalid_reason() const;
};

struct RelativePoseReport {
  Eigen::Matrix3d essential = Eigen::Matrix3d::Zero();
  Rigid3d high_from_low;  // translation of unit norm
  RansacReport<Eigen::Matrix3d> ransac;
  PoseChoice choice;
  double inlier_rms_error_rad = 0.0;  // eq 16 over the inliers, for the final E

  std::string brief() const;
};

// RANSAC(eight-point, eq 16), optional refit on the inliers, decomposition and Fig 9 choice.
// Throws EstimationError for degenerate input (see the top of this file).
RelativePoseReport estimate_relative_pose(const Bearings& low, const Bearings& high,
                                          const RelativePoseOptions& options);

}  // namespace omni3d
