#include "omni3d/slam/pose_graph.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/ceres.h>
#include <ceres/manifold.h>

#include "omni3d/costs/solver_options.h"

namespace omni3d {
namespace {

struct RelativePoseError {
  RelativePoseError(const Rigid3d& from_from_to, double weight)
      : measured_(from_from_to), weight_(weight) {}

  // Blocks: world_from_a rotation (x, y, z, w), translation; world_from_b rotation, translation.
  template <typename T>
  bool operator()(const T* qa, const T* ta, const T* qb, const T* tb, T* residuals) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Map<const Eigen::Quaternion<T>> q_a(qa), q_b(qb);
    const Eigen::Map<const Vec3> t_a(ta), t_b(tb);
    const Eigen::Quaternion<T> q_ab = q_a.conjugate() * q_b;
    const Vec3 t_ab = q_a.conjugate() * (t_b - t_a);
    const Eigen::Quaternion<T> q_err = measured_.rotation.cast<T>().conjugate() * q_ab;
    const Vec3 t_err = t_ab - measured_.translation.cast<T>();
    for (int i = 0; i < 3; ++i) {
      residuals[i] = T(2.0 * weight_) * q_err.vec()[i];
      residuals[3 + i] = T(weight_) * t_err[i];
    }
    return true;
  }

  static ceres::CostFunction* Create(const Rigid3d& m, double w) {
    return new ceres::AutoDiffCostFunction<RelativePoseError, 6, 4, 3, 4, 3>(
        new RelativePoseError(m, w));
  }

 private:
  Rigid3d measured_;
  double weight_;
};

}  // namespace

double optimise_pose_graph(const std::vector<PoseGraphEdge>& edges, std::vector<Rigid3d>* poses) {
  std::vector<Eigen::Quaterniond> q;
  std::vector<Eigen::Vector3d> t;
  for (const Rigid3d& p : *poses) {
    q.push_back(p.rotation);
    t.push_back(p.translation);
  }
  ceres::Problem::Options po;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  ceres::EigenQuaternionManifold manifold;
  for (const PoseGraphEdge& e : edges) {
    problem.AddResidualBlock(RelativePoseError::Create(e.from_from_to, e.weight), nullptr,
                             q[e.from].coeffs().data(), t[e.from].data(), q[e.to].coeffs().data(),
                             t[e.to].data());
  }
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!problem.HasParameterBlock(q[i].coeffs().data())) continue;
    problem.SetManifold(q[i].coeffs().data(), &manifold);
  }
  if (problem.HasParameterBlock(q[0].coeffs().data())) {
    problem.SetParameterBlockConstant(q[0].coeffs().data());
    problem.SetParameterBlockConstant(t[0].data());
  }
  ceres::Solver::Summary summary;
  ceres::Solve(
      solver_options({.linear_solver = ceres::SPARSE_NORMAL_CHOLESKY, .max_iterations = 100}),
      &problem, &summary);
  for (std::size_t i = 0; i < q.size(); ++i) (*poses)[i] = Rigid3d(q[i], t[i]);
  return summary.final_cost;
}

}  // namespace omni3d
