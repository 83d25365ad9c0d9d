// POV-Ray and our conventions agree: a small bright sphere rendered by POV-Ray lands where our
// pinhole camera (and, through the mirror, CatadioptricSensor::project_exact) puts its centre.
#include "omni3d/sim/pov_geometry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "omni3d/sim/povray_runner.h"

namespace omni3d::sim {
namespace {

std::filesystem::path test_dir(const std::string& name) {
  const auto dir = std::filesystem::path(OMNI3D_BINARY_DIR) / "test_output" / "pov_geometry" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Intensity-weighted centroid of an image rendered at n times the resolution, in the pixel
// coordinates of the nominal image: sub-pixel (i', j') is at ((i' + 0.5) / n - 0.5, ...). (The
// centroid of a box-filtered image would be biased toward pixel centres.)
Eigen::Vector2d centroid(const cv::Mat& image, int n) {
  double sum = 0, su = 0, sv = 0;
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      const double w = image.at<float>(v, u);
      sum += w;
      su += w * u;
      sv += w * v;
    }
  }
  if (!(sum > 0)) return Eigen::Vector2d(-1, -1);
  return (Eigen::Vector2d(su / sum, sv / sum) + Eigen::Vector2d(0.5, 0.5)) / n -
         Eigen::Vector2d(0.5, 0.5);
}

std::string glowing_sphere(const PovWriter& pov, const Eigen::Vector3d& centre, double radius) {
  std::string text("sphere { ");
  text.append(pov.point(centre)).append(", ").append(pov.length(radius));
  return text.append(
      " texture { pigment { rgb 1 } finish { ambient 0 emission 1 diffuse 0 } } }\n");
}

Eigen::Vector2d render_centroid(const std::filesystem::path& dir, const std::string& body,
                                const PinholeCamera& camera) {
  std::ofstream(dir / "scene.pov") << "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
                                   << "background { rgb 0 }\n"
                                   << body;
  // The camera vectors do not depend on the resolution: rendering n times larger samples our
  // pixel grid at the stratified sub-pixel positions.
  const int n = 16;
  PovrayOptions options;
  options.samples_per_axis = 1;
  PovrayResult result =
      render_with_povray(dir / "scene.pov", n * camera.width, n * camera.height, options);
  return centroid(result.radiance, n);
}

PinholeCamera small_camera() {
  PinholeCamera camera;
  camera.fx = 60.0;
  camera.fy = 66.0;
  camera.cx = 27.3;  // off the image centre (23.5, 19.5) on purpose
  camera.cy = 17.8;
  camera.width = 48;
  camera.height = 40;
  return camera;
}

TEST(PovGeometry, PinholeCameraPutsAPointWhereWeProjectIt) {
  const PinholeCamera camera = small_camera();
  const Rigid3d world_from_camera(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, -1.0, 0.5).normalized())),
      Eigen::Vector3d(0.2, -0.1, 0.3));
  const PovWriter pov(1000.0);
  const Eigen::Vector3d point_in_camera(0.21, -0.13, 1.5);
  const double radius = 1.2 * point_in_camera.z() / camera.fx;  // about 1.2 px
  const std::string body = pov.camera(pov_camera(camera, world_from_camera)) +
                           glowing_sphere(pov, world_from_camera * point_in_camera, radius);
  const Eigen::Vector2d measured = render_centroid(test_dir("pinhole"), body, camera);
  Eigen::Vector2d expected;
  ASSERT_TRUE(camera.project(point_in_camera, &expected));
  std::cout << "pinhole: POV-Ray centroid - our projection = " << (measured - expected).norm()
            << " px\n";
  EXPECT_LT((measured - expected).norm(), 0.01)
      << measured.transpose() << " vs " << expected.transpose();
}

void expect_mirror_image_where_projected(const std::string& name,
                                         const Rigid3d& sensor_from_camera) {
  const HyperbolicMirror mirror{0.0281, 0.0234, 0.03};
  PinholeCamera camera = small_camera();
  camera.fx = camera.fy = 40.0;
  camera.width = camera.height = 48;
  camera.cx = camera.cy = 23.5;
  const CatadioptricSensor sensor(mirror, camera, sensor_from_camera);
  const Rigid3d world_from_sensor(
      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())),
      Eigen::Vector3d(1.0, 2.0, 0.5));
  const PovWriter pov(1000.0);
  const Eigen::Vector3d point_in_sensor(0.9, -0.6, 0.35);
  const std::string body = pov.camera(pov_camera(camera, world_from_sensor * sensor_from_camera)) +
                           pov.mirror(mirror, world_from_sensor) +
                           pov.blocker(mirror, world_from_sensor) +
                           glowing_sphere(pov, world_from_sensor * point_in_sensor, 0.04);
  const Eigen::Vector2d measured = render_centroid(test_dir(name), body, camera);
  Eigen::Vector2d expected;
  ASSERT_TRUE(sensor.project_exact(point_in_sensor, &expected));
  std::cout << name << ": POV-Ray centroid - project_exact = " << (measured - expected).norm()
            << " px\n";
  EXPECT_LT((measured - expected).norm(), 0.02)
      << measured.transpose() << " vs " << expected.transpose();
}

TEST(PovGeometry, MirrorImageOfAPointMatchesTheExactProjectionAtSecondFocus) {
  const HyperbolicMirror mirror{0.0281, 0.0234, 0.03};
  expect_mirror_image_where_projected("mirror_nominal",
                                      CatadioptricSensor::nominal_placement(mirror));
}

TEST(PovGeometry, MirrorImageOfAPointMatchesTheExactProjectionWithDisplacedCamera) {
  const HyperbolicMirror mirror{0.0281, 0.0234, 0.03};
  Rigid3d placement = CatadioptricSensor::nominal_placement(mirror);
  placement.translation += Eigen::Vector3d(0.002, -0.001, 0.004);
  placement.rotation = placement.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(
                                                0.03, Eigen::Vector3d(1, 1, 0).normalized()));
  expect_mirror_image_where_projected("mirror_displaced", placement);
}

}  // namespace
}  // namespace omni3d::sim
