// The wide-angle camera without a mirror (SensorSpec::lens): rendered rays against the lens law's
// projection of the points they hit, its mask, its ground truth, its design file and the POV-Ray
// export's refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "omni3d/io/config.h"
#include "omni3d/io/error.h"
#include "omni3d/sim/pov_export.h"
#include "omni3d/sim/render.h"
#include "omni3d/sim/scene_io.h"
#include "omni3d/sim/trajectory.h"
#include "omni3d/sim/truth.h"
#include "test_scenes.h"

namespace omni3d::sim {
namespace {

// A lens of `size` x `size` pixels whose field's edge (fov_deg) is 0.45 size from the centre.
SensorSpec lens_sensor(LensLaw law, double fov_deg, int size) {
  SensorSpec s;
  s.lens = LensSpec{law, law == LensLaw::kUnified ? 0.9 : 0.0, fov_deg};
  s.camera.width = s.camera.height = size;
  s.camera.cx = 0.5 * (size - 1) + 0.3;
  s.camera.cy = 0.5 * (size - 1) - 0.2;
  if (law == LensLaw::kUnified) {
    s.camera.k1 = -0.1;
    s.camera.k2 = 0.02;
  }
  s.camera.fx = s.camera.fy = 1.0;
  const double edge = WideAngleLens(*s.lens, s.camera).image_circle_radius_px();
  s.camera.fx = 0.45 * size / edge;
  s.camera.fy = 1.01 * s.camera.fx;
  return s;
}

// A closed room (a box seen from inside) around the camera: every ray hits it.
Scene room() {
  Scene scene;
  scene.lighting.ambient = 1.0;
  BoxObject box;
  box.size = Eigen::Vector3d(4.0, 5.0, 3.0);
  box.material.texture = ConstantTexture{0.5};
  SceneObject object;
  object.name = "room";
  object.world_from_object =
      Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.3, -0.2, 0.1));
  object.shape = box;
  scene.objects.push_back(object);
  return scene;
}

// Every pixel centre's rendered 3D point (sensor frame, from the range output) projected by the
// lens law lands back on that pixel centre; pixels outside the field's image circle see nothing.
void expect_rays_match_projection(LensLaw law, double fov_deg, double tolerance_px) {
  const SensorSpec spec = lens_sensor(law, fov_deg, 128);
  const WideAngleLens lens = spec.make_lens();
  const Scene scene = room();
  const Renderer renderer(scene);  // keeps a reference to the scene
  RenderOptions options;
  options.samples_per_axis = 1;
  options.write_range = true;
  const Rigid3d world_from_sensor(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0.5).normalized())),
      Eigen::Vector3d(0.1, 0.2, -0.1));
  const RenderedImage image = renderer.render(spec, world_from_sensor, options);
  double worst = 0.0;
  int seen = 0, mask_errors = 0;
  const double edge = lens.image_circle_radius_px();
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      const double r =
          std::hypot((x - spec.camera.cx) / spec.camera.fx, (y - spec.camera.cy) / spec.camera.fy) *
          spec.camera.fx;
      const bool masked = image.mask.at<unsigned char>(y, x) != 0;
      if (r < edge - 1.0) mask_errors += !masked;
      if (r > edge + 1.0) mask_errors += masked;
      if (!masked) continue;
      const cv::Vec3f p = image.points.at<cv::Vec3f>(y, x);
      Eigen::Vector2d pixel;
      ASSERT_TRUE(lens.project(Eigen::Vector3d(p[0], p[1], p[2]), &pixel)) << x << " " << y;
      worst = std::max(worst, (pixel - Eigen::Vector2d(x, y)).norm());
      ++seen;
    }
  }
  std::cout << "[ figure ] " << lens_law_name(law) << " " << fov_deg << " deg: " << seen
            << " pixels, worst reprojection of the rendered point " << worst << " px\n";
  EXPECT_GT(seen, 0.7 * M_PI * edge * edge);
  EXPECT_EQ(mask_errors, 0);
  EXPECT_LT(worst, tolerance_px);
}

// The points are single-precision floats a few metres away (1e-7 relative): far under 0.01 px.
TEST(WideAngle, UnifiedLensRaysReprojectToTheirPixels) {
  expect_rays_match_projection(LensLaw::kUnified, 200.0, 1e-3);
}

TEST(WideAngle, EquidistantLensRaysReprojectToTheirPixels) {
  expect_rays_match_projection(LensLaw::kEquidistant, 190.0, 1e-3);
}

TEST(WideAngle, EquisolidLensRaysReprojectToTheirPixels) {
  expect_rays_match_projection(LensLaw::kEquisolid, 160.0, 1e-3);
}

// The lens laws themselves: equidistant r = f theta, and project / ray inverse to each other
// over the whole field, beyond 180 degrees too.
TEST(WideAngle, LawsAndTheirInverses) {
  for (LensLaw law : {LensLaw::kUnified, LensLaw::kEquidistant, LensLaw::kEquisolid}) {
    const SensorSpec spec = lens_sensor(law, 200.0, 256);
    ASSERT_EQ(spec.invalid_reason(), "");
    const WideAngleLens lens = spec.make_lens();
    for (double theta_deg : {0.0, 30.0, 89.0, 91.0, 99.9}) {
      const double theta = theta_deg * M_PI / 180.0, phi = 0.7;
      const Eigen::Vector3d ray(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                std::cos(theta));
      Eigen::Vector2d pixel;
      ASSERT_TRUE(lens.project(2.5 * ray, &pixel)) << lens_law_name(law) << " " << theta_deg;
      Eigen::Vector3d back;
      ASSERT_TRUE(lens.ray(pixel, &back));
      EXPECT_LT((back - ray).norm(), 1e-9) << lens_law_name(law) << " " << theta_deg;
      if (law == LensLaw::kEquidistant) {
        EXPECT_NEAR((pixel.x() - spec.camera.cx) / spec.camera.fx, theta * std::cos(phi), 1e-12);
      }
    }
    Eigen::Vector2d pixel;
    EXPECT_FALSE(lens.project(Eigen::Vector3d(std::sin(1.8), 0, std::cos(1.8)), &pixel))
        << "103 degrees from the axis is outside a 200-degree field";
  }
}

// Ground truth of a board seen by a lens: each visible corner's pixel, lifted by the lens law,
// points at the corner; a board behind the camera is outside the field.
TEST(WideAngle, TruthCornersLieOnTheirRays) {
  const SensorSpec spec = lens_sensor(LensLaw::kEquidistant, 190.0, 256);
  SensorDesign design;
  design.name = "lens";
  design.sensors.push_back({"low", spec, rig_from_lens(0.0)});
  Scene scene;
  const CheckerboardPattern pattern{6, 5, 0.05};
  // Rig x forward: one board ahead and to the side (80 degrees off the axis), one behind.
  scene.objects.push_back(testing::facing_board("side", pattern, 0.8, 1.4, 0.1));
  scene.objects.push_back(testing::facing_board("behind", pattern, 0.8, M_PI, 0.0));
  const Renderer renderer(scene);
  TrajectoryFrame frame;
  const FrameTruth truth = frame_truth(renderer, scene, design, frame, 0);
  const WideAngleLens lens = spec.make_lens();
  const Rigid3d sensor_from_world = design.sensors[0].rig_from_sensor.inverse();
  const SequenceTruth header = sequence_truth_header(scene, design);
  EXPECT_FALSE(header.sensors[0].unified_is_exact);
  const BoardSightTruth& side = truth.sensors[0].boards[0];
  EXPECT_EQ(side.visible_count, pattern.corner_count());
  for (size_t k = 0; k < side.corners.size(); ++k) {
    Eigen::Vector3d ray;
    ASSERT_TRUE(lens.ray(side.corners[k].pixel, &ray));
    const Eigen::Vector3d corner = sensor_from_world * header.boards[0].corners_in_world[k];
    EXPECT_LT((ray - corner.normalized()).norm(), 1e-9);
  }
  EXPECT_EQ(truth.sensors[0].boards[1].visible_count, 0);
  EXPECT_FALSE(truth.sensors[0].boards[1].corners[0].in_mirror);
  EXPECT_EQ(to_json(header)["sensors"][0]["lens"]["law"], "equidistant");
}

std::string rig_error(const std::string& text) {
  try {
    parse_design(ConfigNode::parse(text, "rig.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The design file: a lens instead of a mirror; side by side with `baseline`.
TEST(WideAngle, DesignFile) {
  const std::string camera = "  camera: {focal_px: 80, width: 256, height: 256}\n";
  const SensorDesign design = parse_design(ConfigNode::parse(
      "sensor:\n  lens: {law: unified, xi: 1.1, fov_deg: 195}\n" + camera + "baseline: 0.12\n",
      "rig.yaml"));
  ASSERT_EQ(design.sensors.size(), 2u);
  ASSERT_TRUE(design.sensors[0].spec.has_lens());
  EXPECT_EQ(design.sensors[0].spec.lens->xi, 1.1);
  const Rigid3d high_from_low = design.high_from_low();
  EXPECT_LT((high_from_low.translation - Eigen::Vector3d(-0.12, 0, 0)).norm(), 1e-12);
  EXPECT_LT(high_from_low.rotation.angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
  // Rig x forward is the optical axis.
  EXPECT_LT((design.sensors[0].rig_from_sensor.rotation * Eigen::Vector3d::UnitZ() -
             Eigen::Vector3d::UnitX())
                .norm(),
            1e-12);

  EXPECT_NE(rig_error("sensor:\n  lens: {law: equidistant, fov_deg: 250}\n" + camera)
                .find("rig.yaml:2: sensor.lens.fov_deg: must be in"),
            std::string::npos);
  EXPECT_NE(rig_error("sensor:\n  lens: {law: equidistant, xi: 1, fov_deg: 180}\n" + camera)
                .find("sensor.lens.xi: xi belongs to the unified lens law only"),
            std::string::npos);
  EXPECT_NE(
      rig_error("sensor:\n  lens: {law: fisheye, fov_deg: 180}\n" + camera).find("sensor.lens.law"),
      std::string::npos);
  EXPECT_NE(rig_error("sensor:\n  lens: {law: equidistant, fov_deg: 180}\n"
                      "  mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}\n" +
                      camera)
                .find("give mirror or lens, not both"),
            std::string::npos);
  // xi = 0.1 reaches 95.7 degrees from the axis only: a 200-degree field is refused.
  EXPECT_NE(rig_error("sensor:\n  lens: {law: unified, xi: 0.1, fov_deg: 200}\n" + camera)
                .find("beyond the unified model's field"),
            std::string::npos);
}

// POV-Ray's cameras have no such projection: the export refuses, naming the lens.
TEST(WideAngle, PovExportRefusesALens) {
  const Scene scene = room();
  const PovExporter exporter(scene, PovExportOptions{});
  const DesignSensor sensor{"low", lens_sensor(LensLaw::kEquidistant, 180.0, 64), rig_from_lens(0)};
  try {
    exporter.sensor_scene(sensor, Rigid3d(), "t");
    FAIL() << "exported a lens";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lens"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot be exported"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace omni3d::sim
