// Issue 22 (Medium items 3 to 6 and the renderer's Low items), through the real binary: a mono
// sequence given to what needs a stereo one, coordinates and blurs beyond their limits, gaps in a
// sequence's times, signals during a realtime replay's sleep, and SLAM that tracks nothing. Each
// is a clear error with its exit status (2 bad input, 3 failed estimation) and nothing
// half-written. Inputs: the renders of the cli_stereo fixture (make_inputs.sh).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.h"
#include "cli.h"
#include "omni3d/camera_files/files.h"
#include "omni3d/pipelines/stereo_calib_file.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using test_support::CliResult;
using SteadyClock = std::chrono::steady_clock;

const fs::path& inputs() { return test_support::cli_stereo_inputs(); }
std::string input(const std::string& name) { return (inputs() / name).string(); }
const std::string kSource = OMNI3D_SOURCE_DIR;
constexpr std::int64_t kSecond = 1'000'000'000;

class CliBadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test_support::make_cli_stereo_inputs(); }

  void SetUp() override { dir_ = test_support::fresh_test_folder("cli_bad_input"); }

  CliResult omni3d(const std::string& args) const { return test_support::run_omni3d(dir_, args); }

  // Exit status `status`, `part` on stderr, and no `out` in the test's folder.
  void expect_error(const std::string& args, int status, const std::string& part,
                    const std::string& out = "out") const {
    SCOPED_TRACE(args);
    const CliResult r = omni3d(args);
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / out));
  }

  // A sequence `name` of the fixture's render r: its first frames, listed in data.csv at
  // `times_ns` (the images keep their names); cam0 only unless `stereo`.
  fs::path sequence(const std::string& name, const std::vector<std::int64_t>& times_ns,
                    bool stereo = true) const {
    const fs::path seq = dir_ / name;
    for (int camera = 0; camera < (stereo ? 2 : 1); ++camera) {
      const std::string sensor = camera ? "high" : "low";
      const fs::path data = seq / ("cam" + std::to_string(camera)) / "data";
      fs::create_directories(data);
      std::ofstream csv(data.parent_path() / "data.csv");
      csv << "#timestamp [ns],filename\n";
      for (size_t k = 0; k < times_ns.size(); ++k) {
        const fs::path image = inputs() / test_support::rendered_frame("r", int(k), sensor);
        fs::copy_file(image, data / image.filename());
        csv << times_ns[k] << "," << image.filename().string() << "\n";
      }
      fs::copy_file(inputs() / "r" / ("mask_" + sensor + ".png"),
                    seq / ("mask_" + sensor + ".png"));
    }
    return seq;
  }

  // Starts `omni3d ARGS`, waits until it catches SIGINT (its handler is installed: SigCgt in
  // /proc) and one second more, sends `signal` and returns its exit status: -1 when a signal
  // ended it, -2 when it was still running `patience` after the signal (it is then killed).
  int status_after_signal(const std::vector<std::string>& args, int signal) const {
    testing::ChildProcess child(std::string(OMNI3D_BINARY_DIR) + "/apps/omni3d", args, dir_);
    const auto catches_sigint = [&] {
      std::ifstream status("/proc/" + std::to_string(child.pid()) + "/status");
      for (std::string line; std::getline(status, line);) {
        if (line.rfind("SigCgt:", 0) == 0)
          return (std::stoull(line.substr(7), nullptr, 16) & 2) != 0;
      }
      return false;
    };
    for (const auto start = SteadyClock::now();
         !catches_sigint() && SteadyClock::now() - start < std::chrono::seconds(30);) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
    child.signal(signal);
    constexpr auto patience = std::chrono::seconds(60);  // the sleep it was in: 1000 s
    for (const auto sent = SteadyClock::now(); !child.ended();) {
      if (SteadyClock::now() - sent > patience) return -2;  // killed by ~ChildProcess
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const int status = child.wait();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_;
};

// Item 3: SLAM on a mono sequence died of SIGFPE (exit 136); stereo-calibrate said "--high:
// needs as many images as --low".
TEST_F(CliBadInput, WhatNeedsAStereoSequenceSaysSoForAMonoOne) {
  sequence("mono", {0, kSecond, 2 * kSecond}, /*stereo=*/false);
  const std::string message = "a stereo sequence is needed: mono has no cam1";
  const std::string slam =
      "slam mono --stereo-calib " + input("stereo_calib_fixture.yaml") + " --out out";
  expect_error(slam, 2, "SEQUENCE: " + message);
  expect_error(slam + " --realtime", 2, "SEQUENCE: " + message);
  const std::string stereo = "stereo-calibrate --sequence mono --board 9x6 --square 0.04 --out out";
  expect_error(stereo, 2, "--sequence: " + message);
  expect_error(stereo + " --realtime", 2, "--sequence: " + message);
}

// Issue 23 part 5: a stereo render writes stereo_calib.yaml (its sensors' unified models and
// their high_from_low), and `omni3d slam SEQ` takes it when --stereo-calib is not given; without
// either, a clear error.
TEST_F(CliBadInput, SlamTakesTheRendersOwnStereoCalibration) {
  const StereoRig own = pipelines::read_stereo_calib(inputs() / "r" / "stereo_calib.yaml");
  // calib_512.yaml is the render's unified model written by hand (cli_stereo_test.cpp).
  const UnifiedCamera<double> truth = read_calibration_file(inputs() / "calib_512.yaml");
  EXPECT_LT((own.low.params() - truth.params()).norm(), 1e-6) << own.low.params().transpose();
  EXPECT_LT((own.high.params() - truth.params()).norm(), 1e-6);
  EXPECT_NEAR(own.baseline_m(), 0.10, 1e-12);  // tests/apps/data/design_512.yaml
  EXPECT_NEAR(own.high_from_low.rotation.angularDistance(Eigen::Quaterniond::Identity()), 0, 1e-12);
  const CliResult r = omni3d("slam " + input("r") + " --max-features 8 --out tracked");
  EXPECT_EQ(r.status, 3) << r.err;  // read the rig and ran: the board scene tracks nothing
  EXPECT_NE(r.out.find("slam: 0 poses of 3 frames"), std::string::npos) << r.out;
  sequence("norig", {0, kSecond});
  expect_error("slam norig --out out", 2,
               "command line: --stereo-calib: give --stereo-calib STEREO_CALIB.yaml: norig has no "
               "stereo_calib.yaml");
  expect_error("slam nosuch --out out", 2, "nosuch: no such sequence folder");
}

// Issue 28: the old spellings still work, each with one warning line naming the new one: slam's
// and export-pov's --rig (now --stereo-calib and --design) and a sequence's rig.yaml (now
// stereo_calib.yaml). Both spellings of one flag at once are refused.
TEST_F(CliBadInput, OldSpellingsOfRenamedFlagsAndFilesWorkWithOneWarning) {
  const auto warnings = [](const std::string& err) {
    size_t n = 0;
    for (size_t at = err.find("is deprecated"); at != std::string::npos;
         at = err.find("is deprecated", at + 1)) {
      ++n;
    }
    return n;
  };
  sequence("mono", {0, kSecond}, /*stereo=*/false);
  CliResult r = omni3d("slam mono --rig " + input("stereo_calib_fixture.yaml") + " --out out");
  EXPECT_EQ(r.status, 2) << r.err;  // the flag was taken: the refusal is the mono sequence's
  EXPECT_NE(r.err.find("SEQUENCE: a stereo sequence is needed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("omni3d: warning: slam --rig is deprecated, use --stereo-calib\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(warnings(r.err), 1u) << r.err;

  const std::string scene = kSource + "/scenes/stereo_pairs_board.yaml";
  r = omni3d("export-pov " + scene + " --rig=" + input("design_512.yaml") +
             " --frame 0 --sensor low --out pov");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("omni3d: warning: export-pov --rig is deprecated, use --design\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(warnings(r.err), 1u) << r.err;
  EXPECT_TRUE(fs::is_directory(dir_ / "pov"));
  r = omni3d("export-pov " + scene + " --rig " + input("design_512.yaml") + " --design " +
             input("design_512.yaml") + " --frame 0 --out pov2");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--design"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "pov2"));

  const fs::path old = sequence("old", {0, kSecond});
  fs::copy_file(inputs() / "r" / "stereo_calib.yaml", old / "rig.yaml");
  r = omni3d("slam old --max-features 8 --out tracked");
  EXPECT_EQ(r.status, 3) << r.err;  // read the calibration and ran: the board tracks nothing
  EXPECT_NE(r.err.find("omni3d: warning: " + (fs::canonical(old) / "rig.yaml").string() +
                       " is deprecated, use stereo_calib.yaml (the file's new name)\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(warnings(r.err), 1u) << r.err;
}

// Item 6: SLAM that tracked nothing said "0 poses of 3 frames" and exited 0. Now exit 3 with the
// reason, and the outputs of what it did are written all the same.
TEST_F(CliBadInput, SlamThatTracksNoFrameExitsThreeWithItsOutputs) {
  const CliResult r = omni3d("slam " + input("r") + " --stereo-calib " +
                             input("stereo_calib_fixture.yaml") + " --max-features 8 --out out");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.out.find("slam: 0 poses of 3 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("omni3d: estimation failed: 0 poses of 3 frames (3 skipped, 0 lost): no "
                       "frame was tracked; frame 0: "),
            std::string::npos)
      << r.err;
  for (const char* file : {"trajectory.tum", "map.ply", "frames.csv", "summary.json"}) {
    EXPECT_TRUE(fs::is_regular_file(dir_ / "out" / file)) << file;
  }
}

// Item 4: a trajectory pose at 1e20 m aborted inside Embree (SIGABRT).
TEST_F(CliBadInput, ACoordinateBeyondTheLimitIsRefusedBeforeRendering) {
  std::ofstream(dir_ / "far.yaml") << "kind: poses\nposes:\n  - {translation: [1.0e20, 0, 0]}\n";
  expect_error("render " + kSource + "/scenes/stereo_pairs_board.yaml --design " +
                   input("design_512.yaml") + " --trajectory far.yaml --out out",
               2,
               "far.yaml:3: poses[0].translation: 1e+20 m is above the limit of 100000 m of a "
               "coordinate or size");
}

// Low: `render --blur 1e30` was a raw OpenCV assertion (exit 1), --blur 1e5 took 93 s.
TEST_F(CliBadInput, ABlurAboveTheLimitIsRefusedBeforeRendering) {
  const std::string render = "render " + kSource + "/scenes/stereo_pairs_board.yaml --design " +
                             input("design_512.yaml") + " --out out --blur ";
  for (const std::string blur : {"1e30", "1e5", "50.5"}) expect_error(render + blur, 2, "--blur");
}

// Item 5: a gap in data.csv above the limit (9e18 ns was a sleep of 285 years) is refused when
// the sequence is read, by every command that reads one.
TEST_F(CliBadInput, AGapBetweenFramesAboveTheLimitIsRefusedWhenTheSequenceIsRead) {
  sequence("gap", {0, kSecond, 9'000'000'000'000'000'000});
  const std::string where = "gap/cam0/data.csv:4: the frame at 9000000000000000000 ns comes";
  expect_error(
      "slam gap --realtime --stereo-calib " + input("stereo_calib_fixture.yaml") + " --out out", 2,
      where);
  expect_error("calibrate --sequence gap --realtime --board 9x6 --square 0.04 --out out", 2, where);
  expect_error("stereo-calibrate --sequence gap --realtime --board 9x6 --square 0.04 --out out", 2,
               where);
}

// Item 5: SIGINT or SIGTERM while a realtime replay sleeps for a frame 1000 s away ends the
// replay at once, and each command ends as it promises: SLAM writes the outputs of the frames it
// tracked (exit 0, or 3 when none), the calibrations calibrate the views or pairs detected until
// then (here too few: exit 3). calibrate --realtime slept on (only SIGKILL stopped it), the others
// died of the signal.
TEST_F(CliBadInput, ASignalEndsARealtimeReplayWhileItSleeps) {
  sequence("slow", {0, 1000 * kSecond, 1001 * kSecond});
  const int slam = status_after_signal({"slam", "slow", "--realtime", "--stereo-calib",
                                        input("stereo_calib_fixture.yaml"), "--out", "slam_out"},
                                       SIGINT);
  EXPECT_TRUE(slam == 0 || slam == 3) << slam;
  for (const char* file : {"trajectory.tum", "frames.csv", "summary.json"}) {
    EXPECT_TRUE(fs::is_regular_file(dir_ / "slam_out" / file)) << file;
  }
  EXPECT_EQ(status_after_signal({"calibrate", "--sequence", "slow", "--realtime", "--board", "9x6",
                                 "--square", "0.04", "--out", "calib.yaml"},
                                SIGTERM),
            3);
  EXPECT_EQ(
      status_after_signal({"stereo-calibrate", "--sequence", "slow", "--realtime", "--board", "9x6",
                           "--square", "0.04", "--calib-low", input("calib_512.yaml"),
                           "--calib-high", input("calib_512.yaml"), "--out", "stereo_calib.yaml"},
                          SIGINT),
      3);
  EXPECT_FALSE(fs::exists(dir_ / "calib.yaml"));
  EXPECT_FALSE(fs::exists(dir_ / "stereo_calib.yaml"));
}

// Low: `compare-renderers --texels-per-metre 1e9` ran past 120 s sampling 46 image maps of
// 4096^2. The flag is bounded, the texels of all the maps together too, both before any work.
TEST_F(CliBadInput, CompareRenderersRefusesTooManyTexelsAtOnce) {
  const std::string compare = "compare-renderers " + kSource +
                              "/scenes/building_front.yaml --design " + input("design_512.yaml") +
                              " --out out --texels-per-metre ";
  expect_error(compare + "1e9", 2, "--texels-per-metre");
  expect_error(compare + "100000", 2,
               "building_front: texels_per_metre: the POV-Ray image maps of its ");
}

// Low: compare-renderers checked no disk space. 200 kB free, 140 MB of images for two 512 x 512
// sensors at 4 x 4 rays: refused before anything is staged.
TEST_F(CliBadInput, CompareRenderersThatCannotFitOnTheDiskIsRefusedBeforeStaging) {
  const auto r = test_support::with_tmpfs(dir_, "size=200k", "true",
                                          "compare-renderers " + kSource +
                                              "/scenes/stereo_pairs_board.yaml --design " +
                                              input("design_512.yaml") + " --out mnt/cmp");
  if (!r) GTEST_SKIP() << "cannot mount a tmpfs here (unshare -m)";
  EXPECT_EQ(r->status, 2) << r->err;
  EXPECT_NE(r->err.find("mnt/cmp: needs up to "), std::string::npos) << r->err;
  EXPECT_NE(r->err.find(" are free on its disk\nleft: \n"), std::string::npos) << r->err;
}

}  // namespace
}  // namespace omni3d
