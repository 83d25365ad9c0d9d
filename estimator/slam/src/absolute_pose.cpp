#include "omni3d/slam/absolute_pose.h"

#include <opengv/absolute_pose/CentralAbsoluteAdapter.hpp>
#include <opengv/absolute_pose/NoncentralAbsoluteAdapter.hpp>
#include <opengv/absolute_pose/methods.hpp>

#include <algorithm>
#include <cmath>

namespace omni3d {
namespace {

using opengv::absolute_pose::CentralAbsoluteAdapter;
using opengv::absolute_pose::NoncentralAbsoluteAdapter;

Rigid3d from_opengv(const opengv::transformation_t& t) {
  return Rigid3d(Eigen::Matrix3d(t.leftCols<3>()), Eigen::Vector3d(t.col(3)));
}

// Every ray as its own camera of a non-central rig: offset = origin, rotation = identity.
struct NoncentralData {
  opengv::bearingVectors_t bearings;
  opengv::points_t points;
  std::vector<int> cameras;
  opengv::translations_t offsets;
  opengv::rotations_t rotations;

  NoncentralData(const std::vector<BodyRay>& rays, const std::vector<Eigen::Vector3d>& pts) {
    for (std::size_t i = 0; i < rays.size(); ++i) {
      bearings.push_back(rays[i].direction);
      points.push_back(pts[i]);
      cameras.push_back(static_cast<int>(i));
      offsets.push_back(rays[i].origin);
      rotations.push_back(Eigen::Matrix3d::Identity());
    }
  }
  NoncentralAbsoluteAdapter adapter() const {
    return NoncentralAbsoluteAdapter(bearings, cameras, points, offsets, rotations);
  }
};

struct CentralData {
  opengv::bearingVectors_t bearings;
  opengv::points_t points;
  CentralData(const std::vector<BodyRay>& rays, const std::vector<Eigen::Vector3d>& pts) {
    for (std::size_t i = 0; i < rays.size(); ++i) {
      bearings.push_back(rays[i].direction);
      points.push_back(pts[i]);
    }
  }
};

void angular_residuals(const std::vector<BodyRay>& rays, const std::vector<Eigen::Vector3d>& points,
                       const Rigid3d& world_from_body, std::vector<double>* residuals) {
  residuals->resize(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    (*residuals)[i] = ray_angular_error(world_from_body, rays[i], points[i]);
  }
}

template <typename Estimator>
RansacReport<Rigid3d> run_ransac(const std::vector<BodyRay>& rays,
                                 const std::vector<Eigen::Vector3d>& points,
                                 const AbsolutePoseOptions& options) {
  RansacOptions ransac;
  ransac.max_error = options.max_error_rad;
  ransac.confidence = options.confidence;
  ransac.max_iterations = options.max_iterations;
  ransac.random_seed = options.random_seed;
  ransac.min_inlier_ratio = 0.05;
  return Ransac<Estimator>(ransac).Estimate(rays, points);
}

}  // namespace

double ray_angular_error(const Rigid3d& world_from_body, const BodyRay& ray,
                         const Eigen::Vector3d& point_in_world) {
  const Eigen::Vector3d seen = world_from_body.inverse() * point_in_world - ray.origin;
  if (!(seen.norm() > 0)) return M_PI;
  return std::acos(std::clamp(seen.normalized().dot(ray.direction), -1.0, 1.0));
}

struct KneipP3P {
  static opengv::transformations_t solve(const std::vector<BodyRay>& rays,
                                         const std::vector<Eigen::Vector3d>& points) {
    const CentralData data(rays, points);
    return opengv::absolute_pose::p3p_kneip(CentralAbsoluteAdapter(data.bearings, data.points));
  }
};

struct GP3P {
  static opengv::transformations_t solve(const std::vector<BodyRay>& rays,
                                         const std::vector<Eigen::Vector3d>& points) {
    const NoncentralData data(rays, points);
    return opengv::absolute_pose::gp3p(data.adapter());
  }
};

template <typename MinimalSolver>
std::vector<Rigid3d> AbsolutePoseEstimator<MinimalSolver>::Estimate(
    const std::vector<BodyRay>& rays, const std::vector<Eigen::Vector3d>& points) {
  std::vector<Rigid3d> models;
  for (const opengv::transformation_t& t : MinimalSolver::solve(rays, points)) {
    if (t.allFinite()) models.push_back(from_opengv(t));
  }
  return models;
}

template <typename MinimalSolver>
void AbsolutePoseEstimator<MinimalSolver>::Residuals(const std::vector<BodyRay>& rays,
                                                     const std::vector<Eigen::Vector3d>& points,
                                                     const Rigid3d& world_from_body,
                                                     std::vector<double>* residuals) {
  angular_residuals(rays, points, world_from_body, residuals);
}

template struct AbsolutePoseEstimator<KneipP3P>;
template struct AbsolutePoseEstimator<GP3P>;

AbsolutePoseReport estimate_absolute_pose(const std::vector<BodyRay>& rays,
                                          const std::vector<Eigen::Vector3d>& points_in_world,
                                          const AbsolutePoseOptions& options) {
  AbsolutePoseReport report;
  report.inlier_mask.assign(rays.size(), 0);
  if (rays.size() < 4 || rays.size() != points_in_world.size()) return report;
  const RansacReport<Rigid3d> ransac =
      options.noncentral ? run_ransac<NoncentralGP3PEstimator>(rays, points_in_world, options)
                         : run_ransac<CentralP3PEstimator>(rays, points_in_world, options);
  report.num_trials = ransac.num_trials;
  if (!ransac.success) return report;
  Rigid3d pose = ransac.model;
  if (options.refine) {
    std::vector<int> inliers;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      if (ransac.inlier_mask[i]) inliers.push_back(static_cast<int>(i));
    }
    // The non-central adapter serves both cases (origin 0 is a central ray).
    const NoncentralData data(rays, points_in_world);
    NoncentralAbsoluteAdapter adapter = data.adapter();
    adapter.setR(pose.rotation.toRotationMatrix());
    adapter.sett(pose.translation);
    const opengv::transformation_t refined =
        opengv::absolute_pose::optimize_nonlinear(adapter, inliers);
    if (refined.allFinite()) pose = from_opengv(refined);
  }
  std::vector<double> residuals;
  angular_residuals(rays, points_in_world, pose, &residuals);
  double sum2 = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    report.inlier_mask[i] = residuals[i] <= options.max_error_rad;
    if (report.inlier_mask[i]) {
      ++report.num_inliers;
      sum2 += residuals[i] * residuals[i];
    }
  }
  report.success = report.num_inliers >= 4;
  report.world_from_body = pose;
  report.inlier_rms_rad = report.num_inliers ? std::sqrt(sum2 / report.num_inliers) : 0.0;
  return report;
}

}  // namespace omni3d
