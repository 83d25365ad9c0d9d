// Hostile and absurd input to the sim: trajectories with too many frames, object names that try
// to inject POV-Ray code, non-regular files as textures and meshes, renders that cannot fit on
// the disk. Each is refused before any output exists.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "../io/input_error_of.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"
#include "omni3d/sim/pov_export.h"
#include "omni3d/sim/povray_runner.h"
#include "omni3d/sim/render.h"
#include "omni3d/sim/scene_io.h"
#include "test_scenes.h"

namespace omni3d::sim {
namespace {
namespace fs = std::filesystem;

using omni3d::testing::scratch_dir;

template <typename F>
std::string error_of(F&& f) {
  return omni3d::testing::input_error_of(f);
}

TEST(BadTrajectory, FrameCountAboveTheLimitIsRefusedNotOverflowed) {
  // 1 km at 1e-12 m per frame: 10^15 frames (a float-to-int overflow before: 0 frames, exit 0).
  const std::string message = error_of([] {
    parse_trajectory(ConfigNode::parse(
        "kind: line\nspeed: 1.0e-6\nframe_rate: 1.0e6\nstart: [0, 0]\nend: [1000, 0]\n", "t.yaml"));
  });
  EXPECT_EQ(message,
            "t.yaml:1: 1000000000000001 frames (path length / (speed / frame_rate)), above "
            "the limit of 100000");
  // At the limit: accepted, and exactly that many frames.
  const TrajectorySpec ok = parse_trajectory(ConfigNode::parse(
      "kind: line\nspeed: 1\nframe_rate: 1\nstart: [0, 0]\nend: [99999, 0]\n", "t.yaml"));
  EXPECT_EQ(sample_trajectory(ok).size(), static_cast<size_t>(limits::kMaxFrames));
}

TEST(BadTrajectory, SampleTrajectoryNeverReturnsZeroFrames) {
  TrajectorySpec spec;
  spec.kind = TrajectorySpec::Kind::kPoses;  // no poses: built in code, not from a file
  EXPECT_THROW(sample_trajectory(spec), std::invalid_argument);
  spec.kind = TrajectorySpec::Kind::kLine;
  spec.speed = 1e-6;
  spec.frame_rate = 1e6;
  spec.end = Eigen::Vector2d(1000, 0);
  EXPECT_THROW(sample_trajectory(spec), std::invalid_argument);
}

// The scene of issue 16: a name that closes the comment it is written in and opens a file.
const char* kInjectingScene =
    "objects:\n"
    "  - name: \"b'\\n#fopen F \\\"pwned.txt\\\" write #write (F, \\\"x\\\") #fclose F\\n//\"\n"
    "    type: board\n    inner_cols: 9\n    inner_rows: 6\n    square: 0.04\n";

TEST(PovInjection, SceneNamesAreRestrictedAtLoad) {
  EXPECT_EQ(error_of([] { parse_scene(ConfigNode::parse(kInjectingScene, "evil.yaml"), "."); }),
            "evil.yaml:2: objects[0].name: a name is 1 to 64 of A-Z a-z 0-9 _ - (it reaches file "
            "names and the POV-Ray export)");
  EXPECT_NE(error_of([] {
              parse_scene(ConfigNode::parse(
                              "objects:\n  - {name: a b, type: box, size: [1, 1, 1]}\n", "s.yaml"),
                          ".");
            }),
            "");
}

TEST(PovInjection, TheExporterWritesNoCallerStringRaw) {
  // A scene built in code (not through the loader) with the injecting name, and a hostile title.
  Scene scene;
  scene.name = "scene\n#fopen";
  SceneObject object;
  object.name = "b'\n#fopen F \"pwned.txt\" write\n//";
  object.shape = BoxObject{};
  scene.objects.push_back(object);
  DesignSensor sensor{"low\n#write", testing::small_sensor(32), Rigid3d()};
  const PovExporter exporter(scene, PovExportOptions{});
  const std::string pov = exporter.sensor_scene(sensor, Rigid3d(), "t\n#fclose");
  size_t directives = 0;
  for (size_t at = pov.find('#'); at != std::string::npos; at = pov.find('#', at + 1)) {
    EXPECT_TRUE(pov.compare(at, 9, "#version ") == 0 || pov.compare(at, 9, "#declare ") == 0)
        << pov.substr(at, 40);
    ++directives;
  }
  EXPECT_EQ(directives, 2u);
  // The name survives only as letters, digits and '_' inside one-line comments.
  std::istringstream lines(pov);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("pwned") != std::string::npos) {
      EXPECT_EQ(line.rfind("// ", 0), 0u) << line;
      EXPECT_EQ(line.find_first_of("\"#\\"), std::string::npos) << line;
    }
  }
}

TEST(PovInjection, TheRunnerRefusesAFileWithOtherDirectivesAndPovrayWritesNothing) {
  const fs::path dir = scratch_dir("pov");
  write_file_atomic(dir / "a.pov",
                    "#version 3.7;\n// fine\n#fopen F \"pwned.txt\" write\n#write (F, \"x\")\n"
                    "#fclose F\ncamera { location <0, 0, -5> look_at <0, 0, 0> }\n");
  EXPECT_EQ(error_of([&] { render_with_povray(dir / "a.pov", 4, 4, PovrayOptions{}); }),
            (dir / "a.pov").string() +
                ":3: a POV-Ray directive other than #version and #declare: not an omni3d "
                "export, not run");
  EXPECT_FALSE(fs::exists(dir / "pwned.txt"));
  fs::remove_all(dir);
}

TEST(NonRegularFiles, TextureAndMeshFromDevZeroFifoOrFolderAreRefused) {
  const fs::path dir = scratch_dir("special");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  fs::create_directories(dir / "folder");
  for (const std::string file : {"/dev/zero", "fifo", "folder"}) {
    const std::string texture =
        "objects:\n  - name: wall\n    type: quad\n    size: [4, 2]\n"
        "    material: {texture: {type: image, file: " +
        file + ", width: 4, height: 2}}\n";
    write_file_atomic(dir / "texture.yaml", texture);
    EXPECT_NE(error_of([&] { load_scene(dir / "texture.yaml"); }).find("texture.yaml:5: "),
              std::string::npos)
        << file;
    EXPECT_NE(error_of([&] { load_scene(dir / "texture.yaml"); }).find(file), std::string::npos);
    write_file_atomic(dir / "mesh.yaml",
                      "objects:\n  - {name: m, type: mesh, file: " + file + "}\n");
    const std::string mesh = error_of([&] { load_scene(dir / "mesh.yaml"); });
    EXPECT_TRUE(mesh.find("not a regular file") != std::string::npos ||
                mesh.find("is a folder, not a file") != std::string::npos)
        << mesh;
  }
  fs::remove_all(dir);
}

TEST(RenderLimits, ARenderThatCannotFitOnTheDiskIsRefusedBeforeStaging) {
  const fs::path dir = scratch_dir("disk");
  Scene scene;
  SceneObject object;
  object.name = "box";
  object.shape = BoxObject{};
  scene.objects.push_back(object);
  SensorDesign design;
  design.sensors.push_back({"low", testing::small_sensor(8192), Rigid3d()});
  TrajectorySpec trajectory;
  trajectory.poses.assign(limits::kMaxFrames, Rigid3d());  // 10^5 float frames: ~3e13 bytes
  RenderOptions options;
  options.bits = ImageBits::kFloat;
  options.write_range = true;
  const std::string message =
      error_of([&] { render_sequence(scene, design, trajectory, options, dir / "out"); });
  EXPECT_NE(message.find((dir / "out").string() + ": needs up to "), std::string::npos) << message;
  EXPECT_NE(message.find("are free on its disk"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_empty(dir));  // no staging folder
  fs::remove_all(dir);
}

TEST(RenderLimits, ThreadsAndSamplesAboveTheLimitAreRefused) {
  RenderOptions options;
  options.threads = 40000;
  EXPECT_NE(options.invalid_reason().find("threads must be in [0, 256]"), std::string::npos);
  options.threads = 0;
  options.samples_per_axis = limits::kMaxSamplesPerAxis + 1;
  EXPECT_NE(options.invalid_reason().find("samples_per_axis must be in [1, 64]"),
            std::string::npos);
}

TEST(RenderLimits, ABlurAboveTheLimitIsRefused) {
  // Issue 22: --blur 1e30 was a raw OpenCV assertion, --blur 1e5 took 93 s.
  RenderOptions options;
  options.noise.blur_sigma_px = limits::kMaxBlurSigmaPx;
  EXPECT_EQ(options.invalid_reason(), "");
  for (const double sigma : {50.5, 1e5, 1e30}) {
    options.noise.blur_sigma_px = sigma;
    EXPECT_EQ(options.invalid_reason(), "blur_sigma_px must be at most 50 px") << sigma;
  }
}

// Issue 22 item 4: a trajectory pose at 1e20 m aborted inside Embree. Every coordinate and size
// that a scene, rig or trajectory file gives is within limits::kMaxCoordinateMetres (100 km),
// else an InputError at its line and key; the limit itself is accepted.
TEST(Coordinates, BeyondTheLimitAreRefusedAtTheirLineAndKey) {
  const std::string over = " m is above the limit of 100000 m of a coordinate or size";
  const auto trajectory = [](const std::string& yaml) {
    return error_of([&] { parse_trajectory(ConfigNode::parse(yaml, "t.yaml")); });
  };
  EXPECT_EQ(trajectory("kind: poses\nposes:\n  - {translation: [1.0e20, 0, 0]}\n"),
            "t.yaml:3: poses[0].translation: 1e+20" + over);
  EXPECT_EQ(trajectory("kind: line\nstart: [0, 0]\nend: [0, -200000]\n"),
            "t.yaml:3: end: -200000" + over);
  EXPECT_EQ(trajectory("kind: loop\ncentre: [0, 0]\nradii: [1, 1.0e300]\n"),
            "t.yaml:3: radii: 1e+300" + over);
  EXPECT_EQ(trajectory("kind: spline\nwaypoints: [[0, 0], [1.0e6, 0]]\n"),
            "t.yaml:2: waypoints[1]: 1e+06" + over);
  EXPECT_EQ(trajectory("kind: poses\nposes:\n  - {translation: [1.0e5, -1.0e5, 0]}\n"), "");
  const auto scene = [](const std::string& yaml) {
    return error_of([&] { parse_scene(ConfigNode::parse(yaml, "s.yaml"), "."); });
  };
  EXPECT_EQ(scene("objects:\n  - {name: q, type: quad, size: [1, 2.0e5]}\n"),
            "s.yaml:2: objects[0].size: 200000" + over);
  EXPECT_EQ(scene("objects:\n  - {name: b, type: box, size: [1, 1, 1],\n"
                  "     pose: {look_from: [0, 0, 1.0e20], look_at: [0, 0, 0]}}\n"),
            "s.yaml:3: objects[0].pose.look_from: 1e+20" + over);
  EXPECT_EQ(error_of([] {
              parse_design(
                  ConfigNode::parse("sensor:\n  mirror: {a: 0.03, b: 0.02, rim_radius: 0.03}\n"
                                    "  camera: {focal_px: 100, width: 64, height: 64}\n"
                                    "high_from_low: {translation: [0, 0, 1.0e20]}\n",
                                    "r.yaml"));
            }),
            "r.yaml:4: high_from_low.translation: 1e+20" + over);
}

TEST(Coordinates, AMeshVertexBeyondTheLimitIsRefusedAtItsLine) {
  const fs::path dir = scratch_dir("far_mesh");
  write_file_atomic(dir / "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  write_file_atomic(dir / "scaled.yaml",
                    "objects:\n  - {name: m, type: mesh, file: m.obj, scale: 1.0e6}\n");
  EXPECT_EQ(error_of([&] { load_scene(dir / "scaled.yaml"); }),
            (dir / "m.obj").string() +
                ":2: v: a coordinate of 1e+06 m (scale 1e+06), above the "
                "limit of 100000 m");
  write_file_atomic(dir / "far.obj", "v 0 0 0\nv 1 0 0\nv 0 -2e5 0\nf 1 2 3\n");
  write_file_atomic(dir / "far.yaml", "objects:\n  - {name: m, type: mesh, file: far.obj}\n");
  EXPECT_NE(error_of([&] {
              load_scene(dir / "far.yaml");
            }).find("far.obj:3: v: a coordinate of 200000 m"),
            std::string::npos);
  fs::remove_all(dir);
}

// Issue 22: a scene of 10^6 objects ended in std::bad_alloc after 51 s. The count is checked
// before any object is read (a bad last object is not reached); the limit itself loads.
TEST(SceneLimits, MoreObjectsThanTheLimitAreRefusedBeforeAnyIsRead) {
  std::string objects = "objects:\n";
  for (int i = 0; i < limits::kMaxSceneObjects; ++i) {
    objects += "  - {name: q" + std::to_string(i) + ", type: quad, size: [1, 1]}\n";
  }
  EXPECT_EQ(parse_scene(ConfigNode::parse(objects, "s.yaml"), ".").objects.size(),
            static_cast<size_t>(limits::kMaxSceneObjects));
  objects += "  - {name: last, type: sphere}\n";
  EXPECT_EQ(error_of([&] { parse_scene(ConfigNode::parse(objects, "s.yaml"), "."); }),
            "s.yaml:2: objects (count): 10001 is above the limit of 10000");
}

// Issue 22: the POV-Ray image maps are bounded per metre and together, before any is sampled.
TEST(PovLimits, TexelsPerMetreAndAllTheTexelsTogetherAreBounded) {
  PovExportOptions options;
  options.texels_per_metre = 1e9;
  EXPECT_EQ(options.invalid_reason(), "texels_per_metre must be in (0, 100000]");
  Scene scene;
  scene.name = "boxes";
  SceneObject box;
  box.name = "box";
  box.shape = BoxObject{Eigen::Vector3d(1, 1, 1), Material{ValueNoiseTexture{}, 1.0}};
  scene.objects.push_back(box);
  options.texels_per_metre = 1000;  // six faces of 1000 x 1000 texels
  EXPECT_EQ(PovExporter(scene, options).texture_texels(), 6'000'000);
  EXPECT_EQ(PovExporter(scene, options).texture_bytes(), 12'000'000u);
  for (int i = 1; i < 3; ++i) {
    box.name = "box" + std::to_string(i);
    scene.objects.push_back(box);
  }
  options.texels_per_metre = 4096;  // 18 faces of 4096 x 4096: 302 M texels
  EXPECT_EQ(error_of([&] { PovExporter(scene, options); }),
            "boxes: texels_per_metre: the POV-Ray image maps of its 18 textured faces at 4096 "
            "texels per metre hold 301989888 texels, above the limit of 134217728; give fewer "
            "texels per metre");
}

}  // namespace
}  // namespace omni3d::sim
