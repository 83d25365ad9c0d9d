// Loaders: shipped files load; bad files give errors naming file, line and key.
#include <gtest/gtest.h>

#include <filesystem>

#include "omni3d/io/error.h"
#include "omni3d/sim/scene_io.h"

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
    return error_of([&] { parse_rig(ConfigNode::parse(text, "rig.yaml")); });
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
  const RigSpec rig = parse_rig(
      ConfigNode::parse("sensor:\n  mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}\n"
                        "  camera: {focal_px: 500, width: 256, height: 256}\nbaseline: 0.1\n",
                        "rig.yaml"));
  ASSERT_EQ(rig.sensors.size(), 2u);
  const Rigid3d high_from_low = rig.high_from_low();
  // Sensor z points down in the rig: the low focus is 10 cm along the high sensor's +z.
  EXPECT_LT((high_from_low.translation - Eigen::Vector3d(0, 0, 0.1)).norm(), 1e-12);
  EXPECT_LT(high_from_low.rotation.angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
}

TEST(SceneIo, ShippedFilesLoad) {
  const std::filesystem::path root(OMNI3D_SOURCE_DIR);
  int scenes = 0, rigs = 0, trajectories = 0;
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
  for (const auto& entry : std::filesystem::directory_iterator(root / "rigs")) {
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(load_rig(entry.path()));
    ++rigs;
  }
  EXPECT_GT(scenes, 0);
  EXPECT_GT(rigs, 0);
}

}  // namespace
}  // namespace omni3d::sim
