// Replay at the recorded rate (--realtime) and the live modes, through the real command line.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "capture_cli.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/sequence.h"

namespace omni3d {
namespace {

nlohmann::json summary_of(const fs::path& slam_out) {
  return nlohmann::json::parse(read_text_file(slam_out / "summary.json"));
}

// A tracker that keeps up with the recorded rate (frames 1 s apart) sees every frame: the same
// trajectory, byte for byte, as the replay as fast as possible; and the replay took the recorded
// time at least.
TEST(Replay, RealtimeGivesTheSameTrajectoryWhenNothingIsLate) {
  if (!fs::exists(stereo_fixture() / "RIG_fixture.yaml")) GTEST_SKIP() << "no cli_stereo fixture";
  const std::string name = out_dir();
  const Result render = render_drive(name);
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const Sequence sequence = read_sequence(work_dir() / name / "render");
  ASSERT_GE(sequence.frames.size(), 5u);
  const double recorded_s =
      static_cast<double>(sequence.frames.back().t_ns - sequence.frames.front().t_ns) * 1e-9;
  const std::string slam = "slam " + name + "/render --rig " +
                           (stereo_fixture() / "RIG_fixture.yaml").string() +
                           " --max-features 800 --out " + name;
  const Result fast = run("", slam + "/fast", false);
  ASSERT_EQ(fast.exit_code, 0) << fast.err;
  const auto start = std::chrono::steady_clock::now();
  const Result paced = run("", slam + "/paced --realtime", false);
  const double paced_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(paced.exit_code, 0) << paced.err;
  EXPECT_GE(paced_s, recorded_s) << "the replay did not wait for the recorded times";
  const nlohmann::json summary = summary_of(work_dir() / name / "paced");
  ASSERT_EQ(summary["realtime"]["late"], 0) << "a frame was late: the machine is too loaded for "
                                               "the test's premise (1 s a frame)";
  EXPECT_EQ(summary["realtime"]["dropped"], 0);
  EXPECT_EQ(summary["realtime"]["delivered"], sequence.frames.size());
  EXPECT_FALSE(summary_of(work_dir() / name / "fast").contains("realtime"));
  EXPECT_NE(paced.out.find("realtime: 0 frames late (dropped)"), std::string::npos) << paced.out;
  const std::string trajectory = read_text_file(work_dir() / name / "fast" / "trajectory.tum");
  EXPECT_EQ(poses_of(work_dir() / name / "fast" / "trajectory.tum").size(), sequence.frames.size());
  EXPECT_EQ(read_text_file(work_dir() / name / "paced" / "trajectory.tum"), trajectory);
}

}  // namespace
}  // namespace omni3d
