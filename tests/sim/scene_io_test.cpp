// Loaders: shipped files load; bad files give errors naming file, line and key.
#include <gtest/gtest.h>

#include <filesystem>

#include <unistd.h>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/sim/scene_io.h"
#include "omni3d/sim/texture.h"

namespace omni3d::sim {
namespace {

Scene parse_scene_text(const std::string& text) {
  return parse_scene(ConfigNode::parse(text, "bad.yaml"), ".");
}

// The message of the InputError thrown by f, or "" when none is thrown.
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kBoard =
    "objects:\n"
    "  - name: b\n"
    "    type: board\n"
    "    inner_cols: 9\n"
    "    inner_rows: 6\n"
    "    square: 0.04\n";

TEST(SceneIo, ParsesABoard) {
  const Scene scene = parse_scene_text(kBoard);
  ASSERT_EQ(scene.objects.size(), 1u);
  const auto& board = std::get<BoardObject>(scene.objects[0].shape);
  EXPECT_EQ(board.pattern.corner_count(), 54);
  EXPECT_DOUBLE_EQ(board.pattern.corner(10).x(), 0.04);
  EXPECT_DOUBLE_EQ(board.pattern.corner(10).y(), 0.04);
}

TEST(SceneIo, UnknownKeyNamesFileLineAndKey) {
  const std::string message =
      error_of([] { parse_scene_text(std::string(kBoard) + "    sqare: 0.05\n"); });
  EXPECT_NE(message.find("bad.yaml:7: objects[0].sqare: unknown key"), std::string::npos)
      << message;
}

TEST(SceneIo, BadValuesAreErrors) {
  EXPECT_NE(error_of([] {
              parse_scene_text("objects:\n  - {name: q, type: quad, size: [1, -2]}\n");
            }).find("bad.yaml:2: objects[0].size: sizes must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse_scene_text("objects:\n  - {name: q, type: sphere}\n");
            }).find("objects[0].type: unknown value 'sphere'"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse_scene_text(
                  "objects:\n  - {name: q, type: quad, size: [1, 1]}\n"
                  "  - {name: q, type: quad, size: [1, 1]}\n");
            }).find("bad.yaml:3: objects[1].name: duplicate object name"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse_scene_text("objects:\n  - {name: m, type: mesh, file: no_such_file.obj}\n");
            }).find("no_such_file.obj"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse_scene_text(
                  "objects:\n  - name: q\n    type: quad\n    size: [1, 1]\n"
                  "    pose: {translation: [0, 0, 1], rotation: {w: 2, x: 0, y: 0, "
                  "z: 0}}\n");
            }).find("objects[0].pose.rotation: quaternion must have unit norm"),
            std::string::npos);
}

TEST(SceneIo, RigErrors) {
  auto rig_error = [](const std::string& text) {
    return error_of([&] { parse_design(ConfigNode::parse(text, "rig.yaml")); });
  };
  const std::string sensor =
      "sensor:\n  mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}\n"
      "  camera: {focal_px: 500, width: 256, height: 256}\n";
  EXPECT_EQ(rig_error(sensor + "baseline: 0.1\n"), "");
  EXPECT_NE(rig_error(sensor + "baseline: -0.1\n").find("rig.yaml:4: baseline: must be in"),
            std::string::npos);
  EXPECT_NE(rig_error(sensor + "basline: 0.1\n").find("rig.yaml:4: basline: unknown key"),
            std::string::npos);
  EXPECT_NE(rig_error("sensor:\n  mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}\n"
                      "  camera: {focal_px: 500, width: 256}\n")
                .find("sensor.camera.height: required key is missing"),
            std::string::npos);
}

TEST(SceneIo, StereoRigFromBaseline) {
  const SensorDesign design = parse_design(
      ConfigNode::parse("sensor:\n  mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}\n"
                        "  camera: {focal_px: 500, width: 256, height: 256}\nbaseline: 0.1\n",
                        "rig.yaml"));
  ASSERT_EQ(design.sensors.size(), 2u);
  const Rigid3d high_from_low = design.high_from_low();
  // Sensor z points down in the rig: the low focus is 10 cm along the high sensor's +z.
  EXPECT_LT((high_from_low.translation - Eigen::Vector3d(0, 0, 0.1)).norm(), 1e-12);
  EXPECT_LT(high_from_low.rotation.angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
}

TEST(SceneIo, ShippedFilesLoad) {
  const std::filesystem::path root(OMNI3D_SOURCE_DIR);
  int scenes = 0, designs = 0, trajectories = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root / "scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().string();
    SCOPED_TRACE(name);
    if (name.find("/trajectories/") != std::string::npos) {
      EXPECT_NO_THROW(load_trajectory(entry.path()));
      ++trajectories;
    } else {
      EXPECT_NO_THROW(load_scene(entry.path()));
      ++scenes;
    }
  }
  for (const auto& entry : std::filesystem::directory_iterator(root / "designs")) {
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(load_design(entry.path()));
    ++designs;
  }
  EXPECT_GT(scenes, 0);
  EXPECT_GT(designs, 0);
}

}  // namespace
}  // namespace omni3d::sim

namespace omni3d::sim {
namespace {

// An image texture and an OBJ mesh, read from files beside the scene.
TEST(SceneIo, ImageTextureAndObjMesh) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("omni3d_sim_io_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  cv::Mat image(2, 4, CV_32F);
  for (int i = 0; i < 8; ++i) image.at<float>(i / 4, i % 4) = 0.1f * i;
  write_image(dir / "tex.exr", image, ImageBits::kFloat);
  write_file_atomic(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  write_file_atomic(dir / "scene.yaml",
                    "objects:\n"
                    "  - name: wall\n    type: quad\n    size: [4, 2]\n"
                    "    material: {texture: {type: image, file: tex.exr, width: 4, height: 2}}\n"
                    "  - name: mesh\n    type: mesh\n    file: tri.obj\n    scale: 2\n");
  const Scene scene = load_scene(dir / "scene.yaml");
  const auto& quad = std::get<QuadObject>(scene.objects[0].shape);
  const TextureSampler sampler(quad.material.texture);
  // Texel (col 2, row 1) covers s in [2, 3], t in [1, 2]; its centre reads back exactly.
  EXPECT_NEAR(sampler.reflectance(2.5, 1.5), 0.6, 1e-6);
  const auto& mesh = std::get<MeshObject>(scene.objects[1].shape);
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 2u);  // the quad face fanned
  EXPECT_FLOAT_EQ(mesh.vertices[2].x(), 2.0f);
  write_file_atomic(dir / "bad.obj", "v 0 0 0\nf 1 2 3\n");
  write_file_atomic(dir / "bad_scene.yaml", "objects:\n  - {name: m, type: mesh, file: bad.obj}\n");
  EXPECT_NE(error_of([&] {
              load_scene(dir / "bad_scene.yaml");
            }).find("bad.obj:2: f: vertex index out of range"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace omni3d::sim
