#pragma once
// The physical (non-central) catadioptric model: the real hyperbolic mirror (a, b, rim), the pose
// of the camera relative to the mirror, and the pinhole camera's intrinsics and radial
// distortion, for any camera placement (issue 25). At the single-viewpoint placement without
// lens distortion it is the unified model exactly (hyperbolic_mirror.h); elsewhere every pixel
// has its own ray origin on the mirror.
//
// Parameters (one vector, templated so that Ceres can differentiate project()):
//   [a, b, fx, fy, cx, cy, k1, k2, skew, offset_x, offset_y, offset_z, tilt_x, tilt_y, tilt_z]
//   a, b:            the hyperboloid (z - e)^2 / a^2 - r^2 / b^2 = 1 around F (metres)
//   fx .. cy, skew:  u = fx (xd + skew yd) + cx, v = fy yd + cy (camera frame: z along the axis,
//                    x right, y down), the unified model's K (eq 4)
//   k1, k2:          radial distortion xd = x (1 + k1 r^2 + k2 r^4) on the camera's normalised
//                    plane: eq 3's radial terms, the same convention as the unified model's
//   offset:          camera centre minus F' = (0, 0, 2e), sensor frame, metres
//   tilt:            rotation vector (radians) in the camera frame after the nominal orientation:
//                    sensor_from_camera.R = R_nominal * exp(tilt) (sim::CameraPlacement's
//                    convention). The mirror is symmetric about its axis, so a rotation of the
//                    sensor frame about z is a gauge: calibration holds tilt_z.
// The rim radius is a known dimension of the mirror and not a parameter.
//
//   PhysicalCamera<double> cam(params, rim_radius);
//   Eigen::Vector2d px;  if (cam.project(point_in_sensor, &px)) ...
//   std::optional<MirrorHit> ray = cam.lift(px);  // origin on the mirror, unit direction
//
// project() solves the 2-D reflection condition on the mirror surface (the mirror point M(x, y)
// whose normal bisects the directions to the camera centre and to the point) by Newton's method
// in double from the central solution (the mirror point on the ray from F), then takes one more
// Newton step in Scalar: at the converged point that step carries the implicit function
// theorem's exact first derivatives into ceres::Jet without differentiating the iterations.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "omni3d/model/hyperbolic_mirror.h"
#include "omni3d/model/rigid3.h"

namespace omni3d {

namespace physical {

enum Index {
  kA,
  kB,
  kFx,
  kFy,
  kCx,
  kCy,
  kK1,
  kK2,
  kSkew,
  kOffsetX,
  kOffsetY,
  kOffsetZ,
  kTiltX,
  kTiltY,
  kTiltZ
};
inline constexpr int kParams = 15;

const std::array<const char*, kParams>& names();

template <typename S>
double value_of(const S& s) {
  if constexpr (std::is_arithmetic_v<S>) {
    return static_cast<double>(s);
  } else {
    return static_cast<double>(s.a);  // ceres::Jet
  }
}

// R = exp(v) for a rotation vector v (Rodrigues), with the first-order series at small angles so
// that a Jet at v = 0 keeps its derivative.
template <typename T>
Eigen::Matrix<T, 3, 3> rotation_from_vector(const Eigen::Matrix<T, 3, 1>& v) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta2 = v.squaredNorm();
  Eigen::Matrix<T, 3, 3> k;
  k << T(0), -v.z(), v.y(), v.z(), T(0), -v.x(), -v.y(), v.x(), T(0);
  if (value_of(theta2) < 1e-20) return Eigen::Matrix<T, 3, 3>::Identity() + k;
  const T theta = sqrt(theta2);
  return Eigen::Matrix<T, 3, 3>::Identity() + (sin(theta) / theta) * k +
         ((T(1) - cos(theta)) / theta2) * (k * k);
}

// The mirror's z at (x, y) (hyperbolic_mirror.h) and its gradient.
template <typename T>
T surface_z(const T& a, const T& b, const T& x, const T& y, T* dz_dx, T* dz_dy) {
  using std::sqrt;
  const T e = sqrt(a * a + b * b);
  const T root = sqrt(T(1) + (x * x + y * y) / (b * b));
  *dz_dx = -a * x / (b * b * root);
  *dz_dy = -a * y / (b * b * root);
  return e - a * root;
}

// The reflection condition at the mirror point (x, y): the tangential components of the sum of
// the unit directions from the mirror point to the camera centre and to the point. Zero at the
// reflection point (the normal bisects them).
template <typename T>
Eigen::Matrix<T, 2, 1> reflection_condition(const Eigen::Matrix<T, 3, 1>& centre,
                                            const Eigen::Matrix<T, 3, 1>& point, const T& a,
                                            const T& b, const T& x, const T& y) {
  T zx, zy;
  const Eigen::Matrix<T, 3, 1> m(x, y, surface_z(a, b, x, y, &zx, &zy));
  const Eigen::Matrix<T, 3, 1> sum = (centre - m).normalized() + (point - m).normalized();
  return Eigen::Matrix<T, 2, 1>(sum.x() + zx * sum.z(), sum.y() + zy * sum.z());
}

// Newton's method on reflection_condition in double from the central solution. False when it
// does not converge or the point is not seen in the mirror (behind it, or beyond `rim`).
bool solve_reflection_point(const Eigen::Vector3d& centre, const Eigen::Vector3d& point, double a,
                            double b, double rim, Eigen::Vector2d* xy, Eigen::Matrix2d* jacobian);

}  // namespace physical

template <typename Scalar = double>
class PhysicalCamera {
 public:
  static constexpr int N = physical::kParams;
  using Vec2 = Eigen::Matrix<Scalar, 2, 1>;
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  using VecN = Eigen::Matrix<Scalar, N, 1>;

  PhysicalCamera() { params_.setZero(); }
  PhysicalCamera(const VecN& params, double rim_radius) : params_(params), rim_(rim_radius) {}
  // The parameters of a mirror, a camera and the camera's pose (skew 0). The rotation about the
  // mirror axis is folded into the tilt as is (tilt_z may then be non-zero).
  static PhysicalCamera from_sensor(const CatadioptricSensor& sensor);

  const VecN& params() const { return params_; }
  VecN& params() { return params_; }
  double rim_radius() const { return rim_; }

  // The camera's pose in the sensor frame (offset from F' and tilt, see above).
  Rigid3<Scalar> sensor_from_camera() const;
  // The same sensor in the renderer's terms (requires skew = 0 and Scalar = double).
  CatadioptricSensor to_sensor(int width, int height) const;
  std::string invalid_reason() const;

  // The pixel at which a point (sensor frame) is seen through the mirror; false when it is not
  // (no reflection point inside the rim, behind the camera, no convergence).
  bool project(const Vec3& point, Vec2* pixel) const;
  // The reflected ray of a pixel: origin on the mirror, unit direction (the renderer's
  // CatadioptricSensor::pixel_to_reflected_ray). nullopt when the pixel does not see the mirror.
  std::optional<MirrorHit> lift(const Eigen::Vector2d& pixel) const;
  // The image of the rim seen directly by the camera (the border circle of paper Fig 3): the mean
  // of `samples` projected rim points and their mean distance from it (the definition of
  // CatadioptricSensor::rim_image_radius_px). False when the rim is behind the camera.
  bool rim_image(Vec2* centre, Scalar* radius, int samples = 64) const;

  template <typename S2>
  PhysicalCamera<S2> cast() const {
    return PhysicalCamera<S2>(params_.template cast<S2>(), rim_);
  }

 private:
  Vec2 pinhole(const Vec3& point_in_camera) const;

  VecN params_;
  double rim_ = 0.0;
};

// ---------------------------------------------------------------------------------------------
// Implementation.

template <typename Scalar>
Rigid3<Scalar> PhysicalCamera<Scalar>::sensor_from_camera() const {
  using std::sqrt;
  using namespace physical;
  // R_nominal: 180 degrees about x (CatadioptricSensor::nominal_placement).
  Eigen::Matrix<Scalar, 3, 3> nominal = Eigen::Matrix<Scalar, 3, 3>::Zero();
  nominal(0, 0) = Scalar(1);
  nominal(1, 1) = Scalar(-1);
  nominal(2, 2) = Scalar(-1);
  const Vec3 tilt(params_[kTiltX], params_[kTiltY], params_[kTiltZ]);
  const Scalar e = sqrt(params_[kA] * params_[kA] + params_[kB] * params_[kB]);
  const Vec3 centre(params_[kOffsetX], params_[kOffsetY], Scalar(2) * e + params_[kOffsetZ]);
  Rigid3<Scalar> out;
  out.rotation = Eigen::Quaternion<Scalar>(nominal * rotation_from_vector(tilt));
  out.translation = centre;
  return out;
}

template <typename Scalar>
typename PhysicalCamera<Scalar>::Vec2 PhysicalCamera<Scalar>::pinhole(
    const Vec3& point_in_camera) const {
  using namespace physical;
  const Scalar x = point_in_camera.x() / point_in_camera.z();
  const Scalar y = point_in_camera.y() / point_in_camera.z();
  const Scalar r2 = x * x + y * y;
  const Scalar radial = Scalar(1) + params_[kK1] * r2 + params_[kK2] * r2 * r2;
  const Scalar xd = x * radial, yd = y * radial;
  return Vec2(params_[kFx] * (xd + params_[kSkew] * yd) + params_[kCx],
              params_[kFy] * yd + params_[kCy]);
}

template <typename Scalar>
bool PhysicalCamera<Scalar>::project(const Vec3& point, Vec2* pixel) const {
  using namespace physical;
  const Rigid3<Scalar> sensor_from_cam = sensor_from_camera();
  const Vec3& centre = sensor_from_cam.translation;
  Eigen::Vector3d centre_d, point_d;
  for (int i = 0; i < 3; ++i) {
    centre_d[i] = value_of(centre[i]);
    point_d[i] = value_of(point[i]);
  }
  Eigen::Vector2d xy;
  Eigen::Matrix2d jacobian;
  if (!solve_reflection_point(centre_d, point_d, value_of(params_[kA]), value_of(params_[kB]), rim_,
                              &xy, &jacobian)) {
    return false;
  }
  // One Newton step in Scalar from the converged point: its value moves by rounding only, its
  // derivatives are -J^-1 dF/dparams (the implicit function theorem).
  const Scalar x0(xy.x()), y0(xy.y());
  const Vec2 f = reflection_condition<Scalar>(centre, point, params_[kA], params_[kB], x0, y0);
  const Eigen::Matrix2d inverse = jacobian.inverse();
  const Scalar x = x0 - (Scalar(inverse(0, 0)) * f.x() + Scalar(inverse(0, 1)) * f.y());
  const Scalar y = y0 - (Scalar(inverse(1, 0)) * f.x() + Scalar(inverse(1, 1)) * f.y());
  Scalar zx, zy;
  const Vec3 mirror_point(x, y, surface_z(params_[kA], params_[kB], x, y, &zx, &zy));
  const Vec3 in_camera = sensor_from_cam.rotation.conjugate() * (mirror_point - centre);
  if (!(value_of(in_camera.z()) > 1e-12)) return false;
  *pixel = pinhole(in_camera);
  return std::isfinite(value_of((*pixel)[0])) && std::isfinite(value_of((*pixel)[1]));
}

template <typename Scalar>
bool PhysicalCamera<Scalar>::rim_image(Vec2* centre, Scalar* radius, int samples) const {
  using std::sqrt;
  using namespace physical;
  const Rigid3<Scalar> sensor_from_cam = sensor_from_camera();
  const Scalar rim(rim_);
  Scalar zx, zy;
  const Scalar z = surface_z(params_[kA], params_[kB], rim, Scalar(0), &zx, &zy);
  std::vector<Vec2> pixels;
  Vec2 sum = Vec2::Zero();
  for (int i = 0; i < samples; ++i) {
    const double phi = 2.0 * M_PI * i / samples;
    const Vec3 point(rim * Scalar(std::cos(phi)), rim * Scalar(std::sin(phi)), z);
    const Vec3 in_camera =
        sensor_from_cam.rotation.conjugate() * (point - sensor_from_cam.translation);
    if (!(value_of(in_camera.z()) > 1e-12)) return false;
    pixels.push_back(pinhole(in_camera));
    sum += pixels.back();
  }
  *centre = sum / Scalar(samples);
  Scalar total(0);
  for (const Vec2& px : pixels) total += sqrt((px - *centre).squaredNorm());
  *radius = total / Scalar(samples);
  return true;
}

template <typename Scalar>
PhysicalCamera<Scalar> PhysicalCamera<Scalar>::from_sensor(const CatadioptricSensor& sensor) {
  using namespace physical;
  const HyperbolicMirror& mirror = sensor.mirror();
  const PinholeCamera& camera = sensor.camera();
  const Rigid3d nominal = CatadioptricSensor::nominal_placement(mirror);
  const Eigen::AngleAxisd tilt(nominal.rotation.conjugate() * sensor.sensor_from_camera().rotation);
  const Eigen::Vector3d offset = sensor.camera_centre() - nominal.translation;
  const Eigen::Vector3d tilt_vector = tilt.angle() * tilt.axis();
  VecN p = VecN::Zero();
  p << Scalar(mirror.a), Scalar(mirror.b), Scalar(camera.fx), Scalar(camera.fy), Scalar(camera.cx),
      Scalar(camera.cy), Scalar(camera.k1), Scalar(camera.k2), Scalar(0), Scalar(offset.x()),
      Scalar(offset.y()), Scalar(offset.z()), Scalar(tilt_vector.x()), Scalar(tilt_vector.y()),
      Scalar(tilt_vector.z());
  return PhysicalCamera(p, mirror.rim_radius);
}

template <typename Scalar>
CatadioptricSensor PhysicalCamera<Scalar>::to_sensor(int width, int height) const {
  using namespace physical;
  Eigen::Matrix<double, N, 1> p;
  for (int i = 0; i < N; ++i) p[i] = value_of(params_[i]);
  const HyperbolicMirror mirror{p[kA], p[kB], rim_};
  PinholeCamera camera;
  camera.fx = p[kFx];
  camera.fy = p[kFy];
  camera.cx = p[kCx];
  camera.cy = p[kCy];
  camera.k1 = p[kK1];
  camera.k2 = p[kK2];
  camera.width = width;
  camera.height = height;
  return CatadioptricSensor(mirror, camera, PhysicalCamera<double>(p, rim_).sensor_from_camera());
}

template <typename Scalar>
std::string PhysicalCamera<Scalar>::invalid_reason() const {
  using namespace physical;
  for (int i = 0; i < N; ++i) {
    if (!std::isfinite(value_of(params_[i]))) return std::string(names()[i]) + " is not finite";
  }
  if (!(value_of(params_[kA]) > 0) || !(value_of(params_[kB]) > 0)) {
    return "mirror a and b must be > 0";
  }
  if (!(rim_ > 0) || !std::isfinite(rim_)) return "mirror rim_radius must be > 0";
  if (!(value_of(params_[kFx]) > 0) || !(value_of(params_[kFy]) > 0)) {
    return "camera focal lengths must be > 0";
  }
  return "";
}

template <typename Scalar>
std::optional<MirrorHit> PhysicalCamera<Scalar>::lift(const Eigen::Vector2d& pixel) const {
  using namespace physical;
  // The renderer's reflection (CatadioptricSensor::pixel_to_reflected_ray), its pinhole without
  // skew: u' = fx xd + cx = u - fx skew yd.
  const double fx = value_of(params_[kFx]), fy = value_of(params_[kFy]);
  const double yd = (pixel.y() - value_of(params_[kCy])) / fy;
  const Eigen::Vector2d unskewed(pixel.x() - fx * value_of(params_[kSkew]) * yd, pixel.y());
  return to_sensor(1, 1).pixel_to_reflected_ray(unskewed);
}

}  // namespace omni3d
