#pragma once
// A rigid motion b_from_a: x_in_b = rotation * x_in_a + translation (paper eq 1, vector V1 with a
// unit quaternion). Names say the frames so that composition can be checked by reading:
//
//   Rigid3d world_from_rig = ...;  Rigid3d rig_from_sensor = ...;
//   Rigid3d world_from_sensor = world_from_rig * rig_from_sensor;
//   Eigen::Vector3d point_in_world = world_from_sensor * point_in_sensor;
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace omni3d {

template <typename Scalar>
struct Rigid3 {
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  using Quat = Eigen::Quaternion<Scalar>;

  Quat rotation = Quat::Identity();
  Vec3 translation = Vec3::Zero();

  Rigid3() = default;
  Rigid3(const Quat& q, const Vec3& t) : rotation(q.normalized()), translation(t) {}
  Rigid3(const Eigen::Matrix<Scalar, 3, 3>& r, const Vec3& t) : rotation(Quat(r)), translation(t) {
    rotation.normalize();
  }

  static Rigid3 Identity() { return Rigid3(); }

  Vec3 operator*(const Vec3& point_in_a) const { return rotation * point_in_a + translation; }
  // (c_from_b * b_from_a) = c_from_a
  Rigid3 operator*(const Rigid3& b_from_a) const {
    return Rigid3(rotation * b_from_a.rotation, rotation * b_from_a.translation + translation);
  }
  Rigid3 inverse() const {
    Quat inv = rotation.conjugate();
    return Rigid3(inv, -(inv * translation));
  }
  Eigen::Matrix<Scalar, 3, 4> matrix3x4() const {
    Eigen::Matrix<Scalar, 3, 4> m;
    m.template leftCols<3>() = rotation.toRotationMatrix();
    m.col(3) = translation;
    return m;
  }
  template <typename S2>
  Rigid3<S2> cast() const {
    return Rigid3<S2>(rotation.template cast<S2>(), translation.template cast<S2>());
  }
};

using Rigid3d = Rigid3<double>;

// Angle of the rotation between two poses, in radians.
inline double rotation_angle_between(const Rigid3d& a, const Rigid3d& b) {
  return a.rotation.angularDistance(b.rotation);
}

}  // namespace omni3d
