// omni3d and POV-Ray render the same scene alike (issue 4 targets, at 256 x 256 with 4 x 4 rays
// per pixel): PSNR >= 30 dB inside the mirror disc, board corners measured in the two images
// within 0.05 px rms. And the export refuses what it cannot express.
#include "omni3d/sim/renderer_agreement.h"

#include <gtest/gtest.h>

#include <iostream>

#include "omni3d/io/error.h"
#include "omni3d/sim/scene_io.h"

namespace omni3d::sim {
namespace {

const std::filesystem::path kData = std::filesystem::path(OMNI3D_SOURCE_DIR) / "tests/sim/data";

std::filesystem::path test_dir(const std::string& name) {
  const auto dir =
      std::filesystem::path(OMNI3D_BINARY_DIR) / "test_output" / "renderer_agreement" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

AgreementReport compare(const std::string& rig_file, const std::string& name,
                        PixelSampling sampling = PixelSampling::kGrid) {
  const Scene scene = load_scene(kData / "pov_agreement_scene.yaml");
  const SensorDesign design = load_design(kData / rig_file);
  AgreementOptions options;
  options.samples_per_axis = 4;
  options.threads = 2;
  options.sampling = sampling;
  options.povray.threads = 2;
  // 5 mm texels: a tenth of a pixel's footprint on the walls at this resolution, and quick to
  // write and for POV-Ray to read.
  options.pov_export.texels_per_metre = 200.0;
  const AgreementReport report = compare_renderers(scene, design, design.sensors[0],
                                                   TrajectoryFrame{}, test_dir(name), options);
  std::cout << report.brief() << "\n";
  return report;
}

void expect_targets(const AgreementReport& report) {
  EXPECT_GT(report.disc_pixels, 30000);
  EXPECT_GE(report.psnr_db, 30.0);
  EXPECT_GE(report.corners, 60);  // 70 inner corners on the two boards
  EXPECT_EQ(report.corners_dropped, 0);
  EXPECT_LE(report.corner_rms_px, 0.05);
}

TEST(RendererAgreement, MeetsTargetsAtSecondFocus) {
  expect_targets(compare("pov_agreement_rig.yaml", "nominal"));
}

TEST(RendererAgreement, MeetsTargetsWithDisplacedTiltedCamera) {
  expect_targets(compare("pov_agreement_rig_displaced.yaml", "displaced"));
}

TEST(RendererAgreement, MissingPovrayIsAClearError) {
  const Scene scene = load_scene(kData / "pov_agreement_scene.yaml");
  const SensorDesign design = load_design(kData / "pov_agreement_rig.yaml");
  AgreementOptions options;
  options.povray.executable = "/nonexistent/povray";
  options.pov_export.texels_per_metre = 50.0;
  try {
    compare_renderers(scene, design, design.sensors[0], TrajectoryFrame{}, test_dir("missing"),
                      options);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("POV-Ray not found"), std::string::npos) << e.what();
  }
}

TEST(PovExport, RefusesLensDistortion) {
  const Scene scene = load_scene(kData / "pov_agreement_scene.yaml");
  SensorDesign design = load_design(kData / "pov_agreement_rig.yaml");
  design.sensors[0].spec.camera.k1 = -0.1;
  const PovExporter exporter(scene, PovExportOptions{});
  EXPECT_THROW(exporter.sensor_scene(design.sensors[0], Rigid3d(), "k1"), InputError);
}

TEST(PovExport, RefusesTexturedMeshes) {
  Scene scene;
  scene.name = "mesh_scene";
  MeshObject mesh;
  mesh.vertices = {Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(1, 1, 0), Eigen::Vector3f(1, 0, 1)};
  mesh.triangles = {Eigen::Matrix<unsigned, 3, 1>(0, 1, 2)};
  mesh.material.texture = ValueNoiseTexture{};
  scene.objects.push_back(SceneObject{"statue", Rigid3d(), mesh});
  try {
    PovExporter exporter(scene, PovExportOptions{});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("statue"), std::string::npos) << e.what();
  }
  // With a constant texture the mesh is exported.
  std::get<MeshObject>(scene.objects[0].shape).material.texture = ConstantTexture{0.5};
  const PovExporter exporter(scene, PovExportOptions{});
  const SensorDesign design = load_design(kData / "pov_agreement_rig.yaml");
  EXPECT_NE(exporter.sensor_scene(design.sensors[0], Rigid3d(), "mesh").find("triangle {"),
            std::string::npos);
}

}  // namespace
}  // namespace omni3d::sim
