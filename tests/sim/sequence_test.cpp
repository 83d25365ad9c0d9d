// A rendered sequence folder: files, truth, TUM, and the same bytes on one and two threads; the
// render cache (render_cache.h): views traced once, the same bytes with and without it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/sequence.h"
#include "omni3d/sim/render.h"
#include "omni3d/sim/render_cache.h"
#include "test_scenes.h"

namespace omni3d::sim {
namespace {

namespace fs = std::filesystem;
using testing::facing_board;
using testing::small_sensor;

fs::path temp_dir(const std::string& name) {
  return fs::temp_directory_path() / ("omni3d_sim_test_" + std::to_string(::getpid()) + "_" + name);
}

// Every file under `a` has the same bytes under `b`; returns how many were compared.
int expect_same_files(const fs::path& a, const fs::path& b) {
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a)) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), a);
    EXPECT_TRUE(read_text_file(entry.path()) == read_text_file(b / relative)) << relative;
    ++compared;
  }
  return compared;
}

struct Fixture {
  Scene scene;
  SensorDesign design;
  TrajectorySpec trajectory;
  RenderOptions options;
};

Fixture small_sequence() {
  Fixture f;
  CheckerboardPattern pattern;
  pattern.inner_cols = 5;
  pattern.inner_rows = 4;
  pattern.square = 0.05;
  f.scene.name = "seq";
  f.scene.objects.push_back(facing_board("board", pattern, 0.5, 0.3, -0.2));
  f.design.name = "stereo";
  f.design.sensors.push_back({"low", small_sensor(64), stacked_rig_from_sensor(0.0)});
  f.design.sensors.push_back({"high", small_sensor(64), stacked_rig_from_sensor(0.1)});
  f.trajectory.name = "line";
  f.trajectory.kind = TrajectorySpec::Kind::kLine;
  f.trajectory.start = Eigen::Vector2d(0, 0);
  f.trajectory.end = Eigen::Vector2d(0.2, 0);
  f.trajectory.speed = 0.1;
  f.trajectory.frame_rate = 1.0;
  f.options.samples_per_axis = 2;
  f.options.tile_size = 16;
  f.options.noise.read_sigma = 0.01;
  f.options.noise.shot_scale = 0.001;
  f.options.progress = false;
  return f;
}

TEST(Sequence, WritesFramesTruthAndTrajectory) {
  Fixture f = small_sequence();
  const fs::path out = temp_dir("files");
  const SequenceTruth truth = render_sequence(f.scene, f.design, f.trajectory, f.options, out);
  ASSERT_EQ(truth.frames.size(), 3u);
  for (const char* file : {"cam0/data/0.png", "cam1/data/2000000000.png", "cam0/data.csv",
                           "truth.json", "trajectory_truth.tum", "odometry.tum", "mask_low.png"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  const nlohmann::json json = nlohmann::json::parse(read_text_file(out / "truth.json"));
  EXPECT_EQ(json["format"], "omni3d.truth/1");
  EXPECT_EQ(json["frames"].size(), 3u);
  EXPECT_EQ(json["boards"][0]["corners_in_world"].size(), 20u);
  EXPECT_EQ(json["frames"][2]["sensors"][1]["image"], "cam1/data/2000000000.png");
  EXPECT_NEAR(json["high_from_low"]["translation"][2].get<double>(), 0.1, 1e-12);
  // The one sequence reader pairs the frames by time, at truth.json's images.
  const Sequence seq = read_sequence(out);
  ASSERT_EQ(seq.frames.size(), 3u);
  EXPECT_EQ(seq.frames[2].t_ns, 2'000'000'000);
  EXPECT_EQ(seq.frames[2].high,
            seq.dir / json["frames"][2]["sensors"][1]["image"].get<std::string>());
  EXPECT_EQ(seq.truth_file, seq.dir / "truth.json");
  std::istringstream tum(read_text_file(out / "trajectory_truth.tum"));
  double t, x, y, z, qx, qy, qz, qw;
  int lines = 0;
  while (tum >> t >> x >> y >> z >> qx >> qy >> qz >> qw) ++lines;
  EXPECT_EQ(lines, 3);
  EXPECT_NEAR(x, 0.2, 1e-9);
  fs::remove_all(out);
}

TEST(Sequence, SameBytesOnOneAndTwoThreads) {
  Fixture f = small_sequence();
  const fs::path a = temp_dir("t1"), b = temp_dir("t2");
  f.options.write_range = true;
  f.options.threads = 1;
  render_sequence(f.scene, f.design, f.trajectory, f.options, a);
  f.options.threads = 2;
  render_sequence(f.scene, f.design, f.trajectory, f.options, b);
  EXPECT_GE(expect_same_files(a, b), 10);
  fs::remove_all(a);
  fs::remove_all(b);
}

// Issue 23: an exposure change between frames (consecutive frames' gains differ by 1 + change),
// and the odometry's noise and body_from_low stated in odometry.tum's header.
TEST(Sequence, FrameGainChangeAndTheOdometrysHeader) {
  Fixture f = small_sequence();
  f.options.noise = {};
  f.options.degradation.gain = 0.5;  // nothing clamped at 1
  f.options.degradation.frame_gain_change = 0.5;
  f.trajectory.odometry.distance_sigma_per_m = 0.03;
  EXPECT_NEAR(f.options.degradation.gain_of_frame(1) / f.options.degradation.gain_of_frame(0), 1.5,
              1e-12);
  EXPECT_NEAR(f.options.degradation.gain_of_frame(2), f.options.degradation.gain_of_frame(0), 0);
  // The ratio of the second frame's mean to the first's, with the gain change and without.
  const auto ratio = [&](double change) {
    f.options.degradation.frame_gain_change = change;
    const fs::path dir = temp_dir("gain" + std::to_string(change));
    render_sequence(f.scene, f.design, f.trajectory, f.options, dir);
    const Sequence seq = read_sequence(dir);
    const double r =
        cv::mean(read_image(seq.frames[1].low))[0] / cv::mean(read_image(seq.frames[0].low))[0];
    fs::remove_all(dir);
    return r;
  };
  EXPECT_NEAR(ratio(0.5) / ratio(0.0), 1.5, 0.01);
  const fs::path out = temp_dir("gain");
  render_sequence(f.scene, f.design, f.trajectory, f.options, out);
  const std::string odometry = read_text_file(out / "odometry.tum");
  EXPECT_EQ(odometry.rfind("# omni3d odometry:", 0), 0u) << odometry;
  EXPECT_NE(odometry.find("\n# distance_sigma_per_m: 0.03\n"), std::string::npos) << odometry;
  EXPECT_NE(odometry.find("\n# body_from_low: 0 0 0 1 0 0 "), std::string::npos) << odometry;
  fs::remove_all(out);
}

TEST(RenderCache, ViewsAreTracedOnceAndEveryRenderKeepsItsBytes) {
  Fixture f = small_sequence();
  RenderCache cache(std::size_t{1} << 30);
  const RenderCacheUse use{&cache, "scene and rig"};
  const fs::path direct = temp_dir("direct"), cached = temp_dir("cached");
  render_sequence(f.scene, f.design, f.trajectory, f.options, direct);
  render_sequence(f.scene, f.design, f.trajectory, f.options, cached, nullptr, use);
  EXPECT_EQ(cache.hits(), 0u);
  EXPECT_EQ(cache.misses(), 6u);  // 3 frames, 2 sensors
  EXPECT_GE(expect_same_files(direct, cached), 10);
  // Another seed, noise and depth: the traced views are reused, the outputs are those of a
  // render without the cache.
  f.options.seed = 99;
  f.options.noise.read_sigma = 0.03;
  f.options.bits = ImageBits::k8;
  const fs::path direct2 = temp_dir("direct2"), cached2 = temp_dir("cached2");
  render_sequence(f.scene, f.design, f.trajectory, f.options, direct2);
  render_sequence(f.scene, f.design, f.trajectory, f.options, cached2, nullptr, use);
  EXPECT_EQ(cache.hits(), 6u);
  EXPECT_GE(expect_same_files(direct2, cached2), 10);
  EXPECT_FALSE(read_text_file(direct / "cam0/data/0.png") ==
               read_text_file(direct2 / "cam0/data/0.png"));
  // Other samples per pixel or other inputs are traced again.
  const fs::path more = temp_dir("more"), other = temp_dir("other");
  f.options.samples_per_axis = 3;
  render_sequence(f.scene, f.design, f.trajectory, f.options, more, nullptr, use);
  render_sequence(f.scene, f.design, f.trajectory, f.options, other, nullptr,
                  {&cache, "another scene"});
  EXPECT_EQ(cache.hits(), 6u);
  EXPECT_EQ(cache.misses(), 18u);
  for (const fs::path& dir : {direct, cached, direct2, cached2, more, other}) fs::remove_all(dir);
}

TEST(RenderCache, KeepsAtMostItsBytesDroppingTheLeastRecentlyUsed) {
  const Fixture f = small_sequence();
  const Renderer renderer(f.scene);
  const std::size_t image_bytes = 64 * 64 * (4 + 1);  // radiance (float) and mask
  RenderCache cache(2 * image_bytes + 100);
  const DesignSensor& sensor = f.design.sensors[0];
  const Rigid3d a, b(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.01, 0, 0)),
      c(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.02, 0, 0));
  const RenderedImage first = cache.render(renderer, "in", sensor, a, f.options);
  cache.render(renderer, "in", sensor, b, f.options);
  cache.render(renderer, "in", sensor, a, f.options);  // a is now the most recently used
  cache.render(renderer, "in", sensor, c, f.options);  // b goes
  EXPECT_EQ(cache.bytes(), 2 * image_bytes);
  EXPECT_EQ(cache.hits(), 1u);
  const RenderedImage again = cache.render(renderer, "in", sensor, a, f.options);
  EXPECT_EQ(cache.hits(), 2u);
  EXPECT_EQ(cv::norm(again.radiance, first.radiance, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(again.radiance, cv::NORM_INF), 0.0);
  cache.render(renderer, "in", sensor, b, f.options);
  EXPECT_EQ(cache.misses(), 4u);
  // A copy is returned: writing into it leaves the kept image as it was.
  RenderedImage written = cache.render(renderer, "in", sensor, a, f.options);
  written.radiance.setTo(0.0);
  EXPECT_EQ(cv::norm(cache.render(renderer, "in", sensor, a, f.options).radiance, first.radiance,
                     cv::NORM_INF),
            0.0);
}

TEST(RenderCache, TheInputsDigestFollowsTheContentOfEveryFile) {
  const fs::path dir = temp_dir("digest");
  fs::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const fs::path scene = write("scene.yaml", "background: 0.5\n"),
                 copy = write("copy.yaml", "background: 0.5\n"),
                 rig = write("rig.yaml", "sensors: []\n"), mesh = write("m.obj", "v 0 0 0\n");
  Scene with_mesh;
  MeshObject shape;
  shape.file = mesh;
  SceneObject object;
  object.shape = shape;
  with_mesh.objects.push_back(object);
  const std::string digest = render_inputs_digest(scene, with_mesh, rig);
  EXPECT_EQ(render_inputs_digest(copy, with_mesh, rig), digest);  // the contents, not the path
  write("m.obj", "v 0 0 1\n");
  const std::string other_mesh = render_inputs_digest(scene, with_mesh, rig);
  EXPECT_NE(other_mesh, digest);
  write("rig.yaml", "sensors: [] \n");
  EXPECT_NE(render_inputs_digest(scene, with_mesh, rig), other_mesh);
  EXPECT_THROW(render_inputs_digest(dir / "missing.yaml", with_mesh, rig), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace omni3d::sim
