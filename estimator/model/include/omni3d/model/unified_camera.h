#pragma once
// The unified (Mei) projection model of the paper, section 3.1: P = K o D o H (eq 5, without W).
//
//   H (eq 2):  Xs = X / |X|,  m = (Xs / (Zs + xi), Ys / (Zs + xi))
//   D (eq 3):  md = m (1 + k1 rho^2 + k2 rho^4 + k5 rho^6) + tangential(k3, k4)
//   K (eq 4):  u = gamma_u (xd + alpha yd) + u0,   v = gamma_v yd + v0
//   lift (eq 6): pixel -> md -> m (D inverted by Newton, with a convergence check) -> Xs
//
// Parameters, in the paper's order V2, V3, V4:
//   [xi, k1, k2, k3, k4, k5, alpha, gamma_u, gamma_v, u0, v0]
// k1, k2, k5 are radial, k3, k4 tangential (eq 3's order, NOT OpenCV's).
//
// Valid domain of project(): |X| > 0 and Zs > -min(xi, 1/xi) (for xi > 1 the other sheet projects
// to the same pixels, and lift() returns this one).
//
// Sign convention: gamma_u > 0 always. gamma_v carries the handedness: one mirror reflection
// reverses it, so for a catadioptric sensor whose frame is right-handed (z from the mirror focus
// toward the camera) gamma_v < 0; for a dioptric (fisheye) camera gamma_v > 0. Either way the
// sensor frame is a proper frame and estimated poses are proper rigid motions.
//
//   UnifiedCamera<double> cam = UnifiedCamera<double>::from_params({...});
//   Eigen::Vector2d px;  Eigen::Vector3d ray;
//   if (cam.project(point_in_sensor, &px) && cam.lift(px, &ray)) { ... }
#include <Eigen/Core>
#include <Eigen/LU>  // determinant() and inverse() of undistort()
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

namespace omni3d {

template <typename Scalar = double>
class UnifiedCamera {
 public:
  static constexpr int N = 11;
  enum Index { kXi, kK1, kK2, kK3, kK4, kK5, kAlpha, kGammaU, kGammaV, kU0, kV0 };
  using Vec2 = Eigen::Matrix<Scalar, 2, 1>;
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  using VecN = Eigen::Matrix<Scalar, N, 1>;
  using Mat23 = Eigen::Matrix<Scalar, 2, 3>;
  using Mat2N = Eigen::Matrix<Scalar, 2, N>;

  UnifiedCamera() { params_.setZero(); }
  explicit UnifiedCamera(const VecN& params) : params_(params) {}

  // xi, gamma and principal point with no distortion and no skew.
  static UnifiedCamera ideal(Scalar xi, Scalar gamma_u, Scalar gamma_v, Scalar u0, Scalar v0) {
    VecN p = VecN::Zero();
    p[kXi] = xi;
    p[kGammaU] = gamma_u;
    p[kGammaV] = gamma_v;
    p[kU0] = u0;
    p[kV0] = v0;
    return UnifiedCamera(p);
  }

  const VecN& params() const { return params_; }
  VecN& params() { return params_; }
  Scalar xi() const { return params_[kXi]; }
  Scalar gamma_u() const { return params_[kGammaU]; }
  Scalar gamma_v() const { return params_[kGammaV]; }
  Scalar u0() const { return params_[kU0]; }
  Scalar v0() const { return params_[kV0]; }
  Scalar alpha() const { return params_[kAlpha]; }

  // Names of the parameters in order, for files and messages.
  static const std::array<const char*, N>& names() {
    static const std::array<const char*, N> kNames = {
        "xi", "k1", "k2", "k3", "k4", "k5", "skew", "gamma_u", "gamma_v", "u0", "v0"};
    return kNames;
  }

  // Empty when the parameters are usable, else the reason (names the parameter).
  std::string invalid_reason() const {
    for (int i = 0; i < N; ++i) {
      if (!std::isfinite(scalar_value(params_[i]))) {
        return std::string(names()[i]) + " is not finite";
      }
    }
    if (scalar_value(xi()) < 0) return "xi must be >= 0";
    if (scalar_value(gamma_u()) <= 0) return "gamma_u must be > 0";
    if (scalar_value(gamma_v()) == 0) return "gamma_v must be non-zero";
    return "";
  }
  // The same test as invalid_reason() without building a message (project() calls it).
  bool is_valid() const {
    for (int i = 0; i < N; ++i) {
      if (!std::isfinite(scalar_value(params_[i]))) return false;
    }
    return scalar_value(xi()) >= 0 && scalar_value(gamma_u()) > 0 && scalar_value(gamma_v()) != 0;
  }

  // H then D: the distorted point on the normalised plane (eqs 2-3). False outside the domain.
  template <typename S = Scalar>
  bool project_to_plane(const Eigen::Matrix<S, 3, 1>& point, Eigen::Matrix<S, 2, 1>* md) const;

  // Full projection (eqs 2-4). Returns false (and leaves *pixel unchanged) outside the domain, for
  // a non-finite point or for invalid parameters; never produces NaN. Jacobians are d pixel / d
  // point (2x3) and d pixel / d params (2x11), computed analytically when the pointers are
  // non-null.
  bool project(const Vec3& point, Vec2* pixel, Mat23* d_pixel_d_point = nullptr,
               Mat2N* d_pixel_d_params = nullptr) const;

  // Bearing (unit vector) of a pixel, eq 6 after inverting D. False when D does not converge or
  // the pixel has no ray (outside the model's image).
  bool lift(const Vec2& pixel, Vec3* bearing) const;

  // The distortion D of eq 3 and its 2x2 Jacobian with respect to m.
  Vec2 distort(const Vec2& m, Eigen::Matrix<Scalar, 2, 2>* d_md_d_m = nullptr) const;
  // Inverse of D by Newton's method; false when it does not converge (to ~1e-12 in double).
  bool undistort(const Vec2& md, Vec2* m) const;

  template <typename S2>
  UnifiedCamera<S2> cast() const {
    return UnifiedCamera<S2>(params_.template cast<S2>());
  }

 private:
  static double epsilon() {
    if constexpr (std::is_arithmetic_v<Scalar>) {
      return static_cast<double>(std::numeric_limits<Scalar>::epsilon());
    } else {
      return std::numeric_limits<double>::epsilon();  // ceres::Jet<double, N>
    }
  }
  template <typename S>
  static double scalar_value(const S& s) {
    if constexpr (std::is_arithmetic_v<S>) {
      return static_cast<double>(s);
    } else {
      return static_cast<double>(s.a);  // ceres::Jet
    }
  }

  VecN params_;
};

// ---------------------------------------------------------------------------------------------
// Implementation.

template <typename Scalar>
template <typename S>
bool UnifiedCamera<Scalar>::project_to_plane(const Eigen::Matrix<S, 3, 1>& point,
                                             Eigen::Matrix<S, 2, 1>* md) const {
  using std::sqrt;
  const S xi_s = S(params_[kXi]);
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(scalar_value(point[i]))) return false;  // inf / inf would give NaN below
  }
  const S norm = sqrt(point.squaredNorm());
  if (!(scalar_value(norm) > 1e-300) || !std::isfinite(scalar_value(norm))) return false;
  const S zs = point.z() / norm;
  const double xi_d = scalar_value(xi_s);
  const double z_min = -(xi_d > 1.0 ? 1.0 / xi_d : xi_d);
  const S denom = zs + xi_s;
  if (!(scalar_value(zs) > z_min) || !(scalar_value(denom) > 1e-12)) return false;
  const S x = point.x() / norm / denom;
  const S y = point.y() / norm / denom;
  const S rho2 = x * x + y * y;
  const S radial = S(1.0) + S(params_[kK1]) * rho2 + S(params_[kK2]) * rho2 * rho2 +
                   S(params_[kK5]) * rho2 * rho2 * rho2;
  const S k3 = S(params_[kK3]);
  const S k4 = S(params_[kK4]);
  (*md)[0] = x * radial + S(2.0) * k3 * x * y + k4 * (rho2 + S(2.0) * x * x);
  (*md)[1] = y * radial + S(2.0) * k4 * x * y + k3 * (rho2 + S(2.0) * y * y);
  return true;
}

template <typename Scalar>
typename UnifiedCamera<Scalar>::Vec2 UnifiedCamera<Scalar>::distort(
    const Vec2& m, Eigen::Matrix<Scalar, 2, 2>* d_md_d_m) const {
  const Scalar x = m[0], y = m[1];
  const Scalar k1 = params_[kK1], k2 = params_[kK2], k3 = params_[kK3], k4 = params_[kK4],
               k5 = params_[kK5];
  const Scalar rho2 = x * x + y * y;
  const Scalar radial = Scalar(1) + k1 * rho2 + k2 * rho2 * rho2 + k5 * rho2 * rho2 * rho2;
  Vec2 md(x * radial + Scalar(2) * k3 * x * y + k4 * (rho2 + Scalar(2) * x * x),
          y * radial + Scalar(2) * k4 * x * y + k3 * (rho2 + Scalar(2) * y * y));
  if (d_md_d_m) {
    // d radial / d x = r' x with r' = 2 k1 + 4 k2 rho^2 + 6 k5 rho^4.
    const Scalar rp = Scalar(2) * k1 + Scalar(4) * k2 * rho2 + Scalar(6) * k5 * rho2 * rho2;
    (*d_md_d_m)(0, 0) = radial + rp * x * x + Scalar(2) * k3 * y + Scalar(6) * k4 * x;
    (*d_md_d_m)(0, 1) = rp * x * y + Scalar(2) * k3 * x + Scalar(2) * k4 * y;
    (*d_md_d_m)(1, 0) = rp * x * y + Scalar(2) * k4 * y + Scalar(2) * k3 * x;
    (*d_md_d_m)(1, 1) = radial + rp * y * y + Scalar(2) * k4 * x + Scalar(6) * k3 * y;
  }
  return md;
}

template <typename Scalar>
bool UnifiedCamera<Scalar>::undistort(const Vec2& md, Vec2* m) const {
  if (!std::isfinite(scalar_value(md[0])) || !std::isfinite(scalar_value(md[1]))) return false;
  // Tolerances scale with the precision of Scalar (1.4e-14 and 9e-13 for double), so that the
  // float instantiation converges too.
  const double converged = 64.0 * epsilon() * (1.0 + scalar_value(md.norm()));
  Vec2 estimate = md;
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix<Scalar, 2, 2> jac;
    const Vec2 residual = distort(estimate, &jac) - md;
    if (scalar_value(residual.norm()) <= converged) break;
    const Scalar det = jac.determinant();
    if (!(std::abs(scalar_value(det)) > 1e-12)) return false;
    estimate -= jac.inverse() * residual;
    if (!std::isfinite(scalar_value(estimate[0])) || !std::isfinite(scalar_value(estimate[1]))) {
      return false;
    }
  }
  Eigen::Matrix<Scalar, 2, 2> jac;
  const Vec2 final_residual = distort(estimate, &jac) - md;
  if (!(scalar_value(final_residual.norm()) <= 64.0 * converged)) return false;
  // Only the branch of D that contains m = 0 is physical: beyond the fold of a strong barrel
  // distortion D has other preimages, where the radial factor or its derivative is negative.
  // For radial D those are the eigenvalues of the Jacobian: both must be positive.
  if (!(scalar_value(jac.determinant()) > 0.0) || !(scalar_value(jac.trace()) > 0.0)) {
    return false;
  }
  *m = estimate;
  return true;
}

template <typename Scalar>
bool UnifiedCamera<Scalar>::project(const Vec3& point, Vec2* pixel, Mat23* d_pixel_d_point,
                                    Mat2N* d_pixel_d_params) const {
  using std::sqrt;
  if (!is_valid()) return false;
  Vec2 md;
  if (!project_to_plane<Scalar>(point, &md)) return false;
  const Scalar gu = params_[kGammaU], gv = params_[kGammaV], alpha = params_[kAlpha];
  const Vec2 projected(gu * (md[0] + alpha * md[1]) + params_[kU0], gv * md[1] + params_[kV0]);
  if (!std::isfinite(scalar_value(projected[0])) || !std::isfinite(scalar_value(projected[1]))) {
    return false;  // the distortion polynomial overflowed
  }
  *pixel = projected;
  if (!d_pixel_d_point && !d_pixel_d_params) return true;

  // m = (X, Y) / w with w = Z + xi |X|.
  const Scalar xi_v = params_[kXi];
  const Scalar n = sqrt(point.squaredNorm());
  const Scalar w = point.z() + xi_v * n;
  const Vec2 m(point.x() / w, point.y() / w);
  Eigen::Matrix<Scalar, 2, 2> d_md_d_m;
  distort(m, &d_md_d_m);
  Eigen::Matrix<Scalar, 2, 2> d_pixel_d_md;
  d_pixel_d_md << gu, gu * alpha, Scalar(0), gv;

  if (d_pixel_d_point) {
    const Vec3 d_w_d_point(xi_v * point.x() / n, xi_v * point.y() / n,
                           Scalar(1) + xi_v * point.z() / n);
    Mat23 d_m_d_point;
    d_m_d_point.row(0) = -point.x() / (w * w) * d_w_d_point.transpose();
    d_m_d_point.row(1) = -point.y() / (w * w) * d_w_d_point.transpose();
    d_m_d_point(0, 0) += Scalar(1) / w;
    d_m_d_point(1, 1) += Scalar(1) / w;
    *d_pixel_d_point = d_pixel_d_md * d_md_d_m * d_m_d_point;
  }
  if (d_pixel_d_params) {
    d_pixel_d_params->setZero();
    const Vec2 d_m_d_xi(-point.x() * n / (w * w), -point.y() * n / (w * w));
    d_pixel_d_params->col(kXi) = d_pixel_d_md * d_md_d_m * d_m_d_xi;
    const Scalar x = m[0], y = m[1], rho2 = x * x + y * y;
    Eigen::Matrix<Scalar, 2, 5> d_md_d_k;  // columns k1, k2, k3, k4, k5
    d_md_d_k << x * rho2, x * rho2 * rho2, Scalar(2) * x * y, rho2 + Scalar(2) * x * x,
        x * rho2 * rho2 * rho2,  //
        y * rho2, y * rho2 * rho2, rho2 + Scalar(2) * y * y, Scalar(2) * x * y,
        y * rho2 * rho2 * rho2;
    d_pixel_d_params->template block<2, 5>(0, kK1) = d_pixel_d_md * d_md_d_k;
    (*d_pixel_d_params)(0, kAlpha) = gu * md[1];
    (*d_pixel_d_params)(0, kGammaU) = md[0] + alpha * md[1];
    (*d_pixel_d_params)(1, kGammaV) = md[1];
    (*d_pixel_d_params)(0, kU0) = Scalar(1);
    (*d_pixel_d_params)(1, kV0) = Scalar(1);
  }
  return true;
}

template <typename Scalar>
bool UnifiedCamera<Scalar>::lift(const Vec2& pixel, Vec3* bearing) const {
  using std::sqrt;
  if (!is_valid()) return false;
  const Scalar yd = (pixel[1] - params_[kV0]) / params_[kGammaV];
  const Scalar xd = (pixel[0] - params_[kU0]) / params_[kGammaU] - params_[kAlpha] * yd;
  Vec2 m;
  if (!undistort(Vec2(xd, yd), &m)) return false;
  const Scalar xi_v = params_[kXi];
  const Scalar rho2 = m.squaredNorm();
  const Scalar discriminant = Scalar(1) + (Scalar(1) - xi_v * xi_v) * rho2;
  if (!(scalar_value(discriminant) >= 0)) return false;
  const Scalar eta = (xi_v + sqrt(discriminant)) / (rho2 + Scalar(1));  // eq 6
  *bearing = Vec3(eta * m[0], eta * m[1], eta - xi_v);
  return true;
}

}  // namespace omni3d
