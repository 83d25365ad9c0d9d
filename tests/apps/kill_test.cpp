// Issue 14 item 5: omni3d commands SIGKILLed at random points leave on disk, for each of their
// outputs, either the previous complete output or nothing new, and a rerun works (and cleans up
// what the killed runs left). Each case runs the real binary twice to completion with two
// settings A and B (different complete outputs), then kills runs part way: first from nothing
// (each output absent or A's), then alternating B and A over a complete output (each output A's
// or B's), then a last complete run must give exactly A and leave no staging folder or temporary
// file.
//
// A new command joins with one row in kill_cases(): its args A/B, the outputs they write and the
// command that makes its inputs. capture, whose output grows pair by pair with the clock's time
// stamps, has a test of its own (KillCapture). OMNI3D_KILLS=N sets the kills per case (default 6,
// 30 in all, to keep ctest short; the figure of 50+ is from OMNI3D_KILLS=20),
// OMNI3D_KILL_SEED the random kill times.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.h"
#include "cli.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/sequence.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct KillCase {
  std::string name;
  std::vector<std::string> args_a, args_b;  // omni3d's arguments for the two complete outputs
  std::vector<std::string> outputs;         // the files and folders they write, relative
  std::vector<std::string> prepare = {};    // run once before, to make the inputs (never killed)
  // What of a file's bytes must be the same from run to run (default: all of them).
  std::function<std::string(const std::string& name, std::string bytes)> comparable = nullptr;
};

// SLAM's outputs without the times it measured (timing.json): everything else is the same bytes
// from run to run.
std::string slam_without_times(const std::string& name, std::string bytes) {
  return name == "timing.json" ? std::string() : bytes;
}

void PrintTo(const KillCase& c, std::ostream* os) { *os << c.name; }  // in ctest's test names

const fs::path& inputs() { return test_support::cli_stereo_inputs(); }

std::string input(const std::string& name) { return (inputs() / name).string(); }

std::string scenario_text(int seed) {
  return "name: kill_run\ndescription: \"a render stage, SIGKILLed by kill_tests\"\nseed: " +
         std::to_string(seed) +
         "\nstages:\n  - name: render\n    type: render\n    params:\n"
         "      scene: scenes/stereo_pairs_board.yaml\n      design: " +
         input("design_512.yaml") + "\n      trajectory: " + input("poses_3.yaml") +
         "\n      samples_per_axis: 1\n      bits: \"16\"\n";
}

std::vector<KillCase> kill_cases() {
  const std::string scene = std::string(OMNI3D_SOURCE_DIR) + "/scenes/stereo_pairs_board.yaml";
  const std::vector<std::string> render = {
      "render",  scene,   "--design", input("design_512.yaml"), "--spp-axis", "1",
      "--quiet", "--out", "seq"};
  const std::vector<std::string> run = {"run", "--repo", OMNI3D_SOURCE_DIR, "--out", "runs"};
  std::vector<std::string> calibrate = {
      "calibrate",  "--board",      "9x6",     "--square",      "0.04",         "--out",
      "CALIB.yaml", "--opencv-out", "cv.yaml", "--corners-out", "corners.yaml", "--images"};
  for (int i = 0; i < 3; ++i) {
    calibrate.push_back(input(test_support::rendered_frame("r", i, "low")));
  }
  // SLAM on the first frames of the façade drive rendered with the fixture's 512 x 512 rig, with
  // the rig calibrated from the fixture's board pairs (stereo_calib_fixture.yaml).
  const std::vector<std::string> render_drive = {
      "render",
      std::string(OMNI3D_SOURCE_DIR) + "/scenes/building_front.yaml",
      "--design",
      input("design_512.yaml"),
      "--trajectory",
      std::string(OMNI3D_SOURCE_DIR) + "/scenes/trajectories/facade_drive_short.yaml",
      "--spp-axis",
      "1",
      "--quiet",
      "--out",
      "drive"};
  const std::vector<std::string> slam = {
      "slam",         "drive", "--stereo-calib", input("stereo_calib_fixture.yaml"),
      "--max-frames", "6",     "--out",          "slam_out"};
  const auto with = [](std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  return {
      // Read noise, so that the seed changes the images.
      {"render",
       with(render, {"--read-noise", "0.01", "--seed", "1"}),
       with(render, {"--read-noise", "0.01", "--seed", "2"}),
       {"seq"}},
      // runs/ itself is created (with its marker) before the scenario runs, as a parent is.
      {"run", with(run, {"a.yaml"}), with(run, {"b.yaml"}), {"runs/kill_run"}},
      {"calibrate",
       with(calibrate, {"--huber", "0"}),
       with(calibrate, {"--huber", "0.5"}),
       {"CALIB.yaml", "cv.yaml", "corners.yaml"}},
      {"slam",
       // At 512 x 512 SIFT finds fewer than 600 features an image at the image's resolution, so a
       // budget below 800 would change nothing: B doubles the image as OpenCV does.
       with(slam, {"--max-features", "800"}),
       with(slam, {"--max-features", "800", "--sift-upsample"}),
       {"slam_out"},
       render_drive,
       slam_without_times},
  };
}

// Every file of an output (a file, or a folder and all below it): relative name -> bytes.
using Snapshot = std::map<std::string, std::string>;

std::optional<Snapshot> snapshot(const fs::path& output, const KillCase& c) {
  const auto bytes = [&](const fs::path& file) {
    std::string text = test_support::read_text(file);
    return c.comparable ? c.comparable(file.filename().string(), std::move(text)) : text;
  };
  if (fs::is_regular_file(output)) return Snapshot{{"", bytes(output)}};
  if (!fs::is_directory(output)) return std::nullopt;
  Snapshot files;
  for (const auto& entry : fs::recursive_directory_iterator(output)) {
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), output).string()] = bytes(entry.path());
  }
  return files;
}

// Staging folders, set-aside outputs and temporary files anywhere under `dir`.
std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    for (const char* mark : {".partial-", ".old-", ".tmp-"}) {
      if (name.find(mark) != std::string::npos) found.push_back(entry.path().string());
    }
  }
  return found;
}

const std::string& omni3d_binary() {
  static const std::string binary = std::string(OMNI3D_BINARY_DIR) + "/apps/omni3d";
  return binary;
}

// Runs to the end; returns the exit status and the time it took. `env`: NAME=VALUE settings for
// the child only (e.g. LD_PRELOAD of the emulated cameras).
std::pair<int, double> run_to_end(const fs::path& cwd, const std::vector<std::string>& args,
                                  const std::vector<std::string>& env = {}) {
  const Clock::time_point start = Clock::now();
  const int status = omni3d::testing::ChildProcess(omni3d_binary(), args, cwd, env).wait();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, seconds};
}

// SIGKILLs the run after `seconds`; true when it was still running then.
bool run_and_kill(const fs::path& cwd, const std::vector<std::string>& args, double seconds,
                  const std::vector<std::string>& env = {}) {
  omni3d::testing::ChildProcess child(omni3d_binary(), args, cwd, env);
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  if (child.ended()) return false;  // finished before the kill
  child.kill();
  child.wait();
  return true;
}

int env_or(const char* name, int fallback) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::atoi(value) : fallback;
}

class KillTest : public ::testing::TestWithParam<KillCase> {
 protected:
  static void SetUpTestSuite() { test_support::make_cli_stereo_inputs(); }
};

// Each output is one of the allowed snapshots (nullopt: absent).
void expect_outputs_in(const fs::path& dir, const KillCase& c,
                       const std::vector<std::vector<std::optional<Snapshot>>>& allowed,
                       const std::string& when) {
  for (size_t i = 0; i < c.outputs.size(); ++i) {
    const std::optional<Snapshot> now = snapshot(dir / c.outputs[i], c);
    bool ok = false;
    for (const auto& state : allowed) ok = ok || now == state[i];
    EXPECT_TRUE(ok) << c.outputs[i] << " is neither a complete output nor absent " << when;
  }
}

TEST_P(KillTest, AKilledRunLeavesThePreviousOutputOrNothingNewAndARerunWorks) {
  const KillCase& c = GetParam();
  const fs::path dir = fs::path(OMNI3D_BINARY_DIR) / "test_out" / "kill" / c.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "a.yaml") << scenario_text(1);
  std::ofstream(dir / "b.yaml") << scenario_text(2);
  const auto take = [&] {
    std::vector<std::optional<Snapshot>> all;
    for (const std::string& output : c.outputs) all.push_back(snapshot(dir / output, c));
    return all;
  };
  const auto clear = [&] {
    for (const std::string& output : c.outputs) fs::remove_all(dir / output);
  };
  if (!c.prepare.empty()) {
    ASSERT_EQ(run_to_end(dir, c.prepare).first, 0);
  }
  const auto [status_a, seconds] = run_to_end(dir, c.args_a);
  ASSERT_EQ(status_a, 0);
  const auto a = take();
  clear();
  ASSERT_EQ(run_to_end(dir, c.args_b).first, 0);
  const auto b = take();
  clear();
  ASSERT_TRUE(a != b) << "A and B must give different outputs";
  const std::vector<std::optional<Snapshot>> nothing(c.outputs.size());

  const int kills = env_or("OMNI3D_KILLS", 6);
  std::mt19937 rng(static_cast<unsigned>(env_or("OMNI3D_KILL_SEED", 1)));
  std::uniform_real_distribution<double> when(0.0, 1.1 * seconds);
  int while_running = 0;
  for (int k = 0; k < kills; ++k) {
    const bool from_nothing = k < kills / 3;
    const bool is_b = !from_nothing && k % 2 == 0;
    const double at = when(rng);
    while_running += run_and_kill(dir, is_b ? c.args_b : c.args_a, at) ? 1 : 0;
    const std::string label =
        "after kill " + std::to_string(k) + " at " + std::to_string(at) + " s";
    if (from_nothing) {
      expect_outputs_in(dir, c, {nothing, a}, label);
    } else {
      expect_outputs_in(dir, c, {a, b}, label);
    }
    if (k + 1 == kills / 3) {
      ASSERT_EQ(run_to_end(dir, c.args_a).first, 0);  // the rerun works
    }
  }
  ASSERT_EQ(run_to_end(dir, c.args_a).first, 0);
  EXPECT_EQ(take(), a);
  EXPECT_EQ(leftovers(dir), std::vector<std::string>{});
  std::cout << "[ figure ] kill " << c.name << ": " << kills << " kills (" << while_running
            << " while running, full run " << seconds << " s), every output complete or absent\n";
}

// The pairs of a capture folder whose every listed image reads back whole at `width` x `height`,
// or -1 when it is no sequence (absent, or refused by read_sequence).
int usable_pairs(const fs::path& folder, int width, int height) {
  if (!fs::exists(folder)) return -1;
  const Sequence sequence = read_sequence(folder);
  for (const SequenceFrame& f : sequence.frames) {
    for (const fs::path& image : {f.low, f.high}) {
      const cv::Mat pixels = read_image(image);
      EXPECT_EQ(pixels.cols, width) << image;
      EXPECT_EQ(pixels.rows, height) << image;
    }
  }
  return static_cast<int>(sequence.frames.size());
}

// omni3d capture on the emulated cameras (tests/capture/v4l2_emu.cpp). A capture's output grows
// pair by pair and its time stamps are the clock's, so "the previous output or nothing" becomes:
// the previous capture, nothing (before the first pair of the first run), or a sequence whose
// every listed pair is complete (io/SEQUENCE.md) and that read_sequence accepts. A rerun
// replaces it and leaves no staging folder or temporary file.
TEST(KillCapture, AKilledCaptureLeavesAUsableSequenceAndARerunWorks) {
  const fs::path dir = fs::path(OMNI3D_BINARY_DIR) / "test_out" / "kill" / "capture";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<std::string> env = {std::string("LD_PRELOAD=") + OMNI3D_EMU_LIB};
  const int frames = 20;
  const std::vector<std::string> args = {"capture",
                                         "--low",
                                         "/dev/video-emu0",
                                         "--high",
                                         "/dev/video-emu1",
                                         "--fps",
                                         "30",
                                         "--format",
                                         "GREY",
                                         "--frames",
                                         std::to_string(frames),
                                         "--quiet",
                                         "--out",
                                         "seq"};
  const auto [status, seconds] = run_to_end(dir, args, env);
  ASSERT_EQ(status, 0);
  ASSERT_EQ(usable_pairs(dir / "seq", 640, 480), frames);
  fs::remove_all(dir / "seq");
  const int kills = env_or("OMNI3D_KILLS", 6);
  std::mt19937 rng(static_cast<unsigned>(env_or("OMNI3D_KILL_SEED", 1)));
  std::uniform_real_distribution<double> when(0.0, 1.1 * seconds);
  int while_running = 0, partial = 0;
  for (int k = 0; k < kills; ++k) {
    const bool from_nothing = k < kills / 3;
    const double at = when(rng);
    while_running += run_and_kill(dir, args, at, env) ? 1 : 0;
    const std::string label =
        "after kill " + std::to_string(k) + " at " + std::to_string(at) + " s";
    int pairs = -1;
    EXPECT_NO_THROW(pairs = usable_pairs(dir / "seq", 640, 480)) << label;
    EXPECT_TRUE(pairs >= 1 || (from_nothing && pairs == -1)) << pairs << " pairs " << label;
    partial += pairs >= 1 && pairs < frames ? 1 : 0;
    if (k + 1 == kills / 3) {
      ASSERT_EQ(run_to_end(dir, args, env).first, 0);  // the rerun works
    }
  }
  ASSERT_EQ(run_to_end(dir, args, env).first, 0);
  EXPECT_EQ(usable_pairs(dir / "seq", 640, 480), frames);
  EXPECT_TRUE(fs::exists(dir / "seq" / "capture.json"));
  EXPECT_EQ(leftovers(dir), std::vector<std::string>{});
  std::cout << "[ figure ] kill capture: " << kills << " kills (" << while_running
            << " while running, " << partial << " left a partial sequence; full run " << seconds
            << " s), every output a complete capture, a usable partial one or absent\n";
}

INSTANTIATE_TEST_SUITE_P(Commands, KillTest, ::testing::ValuesIn(kill_cases()),
                         [](const auto& test) { return test.param.name; });

}  // namespace
}  // namespace omni3d
