#include "omni3d/slam/bundle_adjustment.h"

#include <ceres/ceres.h>
#include <ceres/manifold.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

#include "omni3d/costs/solver_options.h"

namespace omni3d {
namespace {

const UnifiedCamera<double>& camera_of(const StereoRig& rig, Sensor s) {
  return s == Sensor::kLow ? rig.low : rig.high;
}
Rigid3d sensor_from_low(const StereoRig& rig, Sensor s) {
  return s == Sensor::kLow ? Rigid3d() : rig.high_from_low;
}
const PhysicalCamera<double>& camera_of(const PhysicalRig& rig, Sensor s) {
  return s == Sensor::kLow ? rig.low : rig.high;
}
Rigid3d sensor_from_low(const PhysicalRig& rig, Sensor s) {
  return s == Sensor::kLow ? Rigid3d() : rig.high_from_low;
}

// Keyframes whose pose is optimised, and the first keyframe of each segment (held, unless an
// odometry factor ties it to an earlier keyframe).
std::vector<char> variable_mask(const SlamMap& map, const BundleAdjustmentOptions& options) {
  std::vector<char> mask(map.keyframes.size(), 0), tied(map.keyframes.size(), 0);
  for (int k : options.variable_keyframes) mask.at(k) = 1;
  for (const RelativeMotion& m : options.motions) {
    if (m.from >= 0 && m.from < m.to) tied.at(m.to) = 1;
  }
  for (std::size_t k = 0; k < map.keyframes.size(); ++k) {
    const bool starts = k == 0 || map.keyframes[k].segment != map.keyframes[k - 1].segment;
    if (starts && (k == 0 || !tied[k])) mask[k] = 0;
  }
  return mask;
}

// The keyframe of a landmark seen by one keyframe only (its two sensors), else -1. Such a point
// says nothing of the poses: for any pose of its keyframe the point can follow rigidly and keep
// its residuals, so it is left out of the solve and moved with its keyframe afterwards (the poses
// come out the same, the problem is several times smaller).
int single_keyframe(const Landmark& landmark) {
  const int k = landmark.observations.front().keyframe;
  for (const Observation& o : landmark.observations) {
    if (o.keyframe != k) return -1;
  }
  return k;
}

double rms_px(const StereoRig& rig, const PhysicalRig* physical, const SlamMap& map,
              const std::vector<int>& landmarks) {
  double sum2 = 0;
  int n = 0;
  for (int l : landmarks) {
    for (const Observation& o : map.landmarks[l].observations) {
      Eigen::Vector2d r;
      if (!observation_residual(rig, map.keyframes[o.keyframe], map.landmarks[l], o, &r, physical))
        continue;
      sum2 += r.squaredNorm();
      ++n;
    }
  }
  return n ? std::sqrt(sum2 / n) : 0.0;
}

int remove_outliers(const StereoRig& rig, const PhysicalRig* physical,
                    const std::vector<int>& landmarks, double max_px, SlamMap* map) {
  int removed = 0;
  for (int l : landmarks) {
    Landmark& lm = map->landmarks[l];
    std::vector<Observation> kept;
    for (const Observation& o : lm.observations) {
      Eigen::Vector2d r;
      if (observation_residual(rig, map->keyframes[o.keyframe], lm, o, &r, physical) &&
          r.norm() <= max_px) {
        kept.push_back(o);
      } else {
        ++removed;
      }
    }
    lm.observations = std::move(kept);
  }
  return removed;
}

}  // namespace

bool observation_residual(const StereoRig& rig, const Keyframe& keyframe, const Landmark& landmark,
                          const Observation& obs, Eigen::Vector2d* residual,
                          const PhysicalRig* physical) {
  if (physical) {
    const PhysicalRigProjectionError error(camera_of(*physical, obs.sensor),
                                           sensor_from_low(*physical, obs.sensor), obs.pixel);
    return error(keyframe.low_from_world.rotation.coeffs().data(),
                 keyframe.low_from_world.translation.data(), landmark.point_in_world.data(),
                 residual->data());
  }
  const StereoRigProjectionError error(camera_of(rig, obs.sensor), sensor_from_low(rig, obs.sensor),
                                       obs.pixel);
  return error(keyframe.low_from_world.rotation.coeffs().data(),
               keyframe.low_from_world.translation.data(), landmark.point_in_world.data(),
               residual->data());
}

bool PhysicalProjection::project(const Eigen::Vector3d& point, Eigen::Vector2d* pixel,
                                 Eigen::Matrix<double, 2, 3>* d_pixel_d_point) const {
  if (!d_pixel_d_point) return camera.project(point, pixel);
  using Jet3 = ceres::Jet<double, 3>;
  Eigen::Matrix<Jet3, 3, 1> p;
  for (int i = 0; i < 3; ++i) p[i] = Jet3(point[i], i);
  Eigen::Matrix<Jet3, 2, 1> px;
  if (!camera.cast<Jet3>().project(p, &px)) return false;
  for (int r = 0; r < 2; ++r) {
    (*pixel)[r] = px[r].a;
    d_pixel_d_point->row(r) = px[r].v.transpose();
  }
  return true;
}

template <typename Camera>
bool RigProjectionCost<Camera>::Evaluate(double const* const* parameters, double* residuals,
                                         double** jacobians) const {
  const Eigen::Map<const Eigen::Quaterniond> q(parameters[0]);
  const Eigen::Map<const Eigen::Vector3d> t(parameters[1]), point(parameters[2]);
  const Eigen::Vector3d point_in_sensor =
      sensor_from_low_.rotation * (q * point + t) + sensor_from_low_.translation;
  Eigen::Vector2d pixel;
  Eigen::Matrix<double, 2, 3> d_pixel_d_sensor;
  const bool want = jacobians && (jacobians[0] || jacobians[1] || jacobians[2]);
  if (!camera_.project(point_in_sensor, &pixel, want ? &d_pixel_d_sensor : nullptr)) return false;
  residuals[0] = pixel[0] - observed_px_[0];
  residuals[1] = pixel[1] - observed_px_[1];
  if (!want) return true;
  const Eigen::Matrix<double, 2, 3> d_pixel_d_low = d_pixel_d_sensor * c_;
  using RowMajor23 = Eigen::Matrix<double, 2, 3, Eigen::RowMajor>;
  if (jacobians[0]) {
    Eigen::Map<Eigen::Matrix<double, 2, 4, Eigen::RowMajor>> d_rotation(jacobians[0]);
    d_rotation = d_pixel_d_low * rotated_point_d_quaternion(Eigen::Quaterniond(q), point);
  }
  if (jacobians[1]) {
    Eigen::Map<RowMajor23> d_translation(jacobians[1]);
    d_translation = d_pixel_d_low;
  }
  if (jacobians[2]) {
    // q * p = p + 2 w (u x p) + 2 u x (u x p) is linear in p: I + 2 w [u]x + 2 [u]x^2.
    Eigen::Matrix3d u_cross;
    u_cross << 0, -q.z(), q.y(), q.z(), 0, -q.x(), -q.y(), q.x(), 0;
    const Eigen::Matrix3d rotation =
        Eigen::Matrix3d::Identity() + 2.0 * q.w() * u_cross + 2.0 * u_cross * u_cross;
    Eigen::Map<RowMajor23> d_point(jacobians[2]);
    d_point = d_pixel_d_low * rotation;
  }
  return true;
}

template class RigProjectionCost<UnifiedCamera<double>>;
template class RigProjectionCost<PhysicalProjection>;

std::string BundleAdjustmentReport::brief() const {
  std::ostringstream s;
  s << "BA " << variable_keyframes << "+" << fixed_keyframes << " keyframes, " << landmarks
    << " points, " << observations << " obs (" << linear_solver << "): " << initial_rms_px << " -> "
    << final_rms_px << " px in " << iterations << " it, " << seconds << " s";
  return s.str();
}

BundleAdjustmentOptions global_window(const SlamMap& map) {
  BundleAdjustmentOptions o;
  for (int k = 0; k < static_cast<int>(map.keyframes.size()); ++k)
    o.variable_keyframes.push_back(k);
  return o;
}

namespace {

// The Schur solver by size (Fig 11's structure: points eliminated first, Ceres' automatic
// ordering), the tolerances and threads of the options.
ceres::Solver::Options ba_solver_options(const BundleAdjustmentOptions& options, int poses) {
  SolverSettings settings{.max_iterations = options.max_iterations,
                          .function_tolerance = options.function_tolerance,
                          .threads = options.threads};
  if (poses <= options.dense_schur_max_keyframes) {
    settings.linear_solver = ceres::DENSE_SCHUR;
  } else if (poses < options.iterative_schur_min_keyframes) {
    settings.linear_solver = ceres::SPARSE_SCHUR;
  } else {
    settings.linear_solver = ceres::ITERATIVE_SCHUR;
    settings.preconditioner = ceres::SCHUR_JACOBI;
  }
  return solver_options(settings);
}

// A Ceres problem of eq 20's residuals under one Huber loss; the manifold and the loss outlive
// the problem's use of them.
struct RigProblem {
  explicit RigProblem(double huber_px) : loss(huber_px), problem(problem_options()) {}
  static ceres::Problem::Options problem_options() {
    ceres::Problem::Options o;
    o.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    o.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    return o;
  }
  // Through the physical models when `physical` is given.
  void add(const StereoRig& rig, const PhysicalRig* physical, Sensor sensor,
           const Eigen::Vector2d& pixel, PoseBlock* low_from_world,
           Eigen::Vector3d* point_in_world) {
    problem.AddResidualBlock(physical
                                 ? static_cast<ceres::CostFunction*>(new PhysicalRigProjectionCost(
                                       PhysicalProjection(camera_of(*physical, sensor)),
                                       sensor_from_low(*physical, sensor), pixel))
                                 : new StereoRigProjectionCost(camera_of(rig, sensor),
                                                               sensor_from_low(rig, sensor), pixel),
                             &loss, low_from_world->rotation.coeffs().data(),
                             low_from_world->translation.data(), point_in_world->data());
  }
  ceres::EigenQuaternionManifold quaternion_manifold;
  ceres::HuberLoss loss;
  ceres::Problem problem;
};

// One Levenberg-Marquardt solve over the landmarks seen by a variable keyframe.
void solve(const StereoRig& rig, const BundleAdjustmentOptions& options,
           const std::vector<char>& variable, const std::vector<int>& landmarks, SlamMap* map,
           BundleAdjustmentReport* report) {
  RigProblem rig_problem(options.huber_px);
  ceres::Problem& problem = rig_problem.problem;
  ceres::EigenQuaternionManifold& quaternion_manifold = rig_problem.quaternion_manifold;
  std::set<int> used_keyframes;
  report->observations = 0;
  for (int l : landmarks) {
    Landmark& lm = map->landmarks[l];
    for (const Observation& o : lm.observations) {
      Keyframe& kf = map->keyframes[o.keyframe];
      rig_problem.add(rig, options.physical.get(), o.sensor, o.pixel, &kf.low_from_world,
                      &lm.point_in_world);
      ++report->observations;
      if (used_keyframes.insert(o.keyframe).second) {
        problem.SetManifold(kf.low_from_world.rotation.coeffs().data(), &quaternion_manifold);
        if (!variable[o.keyframe]) {
          problem.SetParameterBlockConstant(kf.low_from_world.rotation.coeffs().data());
          problem.SetParameterBlockConstant(kf.low_from_world.translation.data());
        }
      }
    }
  }
  const double pixel_sigma = std::clamp(report->initial_rms_px, 0.1, 1.0);
  for (const RelativeMotion& m : options.motions) {
    if (!variable[m.from] && !variable[m.to]) continue;
    for (int k : {m.from, m.to}) {
      PoseBlock& pose = map->keyframes[k].low_from_world;
      if (!used_keyframes.insert(k).second) continue;
      problem.AddParameterBlock(pose.rotation.coeffs().data(), 4, &quaternion_manifold);
      problem.AddParameterBlock(pose.translation.data(), 3);
      if (!variable[k]) {
        problem.SetParameterBlockConstant(pose.rotation.coeffs().data());
        problem.SetParameterBlockConstant(pose.translation.data());
      }
    }
    PoseBlock &a = map->keyframes[m.from].low_from_world, &b = map->keyframes[m.to].low_from_world;
    problem.AddResidualBlock(RelativeMotionError::Create(m, pixel_sigma), nullptr,
                             a.rotation.coeffs().data(), a.translation.data(),
                             b.rotation.coeffs().data(), b.translation.data());
  }
  report->variable_keyframes = report->fixed_keyframes = 0;
  for (int k : used_keyframes)
    (variable[k] ? report->variable_keyframes : report->fixed_keyframes)++;
  if (report->variable_keyframes == 0) return;
  ceres::Solver::Options solver = ba_solver_options(options, report->variable_keyframes);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  report->linear_solver = ceres::LinearSolverTypeToString(solver.linear_solver_type);
  if (solver.linear_solver_type == ceres::ITERATIVE_SCHUR) {
    report->linear_solver +=
        std::string(" + ") + ceres::PreconditionerTypeToString(solver.preconditioner_type);
  }
  report->iterations += static_cast<int>(summary.iterations.size());
}

}  // namespace

bool refine_frame_pose(const StereoRig& rig, const SlamMap& map,
                       const std::vector<FrameObservation>& observations,
                       const BundleAdjustmentOptions& options, const std::vector<char>& use,
                       Rigid3d* world_from_low) {
  Keyframe frame;
  frame.set_world_from_low(*world_from_low);
  std::vector<Eigen::Vector3d> points;  // copies: the landmarks are held
  points.reserve(observations.size());
  RigProblem rig_problem(options.huber_px);
  for (const FrameObservation& o : observations) {
    if (!use.empty() && !use[o.landmark]) continue;
    points.push_back(map.landmarks[o.landmark].point_in_world);
    rig_problem.add(rig, options.physical.get(), o.sensor, o.pixel, &frame.low_from_world,
                    &points.back());
    rig_problem.problem.SetParameterBlockConstant(points.back().data());
  }
  if (points.size() < 4) return false;
  ceres::Problem& problem = rig_problem.problem;
  problem.SetManifold(frame.low_from_world.rotation.coeffs().data(),
                      &rig_problem.quaternion_manifold);
  const ceres::Solver::Options solver =
      solver_options({.linear_solver = ceres::DENSE_QR,
                      .max_iterations = options.max_iterations,
                      .function_tolerance = options.function_tolerance});
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (!summary.IsSolutionUsable()) return false;
  *world_from_low = frame.world_from_low();
  return true;
}

Eigen::Matrix<double, 6, 1> relative_motion_residual(const RelativeMotion& m,
                                                     const Rigid3d& world_from_a,
                                                     const Rigid3d& world_from_b) {
  const Rigid3d a = world_from_a.inverse(), b = world_from_b.inverse();
  Eigen::Matrix<double, 6, 1> r;
  const RelativeMotionError error(m);
  error(a.rotation.coeffs().data(), a.translation.data(), b.rotation.coeffs().data(),
        b.translation.data(), r.data());
  return r;
}

std::vector<char> seen_by_two_keyframes(const SlamMap& map) {
  std::vector<char> out(map.landmarks.size(), 0);
  for (std::size_t l = 0; l < map.landmarks.size(); ++l) {
    out[l] = !map.landmarks[l].observations.empty() && single_keyframe(map.landmarks[l]) < 0;
  }
  return out;
}

BundleAdjustmentReport bundle_adjust(const StereoRig& rig, const BundleAdjustmentOptions& options,
                                     SlamMap* map) {
  const auto start = std::chrono::steady_clock::now();
  BundleAdjustmentReport report;
  const std::vector<char> variable = variable_mask(*map, options);
  std::vector<int> landmarks, rigid;
  for (int l = 0; l < static_cast<int>(map->landmarks.size()); ++l) {
    const Landmark& lm = map->landmarks[l];
    if (lm.observations.size() < 2) continue;  // no depth from one ray
    const int k = single_keyframe(lm);
    if (k >= 0) {
      if (variable[k]) rigid.push_back(l);
      continue;
    }
    for (const Observation& o : lm.observations) {
      if (variable[o.keyframe]) {
        landmarks.push_back(l);
        break;
      }
    }
  }
  std::vector<Rigid3d> world_from_before(map->keyframes.size());
  for (std::size_t k = 0; k < map->keyframes.size(); ++k) {
    world_from_before[k] = map->keyframes[k].world_from_low();
  }
  report.landmarks = static_cast<int>(landmarks.size());
  const PhysicalRig* physical = options.physical.get();
  report.initial_rms_px = rms_px(rig, physical, *map, landmarks);
  solve(rig, options, variable, landmarks, map, &report);
  // Outliers cut after the robust solve; once any were cut, solve again without them (the
  // robust loss still leans a little on gross errors).
  report.outliers_removed = remove_outliers(rig, physical, landmarks, options.max_outlier_px, map);
  if (report.outliers_removed > 0) solve(rig, options, variable, landmarks, map, &report);
  report.final_rms_px = rms_px(rig, physical, *map, landmarks);
  for (int l : rigid) {
    Landmark& lm = map->landmarks[l];
    const int k = lm.observations.front().keyframe;
    lm.point_in_world =
        map->keyframes[k].world_from_low() * (world_from_before[k].inverse() * lm.point_in_world);
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace omni3d
