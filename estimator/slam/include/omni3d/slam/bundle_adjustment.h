#pragma once
// Bundle adjustment of the stereo rig (paper section 4.2): eq 19's reprojection error over the
// keyframes' poses and the landmarks, with eq 20's projection of the rig as one device,
// P = K o D o H o C o W: W the keyframe's low_from_world, C the calibrated high_from_low (the
// identity for the low sensor), H, D, K the unified model (eqs 2-4). Ceres' Levenberg-Marquardt
// solves eq 21; rotations on ceres::EigenQuaternionManifold; a robust loss; the Schur complement
// (Fig 11's structure) with DENSE_SCHUR for small problems and SPARSE_SCHUR for large ones.
// With the physical (non-central) models (BundleAdjustmentOptions::physical, issue 25) H, D, K
// are the physical model's projection instead: the reflection point solved on the real mirror
// (physical_pixel_residual, costs/physical_cost.h, the calibration's own residual).
//
//   BundleAdjustmentReport r = bundle_adjust(rig, {.variable_keyframes = {5, 6, 7}}, &map);
//   global: bundle_adjust(rig, global_window(map), &map);
#include <memory>
#include <string>
#include <vector>

#include <ceres/autodiff_cost_function.h>

#include "omni3d/costs/physical_cost.h"
#include "omni3d/costs/reprojection_cost.h"
#include "omni3d/model/physical_rig.h"
#include "omni3d/model/stereo_rig.h"
#include "omni3d/slam/slam_map.h"

namespace omni3d {

// C o W of eq 20: a world point (block [2]) in the sensor's frame, through the keyframe's
// low_from_world (blocks [0], [1]) and the sensor's fixed sensor_from_low.
template <typename T>
Eigen::Matrix<T, 3, 1> rig_point_in_sensor(const T* rotation_xyzw, const T* translation,
                                           const T* point, const Rigid3d& sensor_from_low) {
  using Vec3 = Eigen::Matrix<T, 3, 1>;
  const Eigen::Map<const Eigen::Quaternion<T>> low_from_world_q(rotation_xyzw);
  const Eigen::Map<const Vec3> low_from_world_t(translation);
  const Vec3 point_in_low = low_from_world_q * Eigen::Map<const Vec3>(point) + low_from_world_t;
  const Rigid3<T> c = sensor_from_low.cast<T>();  // C of eq 20
  return c.rotation * point_in_low + c.translation;
}

// Eq 20 for one observation. Parameter blocks:
//   [0] low_from_world rotation, Eigen quaternion storage (x, y, z, w)
//   [1] low_from_world translation, metres
//   [2] point in the world frame, metres
// Residuals: 2, pixels. The sensor's intrinsics and (for the high sensor) high_from_low are
// fixed: the sensor is calibrated (section 4.2).
struct StereoRigProjectionError {
  StereoRigProjectionError(const UnifiedCamera<double>& camera, const Rigid3d& sensor_from_low,
                           const Eigen::Vector2d& observed_px)
      : intrinsics_(camera.params()),
        sensor_from_low_(sensor_from_low),
        observed_px_(observed_px) {}

  template <typename T>
  bool operator()(const T* rotation_xyzw, const T* translation, const T* point,
                  T* residuals) const {
    const Eigen::Matrix<T, 3, 1> point_in_sensor =
        rig_point_in_sensor(rotation_xyzw, translation, point, sensor_from_low_);
    const Eigen::Matrix<T, 11, 1> intrinsics = intrinsics_.cast<T>();
    return unified_pixel_residual(intrinsics.data(), point_in_sensor, observed_px_, residuals);
  }

  // The automatically differentiated cost (tests compare StereoRigProjectionCost's Jacobians
  // with it).
  static ceres::CostFunction* CreateAutoDiff(const UnifiedCamera<double>& camera,
                                             const Rigid3d& sensor_from_low,
                                             const Eigen::Vector2d& observed_px) {
    return new ceres::AutoDiffCostFunction<StereoRigProjectionError, 2, 4, 3, 3>(
        new StereoRigProjectionError(camera, sensor_from_low, observed_px));
  }

 private:
  Eigen::Matrix<double, 11, 1> intrinsics_;
  Rigid3d sensor_from_low_;
  Eigen::Vector2d observed_px_;
};

// Eq 20 through the physical model (the same blocks and residuals as StereoRigProjectionError):
// the model held, its derivatives by automatic differentiation of physical_pixel_residual (its
// last Newton step carries the implicit function theorem's derivatives).
struct PhysicalRigProjectionError {
  PhysicalRigProjectionError(const PhysicalCamera<double>& camera, const Rigid3d& sensor_from_low,
                             const Eigen::Vector2d& observed_px)
      : camera_(without_rim(camera)),
        sensor_from_low_(sensor_from_low),
        observed_px_(observed_px) {}

  template <typename T>
  bool operator()(const T* rotation_xyzw, const T* translation, const T* point,
                  T* residuals) const {
    return physical_pixel_residual(
        camera_.cast<T>(), rig_point_in_sensor(rotation_xyzw, translation, point, sensor_from_low_),
        observed_px_, residuals);
  }
  // The automatically differentiated cost (tests compare PhysicalRigProjectionCost's Jacobians
  // with it).
  static ceres::CostFunction* CreateAutoDiff(const PhysicalCamera<double>& camera,
                                             const Rigid3d& sensor_from_low,
                                             const Eigen::Vector2d& observed_px) {
    return new ceres::AutoDiffCostFunction<PhysicalRigProjectionError, 2, 4, 3, 3>(
        new PhysicalRigProjectionError(camera, sensor_from_low, observed_px));
  }

 private:
  PhysicalCamera<double> camera_;  // without its rim (physical_cost.h)
  Rigid3d sensor_from_low_;
  Eigen::Vector2d observed_px_;
};

// The physical model's projection with d pixel / d point (the model held): PhysicalCamera::project
// on a ceres::Jet over the point alone, the projection that physical_pixel_residual evaluates.
struct PhysicalProjection {
  explicit PhysicalProjection(const PhysicalCamera<double>& camera) : camera(without_rim(camera)) {}
  bool project(const Eigen::Vector3d& point, Eigen::Vector2d* pixel,
               Eigen::Matrix<double, 2, 3>* d_pixel_d_point) const;
  PhysicalCamera<double> camera;  // without its rim (physical_cost.h)
};

// StereoRigProjectionError's residual with analytic Jacobians (Camera::project's d pixel / d point,
// chained through C and W; the rotation's as Eigen's formula q * p differentiates, for the
// (x, y, z, w) that the quaternion manifold works on). The bundle adjustments evaluate it for
// every observation at every iteration, where automatic differentiation over 10 parameters was
// about a third of the tracking thread's CPU (slam_bench). Camera: UnifiedCamera<double>
// (StereoRigProjectionCost) or PhysicalProjection (PhysicalRigProjectionCost, whose reference is
// PhysicalRigProjectionError).
template <typename Camera>
class RigProjectionCost : public ceres::SizedCostFunction<2, 4, 3, 3> {
 public:
  RigProjectionCost(const Camera& camera, const Rigid3d& sensor_from_low,
                    const Eigen::Vector2d& observed_px)
      : camera_(camera),
        sensor_from_low_(sensor_from_low),
        c_(sensor_from_low.rotation.toRotationMatrix()),
        observed_px_(observed_px) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Camera camera_;
  Rigid3d sensor_from_low_;
  Eigen::Matrix3d c_;  // sensor_from_low_'s rotation
  Eigen::Vector2d observed_px_;
};
using StereoRigProjectionCost = RigProjectionCost<UnifiedCamera<double>>;
using PhysicalRigProjectionCost = RigProjectionCost<PhysicalProjection>;

// A relative-motion factor (odometry, issue 23) between keyframes `from` and `to`: the measured
// motion of the odometry's body (the pose of the body at `to` in the body at `from`), the low
// sensor's fixed pose in that body, and the standard deviations of a diagonal covariance:
// translation x, y, z in the body at `from` (metres), rotation about x, y, z (radians).
struct RelativeMotion {
  int from = -1, to = -1;
  Rigid3d from_body_to_body;
  Rigid3d body_from_low;
  Eigen::Matrix<double, 6, 1> sigma = Eigen::Matrix<double, 6, 1>::Ones();
};

// Its whitened residual (6: translation, then 2 x the rotation error quaternion's vector part,
// each over its sigma), times `scale`, on the keyframes' low_from_world blocks [0, 1] (from) and
// [2, 3] (to), as the bundle adjustments' parameter blocks hold them. The BA's pixel residuals
// have unit weight, so it scales the whitened motion by the pixel noise (their rms): each then
// weighs as its noise says.
struct RelativeMotionError {
  explicit RelativeMotionError(const RelativeMotion& m, double scale = 1.0)
      : m_(m), scale_(scale) {}
  template <typename T>
  bool operator()(const T* q_from, const T* t_from, const T* q_to, const T* t_to,
                  T* residuals) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    using Quat = Eigen::Quaternion<T>;
    const Eigen::Map<const Quat> qa(q_from), qb(q_to);
    const Eigen::Map<const Vec3> ta(t_from), tb(t_to);
    const Quat q_ab = qa * qb.conjugate();  // low_from: L_a L_b^-1
    const Vec3 t_ab = ta - q_ab * tb;
    const Quat qB = m_.body_from_low.rotation.cast<T>();
    const Vec3 tB = m_.body_from_low.translation.cast<T>();
    const Quat q_body = qB * q_ab * qB.conjugate();  // B M B^-1
    const Vec3 t_body = qB * (t_ab - q_ab * (qB.conjugate() * tB)) + tB;
    Quat dq = m_.from_body_to_body.rotation.cast<T>().conjugate() * q_body;
    if (dq.w() < T(0)) dq.coeffs() *= T(-1);
    const Vec3 dt = t_body - m_.from_body_to_body.translation.cast<T>();
    for (int i = 0; i < 3; ++i) {
      residuals[i] = dt[i] * T(scale_ / m_.sigma[i]);
      residuals[3 + i] = T(2) * dq.vec()[i] * T(scale_ / m_.sigma[3 + i]);
    }
    return true;
  }
  static ceres::CostFunction* Create(const RelativeMotion& m, double scale) {
    return new ceres::AutoDiffCostFunction<RelativeMotionError, 6, 4, 3, 4, 3>(
        new RelativeMotionError(m, scale));
  }

 private:
  RelativeMotion m_;
  double scale_;
};

// The whitened residual of `m` for keyframe poses world_from_low a and b (the gate of a
// prediction: its norm is a Mahalanobis distance).
Eigen::Matrix<double, 6, 1> relative_motion_residual(const RelativeMotion& m,
                                                     const Rigid3d& world_from_a,
                                                     const Rigid3d& world_from_b);

struct BundleAdjustmentOptions {
  std::vector<int> variable_keyframes;  // optimised; every other keyframe that sees one of their
                                        // landmarks is held (local BA), and so is the first
                                        // keyframe of each segment when it is variable (gauge)
  double huber_px = 1.0;                // robust loss scale, pixels
  int max_iterations = 50;
  int dense_schur_max_keyframes = 30;  // DENSE_SCHUR up to this many poses, SPARSE_SCHUR above
  // ITERATIVE_SCHUR (conjugate gradients, SCHUR_JACOBI preconditioner) from this many poses: the
  // reduced camera matrix of a long run is too big to factor each iteration.
  int iterative_schur_min_keyframes = 500;
  double function_tolerance = 1e-6;  // Ceres' relative cost change that ends the solve
  double max_outlier_px = 4.0;       // observations above this after solving are dropped
  // Ceres' num_threads (Jacobians and the Schur elimination). Ceres sums in thread order, so the
  // result is bit-identical only for a fixed count: the runs that must be reproducible keep 1.
  int threads = 1;
  // Odometry factors between keyframes (issue 23), added where either keyframe is variable; a
  // segment's first keyframe that one ties to an earlier keyframe is not held. Their whitened
  // residuals are scaled by the pixel noise, estimated as the observations' rms before the solve
  // (kept in [0.1, 1] px: 1 px is the robust loss's scale).
  std::vector<RelativeMotion> motions;
  // The physical (non-central) models to project through instead of the rig's unified ones (its
  // high_from_low then takes the rig's place too); null: the unified models.
  std::shared_ptr<const PhysicalRig> physical;
};

struct BundleAdjustmentReport {
  int variable_keyframes = 0, fixed_keyframes = 0, landmarks = 0, observations = 0;
  std::string linear_solver;  // and its preconditioner for ITERATIVE_SCHUR
  double initial_rms_px = 0, final_rms_px = 0;
  int iterations = 0;
  int outliers_removed = 0;
  double seconds = 0;
  std::string brief() const;
};

// Every keyframe variable (the first of each segment held): the global BA.
BundleAdjustmentOptions global_window(const SlamMap& map);

// Solves in place: poses of the variable keyframes and their landmarks seen by two keyframes or
// more (`landmarks` in the report); a landmark seen by one variable keyframe only (its two
// sensors) constrains no pose and moves rigidly with it. Deterministic (one thread).
BundleAdjustmentReport bundle_adjust(const StereoRig& rig, const BundleAdjustmentOptions& options,
                                     SlamMap* map);

// Motion-only BA (ORB-SLAM's pose optimisation): the pose of a frame that is not a keyframe from
// its observations of map landmarks, the landmarks held. `landmark` of each observation indexes
// map.landmarks (Observation::keyframe is unused). Huber loss as options.huber_px; observations
// of landmarks that `use` rejects are left out. Returns false (pose unchanged) with fewer than
// 4 observations.
struct FrameObservation {
  int landmark = -1;
  Sensor sensor = Sensor::kLow;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};
bool refine_frame_pose(const StereoRig& rig, const SlamMap& map,
                       const std::vector<FrameObservation>& observations,
                       const BundleAdjustmentOptions& options, const std::vector<char>& use,
                       Rigid3d* world_from_low);

// Whether each landmark is seen by two keyframes or more (solved by the global BA).
std::vector<char> seen_by_two_keyframes(const SlamMap& map);

// Pixel residual of one observation (false when the point does not project), through the
// physical models when `physical` is given.
bool observation_residual(const StereoRig& rig, const Keyframe& keyframe, const Landmark& landmark,
                          const Observation& obs, Eigen::Vector2d* residual,
                          const PhysicalRig* physical = nullptr);

}  // namespace omni3d
