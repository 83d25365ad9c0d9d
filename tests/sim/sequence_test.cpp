// A rendered sequence folder: files, truth, TUM, and the same bytes on one and two threads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/sequence.h"
#include "omni3d/sim/render.h"
#include "test_scenes.h"

namespace omni3d::sim {
namespace {

namespace fs = std::filesystem;
using testing::facing_board;
using testing::small_sensor;

fs::path temp_dir(const std::string& name) {
  return fs::temp_directory_path() / ("omni3d_sim_test_" + std::to_string(::getpid()) + "_" + name);
}

struct Fixture {
  Scene scene;
  RigSpec rig;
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
  f.rig.name = "stereo";
  f.rig.sensors.push_back({"low", small_sensor(64), stacked_rig_from_sensor(0.0)});
  f.rig.sensors.push_back({"high", small_sensor(64), stacked_rig_from_sensor(0.1)});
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
  const SequenceTruth truth = render_sequence(f.scene, f.rig, f.trajectory, f.options, out);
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
  render_sequence(f.scene, f.rig, f.trajectory, f.options, a);
  f.options.threads = 2;
  render_sequence(f.scene, f.rig, f.trajectory, f.options, b);
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a)) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), a);
    EXPECT_TRUE(read_text_file(entry.path()) == read_text_file(b / relative)) << relative;
    ++compared;
  }
  EXPECT_GE(compared, 10);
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
    render_sequence(f.scene, f.rig, f.trajectory, f.options, dir);
    const Sequence seq = read_sequence(dir);
    const double r =
        cv::mean(read_image(seq.frames[1].low))[0] / cv::mean(read_image(seq.frames[0].low))[0];
    fs::remove_all(dir);
    return r;
  };
  EXPECT_NEAR(ratio(0.5) / ratio(0.0), 1.5, 0.01);
  const fs::path out = temp_dir("gain");
  render_sequence(f.scene, f.rig, f.trajectory, f.options, out);
  const std::string odometry = read_text_file(out / "odometry.tum");
  EXPECT_EQ(odometry.rfind("# omni3d odometry:", 0), 0u) << odometry;
  EXPECT_NE(odometry.find("\n# distance_sigma_per_m: 0.03\n"), std::string::npos) << odometry;
  EXPECT_NE(odometry.find("\n# body_from_low: 0 0 0 1 0 0 "), std::string::npos) << odometry;
  fs::remove_all(out);
}

}  // namespace
}  // namespace omni3d::sim
