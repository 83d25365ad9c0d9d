#include "omni3d/sim/pov_geometry.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace omni3d::sim {

PovCamera pov_camera(const PinholeCamera& camera, const Rigid3d& world_from_camera) {
  const Eigen::Matrix3d r = world_from_camera.rotation.toRotationMatrix();
  const Eigen::Vector3d x_c = r.col(0), y_c = r.col(1), z_c = r.col(2);
  const double w = camera.width, h = camera.height;
  PovCamera pov;
  pov.location = world_from_camera.translation;
  pov.right = (w / camera.fx) * x_c;
  pov.up = -(h / camera.fy) * y_c;
  // Shifts the image centre (POV-Ray's screen centre, our pixel (W/2 - 0.5, H/2 - 0.5)) onto the
  // principal point.
  pov.direction = z_c + ((0.5 * w - 0.5 - camera.cx) / camera.fx) * x_c +
                  ((0.5 * h - 0.5 - camera.cy) / camera.fy) * y_c;
  return pov;
}

std::string PovWriter::number(double value) const {
  if (value == 0.0) return "0";  // also turns -0 into 0
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string PovWriter::length(double metres) const { return number(metres * units_); }

std::string PovWriter::point(const Eigen::Vector3d& metres) const {
  return vector(metres * units_);
}

std::string PovWriter::vector(const Eigen::Vector3d& v) const {
  std::string text("<");  // appended piecewise: GCC 12 warns (-Wrestrict) on "<" + string
  text.append(number(v.x())).append(", ").append(number(v.y())).append(", ");
  return text.append(number(v.z())).append(">");
}

std::string PovWriter::transform(const Rigid3d& world_from_object) const {
  const Eigen::Matrix3d r = world_from_object.rotation.toRotationMatrix();
  std::string text = "matrix <";
  for (int axis = 0; axis < 3; ++axis) {
    for (int row = 0; row < 3; ++row) text += number(r(row, axis)) + ", ";
  }
  return finish_matrix(text, world_from_object.translation);
}

std::string PovWriter::affine(const Eigen::Matrix3d& linear,
                              const Eigen::Vector3d& translation) const {
  std::string text = "matrix <";
  for (int axis = 0; axis < 3; ++axis) {
    for (int row = 0; row < 3; ++row) text += number(linear(row, axis) * units_) + ", ";
  }
  return finish_matrix(text, translation);
}

std::string PovWriter::finish_matrix(std::string text, const Eigen::Vector3d& translation) const {
  const Eigen::Vector3d t = translation * units_;
  text.append(number(t.x())).append(", ").append(number(t.y())).append(", ");
  return text.append(number(t.z())).append(">");
}

std::string PovWriter::camera(const PovCamera& camera) const {
  // Lengths of right/up/direction only matter in ratio; they stay unitless.
  std::ostringstream out;
  out << "camera {\n"
      << "  perspective\n"
      << "  location " << point(camera.location) << "\n"
      << "  direction " << vector(camera.direction) << "\n"
      << "  right " << vector(camera.right) << "\n"
      << "  up " << vector(camera.up) << "\n"
      << "}\n";
  return out.str();
}

std::string PovWriter::mirror(const HyperbolicMirror& mirror,
                              const Rigid3d& world_from_sensor) const {
  const double a = mirror.a * units_, b = mirror.b * units_, e = mirror.e() * units_;
  const double rim = mirror.rim_radius * units_;
  const double z_rim = mirror.surface_z(mirror.rim_radius) * units_;
  // (z - e)^2 / a^2 - (x^2 + y^2) / b^2 - 1 = 0, times b^2 so that the terms are O(1):
  //   -x^2 - y^2 + k z^2 - 2 e k z + k e^2 - b^2 = 0,  k = b^2 / a^2.
  const double k = (b * b) / (a * a);
  std::string clip("cylinder { ");
  clip.append(vector(Eigen::Vector3d(0, 0, z_rim - 0.01 * rim))).append(", ");
  clip.append(vector(Eigen::Vector3d(0, 0, e))).append(", ").append(number(rim)).append(" }");
  std::ostringstream out;
  out << "// Mirror: a = " << number(a) << ", b = " << number(b) << ", rim radius " << number(rim)
      << " (POV-Ray units), F at the sensor origin.\n"
      << "quadric {\n"
      << "  <-1, -1, " << number(k) << ">, <0, 0, 0>, <0, 0, " << number(-2.0 * e * k) << ">, "
      << number(k * e * e - b * b) << "\n"
      << "  clipped_by { " << clip << " }\n"
      << "  bounded_by { " << clip << " }\n"
      << "  texture { pigment { rgb 0 } finish { ambient 0 emission 0 diffuse 0 specular 0 phong 0 "
         "reflection { 1 } } }\n"
      << "  no_shadow\n"
      << "  " << transform(world_from_sensor) << "\n"
      << "}\n";
  return out.str();
}

std::string PovWriter::blocker(const HyperbolicMirror& mirror,
                               const Rigid3d& world_from_sensor) const {
  const double rim = mirror.rim_radius * units_;
  const double z_rim = mirror.surface_z(mirror.rim_radius) * units_;
  std::ostringstream out;
  out << "// Blocker: camera rays that miss the mirror see black.\n"
      << "disc {\n"
      << "  <0, 0, " << number(z_rim) << ">, <0, 0, 1>, " << number(1.0e4 * rim) << ", "
      << number(rim) << "\n"
      << "  texture { pigment { rgb 0 } finish { ambient 0 emission 0 diffuse 0 specular 0 phong 0 "
         "} }\n"
      << "  no_reflection no_shadow\n"
      << "  " << transform(world_from_sensor) << "\n"
      << "}\n";
  return out.str();
}

std::string PovWriter::camera_body(const Eigen::Vector3d& centre_in_sensor, double radius,
                                   double radiance, const Rigid3d& world_from_sensor) const {
  std::ostringstream out;
  out << "// Camera body: seen in the mirror only.\n"
      << "disc {\n"
      << "  " << point(centre_in_sensor) << ", <0, 0, 1>, " << length(radius) << "\n"
      << "  texture { pigment { rgb 1 } finish { ambient 0 emission " << number(radiance)
      << " diffuse 0 specular 0 phong 0 } }\n"
      << "  no_image no_shadow\n"
      << "  " << transform(world_from_sensor) << "\n"
      << "}\n";
  return out.str();
}

}  // namespace omni3d::sim
