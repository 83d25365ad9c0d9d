// The unified model (paper eqs 2-4, 6): lift and project invert each other over the valid
// domain, the analytic Jacobians match numeric ones, and bad input gives false, never NaN.
#include "omni3d/model/unified_camera.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;
using Params = Camera::VecN;

// Random parameters with distortion; xi in [0, 1.4] (both sides of 1), either sign of gamma_v.
Camera random_camera(std::mt19937& rng) {
  auto u = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  Params p;
  p[Camera::kXi] = u(0.0, 1.4);
  p[Camera::kK1] = u(-0.05, 0.05);
  p[Camera::kK2] = u(-0.01, 0.01);
  p[Camera::kK3] = u(-2e-3, 2e-3);
  p[Camera::kK4] = u(-2e-3, 2e-3);
  p[Camera::kK5] = u(-1e-3, 1e-3);
  p[Camera::kAlpha] = u(-1e-3, 1e-3);
  p[Camera::kGammaU] = u(200.0, 600.0);
  p[Camera::kGammaV] = p[Camera::kGammaU] * u(0.95, 1.05) * (u(0, 1) < 0.7 ? -1.0 : 1.0);
  p[Camera::kU0] = u(400.0, 600.0);
  p[Camera::kV0] = u(400.0, 600.0);
  return Camera(p);
}

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

// The valid domain used by these tests: Zs above the model's limit -min(xi, 1/xi) by a margin
// (near the limit for xi > 1 the lift is ill-conditioned by nature), and rho <= 1.5 on the
// normalised plane, where the random distortions above are invertible.
bool in_test_domain(const Camera& cam, const Eigen::Vector3d& unit) {
  const double xi = cam.xi();
  const double z_min = -(xi > 1.0 ? 1.0 / xi : xi);
  if (unit.z() < z_min + 0.02) return false;
  const double rho = unit.head<2>().norm() / (unit.z() + xi);
  return rho <= 1.5;
}

TEST(UnifiedCamera, LiftOfProjectRecoversTheBearing) {
  std::mt19937 rng(1);
  int compared = 0;
  double worst = 0.0;
  for (int c = 0; c < 200; ++c) {
    const Camera cam = random_camera(rng);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d unit = random_unit(rng);
      if (!in_test_domain(cam, unit)) continue;
      const Eigen::Vector3d point = unit * std::uniform_real_distribution<double>(0.1, 50.0)(rng);
      Eigen::Vector2d px;
      ASSERT_TRUE(cam.project(point, &px));
      Eigen::Vector3d bearing;
      ASSERT_TRUE(cam.lift(px, &bearing)) << cam.params().transpose();
      worst = std::max(worst, (bearing - unit).norm());
      ++compared;
    }
  }
  EXPECT_GT(compared, 10000);
  EXPECT_LT(worst, 1e-9);
}

TEST(UnifiedCamera, ProjectOfLiftRecoversThePixel) {
  std::mt19937 rng(2);
  int compared = 0;
  double worst = 0.0;
  for (int c = 0; c < 200; ++c) {
    const Camera cam = random_camera(rng);
    for (int i = 0; i < 200; ++i) {
      // A pixel whose undistorted point lies in the test domain: pick the bearing, then the pixel.
      const Eigen::Vector3d unit = random_unit(rng);
      if (!in_test_domain(cam, unit)) continue;
      Eigen::Vector2d px, again;
      ASSERT_TRUE(cam.project(unit, &px));
      px += Eigen::Vector2d(std::uniform_real_distribution<double>(-0.5, 0.5)(rng),
                            std::uniform_real_distribution<double>(-0.5, 0.5)(rng));
      Eigen::Vector3d bearing;
      if (!cam.lift(px, &bearing)) continue;  // the jitter left the model's image (xi > 1)
      ASSERT_NEAR(bearing.norm(), 1.0, 1e-12);
      ASSERT_TRUE(cam.project(bearing, &again));
      worst = std::max(worst, (again - px).norm());
      ++compared;
    }
  }
  EXPECT_GT(compared, 10000);
  EXPECT_LT(worst, 1e-6);
}

TEST(UnifiedCamera, LiftIsEquation6WithoutDistortion) {
  // No distortion: lift must equal eq 6 written out directly.
  const Camera cam = Camera::ideal(0.8, 300.0, -310.0, 512.0, 500.0);
  const Eigen::Vector2d px(700.0, 350.0);
  const double x = (px.x() - 512.0) / 300.0, y = (px.y() - 500.0) / -310.0, xi = 0.8;
  const double r2 = x * x + y * y;
  const double eta = (xi + std::sqrt(1.0 + (1.0 - xi * xi) * r2)) / (r2 + 1.0);
  Eigen::Vector3d bearing;
  ASSERT_TRUE(cam.lift(px, &bearing));
  EXPECT_NEAR((bearing - Eigen::Vector3d(eta * x, eta * y, eta - xi)).norm(), 0.0, 1e-15);
}

// Central differences in double.
template <typename F>
Eigen::MatrixXd numeric_jacobian(const F& f, const Eigen::VectorXd& x, double step) {
  const Eigen::Vector2d f0 = f(x);
  Eigen::MatrixXd jac(f0.size(), x.size());
  for (int k = 0; k < x.size(); ++k) {
    const double h = step * std::max(1.0, std::abs(x[k]));
    Eigen::VectorXd plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    jac.col(k) = (f(plus) - f(minus)) / (2.0 * h);
  }
  return jac;
}

// Analytic Jacobians of UnifiedCamera<Scalar> against numeric differences of the double model.
template <typename Scalar>
void check_jacobians(double tolerance) {
  std::mt19937 rng(3);
  int checked = 0;
  for (int c = 0; c < 50; ++c) {
    const Camera cam = random_camera(rng);
    const UnifiedCamera<Scalar> cam_s = cam.cast<Scalar>();
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d unit = random_unit(rng);
      if (!in_test_domain(cam, unit)) continue;
      const Eigen::Vector3d point = unit * 3.0;
      typename UnifiedCamera<Scalar>::Vec2 px;
      typename UnifiedCamera<Scalar>::Mat23 d_point;
      typename UnifiedCamera<Scalar>::Mat2N d_params;
      ASSERT_TRUE(cam_s.project(point.cast<Scalar>(), &px, &d_point, &d_params));

      auto of_point = [&](const Eigen::VectorXd& x) {
        Eigen::Vector2d out;
        EXPECT_TRUE(cam.project(Eigen::Vector3d(x), &out));
        return out;
      };
      auto of_params = [&](const Eigen::VectorXd& x) {
        Eigen::Vector2d out;
        EXPECT_TRUE(Camera(Params(x)).project(point, &out));
        return out;
      };
      const Eigen::MatrixXd num_point = numeric_jacobian(of_point, point, 1e-6);
      const Eigen::MatrixXd num_params = numeric_jacobian(of_params, cam.params(), 1e-7);
      const Eigen::MatrixXd ana_point = d_point.template cast<double>();
      const Eigen::MatrixXd ana_params = d_params.template cast<double>();
      ASSERT_LT((ana_point - num_point).norm(), tolerance * (1.0 + num_point.norm()))
          << "analytic\n"
          << ana_point << "\nnumeric\n"
          << num_point;
      for (int k = 0; k < Camera::N; ++k) {
        ASSERT_LT((ana_params.col(k) - num_params.col(k)).norm(),
                  tolerance * (1.0 + num_params.col(k).norm()))
            << Camera::names()[k] << ": analytic " << ana_params.col(k).transpose() << " numeric "
            << num_params.col(k).transpose();
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(UnifiedCamera, AnalyticJacobiansMatchNumericDouble) { check_jacobians<double>(1e-6); }
TEST(UnifiedCamera, AnalyticJacobiansMatchNumericFloat) { check_jacobians<float>(1e-3); }

TEST(UnifiedCamera, FloatLiftConverges) {
  const UnifiedCamera<float> cam = Camera::ideal(0.9, 300.0, -300.0, 512.0, 512.0).cast<float>();
  Eigen::Vector3f bearing;
  ASSERT_TRUE(cam.lift(Eigen::Vector2f(700.0f, 400.0f), &bearing));
  Eigen::Vector2f px;
  ASSERT_TRUE(cam.project(bearing, &px));
  EXPECT_LT((px - Eigen::Vector2f(700.0f, 400.0f)).norm(), 1e-3f);
}

// --- Bad input: false, never NaN, output untouched. ---

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

void expect_rejected(const Camera& cam, const std::string& reason_part) {
  EXPECT_FALSE(cam.is_valid());
  EXPECT_NE(cam.invalid_reason().find(reason_part), std::string::npos) << cam.invalid_reason();
  Eigen::Vector2d px(-7.0, -7.0);
  Camera::Mat23 d_point;
  Camera::Mat2N d_params;
  EXPECT_FALSE(cam.project(Eigen::Vector3d(0.1, 0.2, 1.0), &px, &d_point, &d_params));
  EXPECT_EQ(px, Eigen::Vector2d(-7.0, -7.0));
  Eigen::Vector3d bearing(-7.0, -7.0, -7.0);
  EXPECT_FALSE(cam.lift(Eigen::Vector2d(500.0, 500.0), &bearing));
  EXPECT_EQ(bearing, Eigen::Vector3d(-7.0, -7.0, -7.0));
}

TEST(UnifiedCamera, InvalidParametersAreRejected) {
  const Camera good = Camera::ideal(0.9, 300.0, -300.0, 512.0, 512.0);
  EXPECT_TRUE(good.is_valid());
  EXPECT_EQ(good.invalid_reason(), "");
  auto with = [&](int index, double value) {
    Params p = good.params();
    p[index] = value;
    return Camera(p);
  };
  expect_rejected(with(Camera::kXi, -0.1), "xi");
  expect_rejected(with(Camera::kGammaU, 0.0), "gamma_u");
  expect_rejected(with(Camera::kGammaU, -300.0), "gamma_u");
  expect_rejected(with(Camera::kGammaV, 0.0), "gamma_v");
  for (int k = 0; k < Camera::N; ++k) {
    expect_rejected(with(k, kNaN), Camera::names()[k]);
    expect_rejected(with(k, kInf), Camera::names()[k]);
  }
}

TEST(UnifiedCamera, PointsOutsideTheDomainAreRejected) {
  for (double xi : {0.0, 0.5, 1.0, 1.3}) {
    const Camera cam = Camera::ideal(xi, 300.0, -300.0, 512.0, 512.0);
    const double z_limit = -(xi > 1.0 ? 1.0 / xi : xi);
    // Bearings just below the limit (on the unit sphere), the origin, non-finite points.
    const double below = z_limit - 1e-3;
    const Eigen::Vector3d outside(std::sqrt(1.0 - below * below), 0.0, below);
    for (const Eigen::Vector3d& point :
         {outside, Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::Zero().eval(),
          Eigen::Vector3d(kNaN, 0, 1), Eigen::Vector3d(kInf, 0, 1), Eigen::Vector3d(0, 0, kInf)}) {
      Eigen::Vector2d px(-7.0, -7.0);
      Camera::Mat23 d_point;
      EXPECT_FALSE(cam.project(point, &px, &d_point))
          << "xi " << xi << " point " << point.transpose();
      EXPECT_EQ(px, Eigen::Vector2d(-7.0, -7.0));
    }
    // Just inside the limit projects to finite pixels.
    const double above = z_limit + 1e-3;
    Eigen::Vector2d px;
    EXPECT_TRUE(cam.project(Eigen::Vector3d(std::sqrt(1.0 - above * above), 0.0, above), &px));
    EXPECT_TRUE(px.allFinite());
  }
}

TEST(UnifiedCamera, PixelsWithoutARayAreRejected) {
  // xi > 1: the model's image is a disc of radius gamma / sqrt(xi^2 - 1) in normalised units.
  const Camera cam = Camera::ideal(1.3, 300.0, -300.0, 512.0, 512.0);
  const double rim = 300.0 / std::sqrt(1.3 * 1.3 - 1.0);
  Eigen::Vector3d bearing(-7.0, -7.0, -7.0);
  EXPECT_FALSE(cam.lift(Eigen::Vector2d(512.0 + rim * 1.01, 512.0), &bearing));
  EXPECT_FALSE(cam.lift(Eigen::Vector2d(kNaN, 512.0), &bearing));
  EXPECT_FALSE(cam.lift(Eigen::Vector2d(kInf, 512.0), &bearing));
  EXPECT_EQ(bearing, Eigen::Vector3d(-7.0, -7.0, -7.0));
  EXPECT_TRUE(cam.lift(Eigen::Vector2d(512.0 + rim * 0.99, 512.0), &bearing));
  EXPECT_TRUE(bearing.allFinite());
}

TEST(UnifiedCamera, DivergingUndistortionIsReported) {
  // A distortion that folds over (md is not invertible far out): Newton must report failure
  // rather than return a wrong point.
  Params p = Camera::ideal(0.5, 300.0, -300.0, 512.0, 512.0).params();
  p[Camera::kK1] = -0.5;
  const Camera cam(p);
  // rho (1 - 0.5 rho^2) peaks at 0.544 (rho = 0.816); md beyond that has no preimage.
  Eigen::Vector2d m(-7.0, -7.0);
  EXPECT_FALSE(cam.undistort(Eigen::Vector2d(0.6, 0.0), &m));
  EXPECT_EQ(m, Eigen::Vector2d(-7.0, -7.0));
  ASSERT_TRUE(cam.undistort(Eigen::Vector2d(0.3, 0.1), &m));
  EXPECT_LT((cam.distort(m) - Eigen::Vector2d(0.3, 0.1)).norm(), 1e-14);
}

}  // namespace
}  // namespace omni3d
