#pragma once
// Absolute pose of the rig at frame k from 3-D points (mapped at earlier frames) and the rays of
// frame k that see them: the stereo-aware alternative to the paper's essential-matrix
// initialisation. Minimal solvers are OpenGV's (Kneip's P3P for the low sensor alone, central;
// GP3P for rays of both sensors, non-central), inside our generic RANSAC (ransac.h: its seed, so
// runs are deterministic), then OpenGV's non-linear refinement on the inliers.
//
//   std::vector<BodyRay> rays = ...;          // origin and direction in the low sensor frame
//   std::vector<Eigen::Vector3d> points = ...;  // the same points, in the world frame
//   AbsolutePoseReport r = estimate_absolute_pose(rays, points, AbsolutePoseOptions{});
//   if (r.success) world_from_low = r.world_from_body;
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "omni3d/geometry/ransac.h"
#include "omni3d/model/rigid3.h"

namespace omni3d {

// A ray of one sensor expressed in the body (low sensor) frame: for the low sensor origin = 0
// and direction = its bearing; for the high one origin = the high centre in the low frame and
// direction = low_from_high.rotation * its bearing.
struct BodyRay {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit
};

// Angle (radians) between a ray and the direction from its origin to a world point seen from
// world_from_body; pi for a point at the origin.
double ray_angular_error(const Rigid3d& world_from_body, const BodyRay& ray,
                         const Eigen::Vector3d& point_in_world);

// OpenGV's minimal solvers, the policies of AbsolutePoseEstimator (defined in absolute_pose.cpp,
// so that OpenGV stays out of this header).
struct KneipP3P;  // p3p_kneip: central, every ray from origin 0
struct GP3P;      // gp3p: non-central, rays from several origins

// The RANSAC contract (ransac.h) of an absolute pose over one minimal solver; M_t is
// world_from_body, the residual is ray_angular_error. Instantiated for the two solvers above.
template <typename MinimalSolver>
struct AbsolutePoseEstimator {
  using X_t = BodyRay;
  using Y_t = Eigen::Vector3d;
  using M_t = Rigid3d;
  static constexpr int kMinNumSamples = 3;
  static std::vector<M_t> Estimate(const std::vector<X_t>& rays, const std::vector<Y_t>& points);
  static void Residuals(const std::vector<X_t>& rays, const std::vector<Y_t>& points,
                        const M_t& world_from_body, std::vector<double>* residuals);
};
using CentralP3PEstimator = AbsolutePoseEstimator<KneipP3P>;
using NoncentralGP3PEstimator = AbsolutePoseEstimator<GP3P>;

struct AbsolutePoseOptions {
  bool noncentral = false;      // GP3P over rays of both sensors instead of P3P on one
  double max_error_rad = 3e-3;  // RANSAC inlier threshold on ray_angular_error
  double confidence = 0.9999;
  int max_iterations = 2000;
  std::uint64_t random_seed = 0;
  bool refine = true;  // OpenGV optimize_nonlinear on the inliers
};

struct AbsolutePoseReport {
  bool success = false;
  Rigid3d world_from_body;
  std::vector<char> inlier_mask;
  int num_inliers = 0;
  int num_trials = 0;
  double inlier_rms_rad = 0;
};

// Fewer than 3 pairs, or no consensus, gives success = false (never throws on data).
AbsolutePoseReport estimate_absolute_pose(const std::vector<BodyRay>& rays,
                                          const std::vector<Eigen::Vector3d>& points_in_world,
                                          const AbsolutePoseOptions& options);

}  // namespace omni3d
