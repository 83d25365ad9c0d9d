#include "omni3d/stereo/absolute_orientation.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "omni3d/io/error.h"

namespace omni3d {

AbsoluteOrientation absolute_orientation(const std::vector<Eigen::Vector3d>& points_in_a,
                                         const std::vector<Eigen::Vector3d>& points_in_b) {
  if (points_in_a.size() != points_in_b.size()) {
    throw EstimationError("absolute orientation: the two point sets differ in size");
  }
  const int n = static_cast<int>(points_in_a.size());
  if (n < 3) {
    throw EstimationError("absolute orientation: need at least 3 points, got " + std::to_string(n));
  }
  Eigen::Matrix3Xd a(3, n), b(3, n);
  for (int i = 0; i < n; ++i) {
    a.col(i) = points_in_a[i];
    b.col(i) = points_in_b[i];
  }
  // Collinear points leave the rotation about their line free. The spread is the singular values
  // of the centred points, taken from the 3 x 3 triangle of their QR factors (the same values,
  // without squaring the condition number): a fixed-size SVD, far cheaper to compile than the
  // dynamic-size one.
  const Eigen::MatrixX3d centred = (a.colwise() - a.rowwise().mean()).transpose();
  const Eigen::Matrix3d r = Eigen::HouseholderQR<Eigen::MatrixX3d>(centred)
                                .matrixQR()
                                .topRows<3>()
                                .triangularView<Eigen::Upper>();
  const Eigen::Vector3d spread = Eigen::JacobiSVD<Eigen::Matrix3d>(r).singularValues();
  if (!(spread[1] > 1e-9 * std::max(spread[0], 1e-300))) {
    throw EstimationError("absolute orientation: the points are collinear (or coincide)");
  }
  const Eigen::Matrix4d transform = Eigen::umeyama(a, b, /*with_scaling=*/false);
  AbsoluteOrientation fit;
  fit.b_from_a = Rigid3d(Eigen::Matrix3d(transform.topLeftCorner<3, 3>()),
                         Eigen::Vector3d(transform.topRightCorner<3, 1>()));
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += (fit.b_from_a * points_in_a[i] - points_in_b[i]).squaredNorm();
  fit.rms_m = std::sqrt(sum / n);
  return fit;
}

}  // namespace omni3d
