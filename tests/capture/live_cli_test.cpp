// Replay at the recorded rate (--realtime) and the live modes, through the real command line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "capture_cli.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/sequence.h"

namespace omni3d {
namespace {

nlohmann::json summary_of(const fs::path& slam_out) {
  return nlohmann::json::parse(read_text_file(slam_out / "summary.json"));
}

// The frame numbers a SLAM run tracked (frames.csv's first column).
std::vector<int> tracked_frames(const fs::path& slam_out) {
  std::vector<int> numbers;
  std::istringstream lines(read_text_file(slam_out / "frames.csv"));
  std::string line;
  std::getline(lines, line);  // the header
  while (std::getline(lines, line)) numbers.push_back(std::stoi(line.substr(0, line.find(','))));
  return numbers;
}

// Frames `numbers` of the sequence `from` as a sequence of their own (same times, same pixels),
// with its odometry (poses by time: the frames left out leave it as it is).
void copy_frames(const fs::path& from, const std::vector<int>& numbers, const fs::path& to) {
  const Sequence sequence = read_sequence(from);
  {
    SequenceWriter out(to, true);
    for (int k : numbers) {
      const SequenceFrame& f = sequence.frames.at(k);
      out.add(f.t_ns, read_image(f.low), read_image(f.high));
    }
  }
  if (fs::exists(from / "odometry.tum")) fs::copy_file(from / "odometry.tum", to / "odometry.tum");
}

const std::string kSlamFlags = " --max-features 800 --stereo-calib ";

// SLAM on the frames that a paced or live run tracked, offline, gives that run's trajectory and
// map byte for byte: a frame the tracker was too slow for is dropped, and the others are tracked
// as if it had never been there. Returns the frames tracked.
std::vector<int> expect_same_as_offline_on_tracked_frames(const std::string& name,
                                                          const std::string& sequence,
                                                          const std::string& run_out) {
  const std::vector<int> tracked = tracked_frames(work_dir() / name / run_out);
  copy_frames(work_dir() / name / sequence, tracked, work_dir() / name / (run_out + "_frames"));
  const Result offline = run("",
                             "slam " + name + "/" + run_out + "_frames" + kSlamFlags +
                                 (stereo_fixture() / "stereo_calib_fixture.yaml").string() +
                                 " --out " + name + "/" + run_out + "_offline",
                             false);
  EXPECT_EQ(offline.exit_code, 0) << offline.err;
  for (const char* file : {"trajectory.tum", "map.ply"}) {
    EXPECT_EQ(read_text_file(work_dir() / name / run_out / file),
              read_text_file(work_dir() / name / (run_out + "_offline") / file))
        << file;
  }
  EXPECT_EQ(poses_of(work_dir() / name / run_out / "trajectory.tum").size(), tracked.size());
  return tracked;
}

std::vector<int> all_frames(size_t n) {
  std::vector<int> numbers(n);
  for (size_t k = 0; k < n; ++k) numbers[k] = static_cast<int>(k);
  return numbers;
}

// --realtime waits for the recorded times (frames 1 s apart) and tracks the frames it delivers as
// offline SLAM on those frames does; the frames it dropped are counted. When none was late (the
// tracker kept up), that is the trajectory of the replay as fast as possible.
TEST(Replay, RealtimeTracksTheFramesItDeliversAsOfflineSlamDoes) {
  if (!fs::exists(stereo_fixture() / "stereo_calib_fixture.yaml"))
    GTEST_SKIP() << "no cli_stereo fixture";
  const std::string name = out_dir();
  const Result render = render_drive(name);
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const Sequence sequence = read_sequence(work_dir() / name / "render");
  ASSERT_GE(sequence.frames.size(), 5u);
  const double recorded_s =
      static_cast<double>(sequence.frames.back().t_ns - sequence.frames.front().t_ns) * 1e-9;
  const std::string slam = "slam " + name + "/render" + kSlamFlags +
                           (stereo_fixture() / "stereo_calib_fixture.yaml").string() + " --out " +
                           name;
  const Result fast = run("", slam + "/fast", false);
  ASSERT_EQ(fast.exit_code, 0) << fast.err;
  const auto start = std::chrono::steady_clock::now();
  const Result paced = run("", slam + "/paced --realtime", false);
  const double paced_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(paced.exit_code, 0) << paced.err;
  EXPECT_GE(paced_s, recorded_s) << "the replay did not wait for the recorded times";
  const nlohmann::json realtime = summary_of(work_dir() / name / "paced")["realtime"];
  EXPECT_FALSE(summary_of(work_dir() / name / "fast").contains("realtime"));
  const int late = realtime["late"].get<int>();
  EXPECT_EQ(realtime["dropped"], late);
  EXPECT_EQ(realtime["delivered"].get<size_t>() + late, sequence.frames.size());
  EXPECT_NE(paced.out.find("realtime: " + std::to_string(late) + " frames late (dropped)"),
            std::string::npos)
      << paced.out;
  const std::vector<int> tracked =
      expect_same_as_offline_on_tracked_frames(name, "render", "paced");
  EXPECT_EQ(tracked.size(), realtime["delivered"].get<size_t>());
  if (late == 0) {
    EXPECT_EQ(tracked, all_frames(sequence.frames.size()));
    EXPECT_EQ(read_text_file(work_dir() / name / "paced" / "trajectory.tum"),
              read_text_file(work_dir() / name / "fast" / "trajectory.tum"));
  }
}

// The emulated cameras serving a render at 1 frame a second (a pace the tracker keeps up with).
std::string emulated_render(const std::string& name) {
  const fs::path render = work_dir() / name / "render";
  return "OMNI3D_EMU_FPS=1 OMNI3D_EMU0_FRAMES=" + (render / "cam0" / "data").string() +
         " OMNI3D_EMU1_FRAMES=" + (render / "cam1" / "data").string();
}

std::string live_slam() {
  return "slam --live --low /dev/video-emu0 --high /dev/video-emu1 --format GREY --size 512x512 "
         "--fps 1 --stereo-calib " +
         (stereo_fixture() / "stereo_calib_fixture.yaml").string() + " --max-features 800";
}

// Live SLAM on the emulated cameras, recording: the recording holds every pair, and offline SLAM
// on the pairs the live run tracked gives its trajectory and map byte for byte (the same pairs,
// the mirror discs found in the same first pair). When the tracker kept up (1 s a frame), those
// are all the pairs of the recording.
TEST(LiveSlam, AgreesWithOfflineSlamOnTheRecordingItMade) {
  if (!fs::exists(stereo_fixture() / "stereo_calib_fixture.yaml"))
    GTEST_SKIP() << "no cli_stereo fixture";
  const std::string name = out_dir();
  const Result render = render_drive(name);
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const Result live = run(emulated_render(name), live_slam() + " --frames 6 --record " + name +
                                                     "/rec --out " + name + "/live");
  ASSERT_EQ(live.exit_code, 0) << live.err;
  const nlohmann::json counts = summary_of(work_dir() / name / "live")["live"];
  EXPECT_EQ(counts["delivered"].get<int>() + counts["dropped"].get<int>(), 6);
  EXPECT_NE(live.out.find("capture stopped by frames, 6 pairs"), std::string::npos) << live.out;
  ASSERT_EQ(read_sequence(work_dir() / name / "rec").frames.size(), 6u);
  EXPECT_TRUE(fs::exists(work_dir() / name / "rec" / "capture.json"));
  const std::vector<int> tracked = expect_same_as_offline_on_tracked_frames(name, "rec", "live");
  if (counts["dropped"] == 0) {
    EXPECT_EQ(tracked, all_frames(6));
  }
}

// Flags that contradict each other, and devices that cannot be had: named, exit 2 (flags) or 5
// (devices), no output folder.
TEST(LiveSlam, BadFlagsAndMissingOrBusyDevicesAreNamedAndWriteNothing) {
  const std::string name = out_dir();
  const std::string rig =
      " --stereo-calib " + (stereo_fixture() / "stereo_calib_fixture.yaml").string();
  const std::string out = " --out " + name + "/out";
  struct Case {
    std::string env, args, message;
    int exit_code;
  };
  const std::vector<Case> cases = {
      {"", "slam --live" + rig + out, "--live: needs --low DEV and --high DEV", 2},
      {"", "slam" + rig + out, "SEQUENCE: give a sequence folder, or --live", 2},
      {"", "slam seq --live --low a --high b" + rig + out, "excludes", 2},
      {"", "slam seq --realtime --live --low a --high b" + rig + out, "excludes", 2},
      {"", "slam seq --low /dev/video-emu0" + rig + out, "requires --live", 2},
      {"", "slam seq --record rec" + rig + out, "requires --live", 2},
      {"", "slam --live --low /dev/video-missing9 --high /dev/video-emu1" + rig + out,
       "device error: /dev/video-missing9: ", 5},
      {"OMNI3D_EMU1_FAIL=busy",
       "slam --live --low /dev/video-emu0 --high /dev/video-emu1 --format GREY" + rig + out +
           " --record " + name + "/rec",
       "device error: /dev/video-emu1: ", 5},
  };
  for (const Case& c : cases) {
    const Result r = run(c.env, c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(work_dir() / name / "out")) << c.args;
    EXPECT_FALSE(fs::exists(work_dir() / name / "rec")) << c.args;
  }
}

// A camera unplugged mid-stream: the pairs tracked so far give the outputs, the recording keeps
// every pair it listed, and the exit (5) names the device.
TEST(LiveSlam, AnUnplugMidStreamKeepsTheOutputsAndTheRecording) {
  if (!fs::exists(stereo_fixture() / "stereo_calib_fixture.yaml"))
    GTEST_SKIP() << "no cli_stereo fixture";
  const std::string name = out_dir();
  const Result render = render_drive(name);
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const Result live = run(emulated_render(name) + " OMNI3D_EMU0_FAIL=enodev@3",
                          live_slam() + " --record " + name + "/rec --out " + name + "/live");
  EXPECT_EQ(live.exit_code, 5) << live.err;
  EXPECT_NE(live.err.find("device error: /dev/video-emu0: "), std::string::npos) << live.err;
  const size_t recorded = read_sequence(work_dir() / name / "rec").frames.size();
  EXPECT_GE(recorded, 1u);
  EXPECT_LE(recorded, 3u);
  const nlohmann::json summary = summary_of(work_dir() / name / "live");
  EXPECT_GE(summary["frames"].get<int>(), 1);
  EXPECT_TRUE(fs::exists(work_dir() / name / "live" / "trajectory.tum"));
}

// SIGTERM ends a live run cleanly: the outputs are written. The synthetic frames come at 15 fps,
// faster than the tracker: every pair is recorded, and each was tracked or dropped. They hold no
// features, so no pose is tracked: exit 3, a failed estimation (docs/bad_input.md), not a crash.
TEST(LiveSlam, SigtermStopsCleanlyAndEveryPairIsTrackedOrCountedAsDropped) {
  const std::string name = out_dir();
  fs::create_directories(work_dir() / name);
  const std::string command =
      "cd " + work_dir().string() + " && (env LD_PRELOAD=" + OMNI3D_EMU_LIB +
      " OMNI3D_EMU_FPS=15 " + OMNI3D_BINARY_DIR +
      "/apps/omni3d slam --live --low /dev/video-emu0 --high /dev/video-emu1 --format GREY "
      "--fps 15 --stereo-calib " +
      (stereo_fixture() / "stereo_calib_fixture.yaml").string() + " --max-features 300 --record " +
      name + "/rec --out " + name + "/live >" + name + "/out.txt 2>&1 & pid=$!; " +
      "for i in $(seq 300); do [ $( (wc -l < " + name +
      "/rec/cam0/data.csv) 2>/dev/null || echo 0) -gt 8 ] && break; sleep 0.1; "
      "done; kill -TERM $pid; wait $pid)";
  const int status = std::system(command.c_str());
  const std::string out = read_text_file(work_dir() / name / "out.txt");
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << out;
  EXPECT_NE(out.find("capture stopped by signal"), std::string::npos) << out;
  EXPECT_NE(out.find("no frame was tracked"), std::string::npos) << out;
  const nlohmann::json live = summary_of(work_dir() / name / "live")["live"];
  const size_t recorded = read_sequence(work_dir() / name / "rec").frames.size();
  EXPECT_GE(recorded, 8u);
  EXPECT_GE(live["delivered"].get<int>(), 1);
  EXPECT_EQ(live["late"], live["dropped"]);
  EXPECT_EQ(live["delivered"].get<size_t>() + live["dropped"].get<size_t>(), recorded);
}

// The fixture's six board views (three pairs: both sensors share one model) in one folder, for one
// emulated camera; returns its environment.
std::string emulated_board_views(const std::string& name) {
  const fs::path src = work_dir() / name / "board_views";
  fs::create_directories(src);
  int k = 0;
  for (const char* camera : {"cam0", "cam1"}) {
    for (const SequenceFrame& f : read_sequence(stereo_fixture() / "r").frames) {
      fs::copy_file(camera == std::string("cam0") ? f.low : f.high,
                    src / (std::to_string(++k) + ".png"));
    }
  }
  return "OMNI3D_EMU_FPS=2 OMNI3D_EMU0_FRAMES=" + src.string();
}

const char* kLiveCalibrate =
    "calibrate --live --device /dev/video-emu0 --format GREY --size 512x512 --fps 2 --board 9x6 "
    "--square 0.04";

// Each of the six views is kept once (a repeat adds nothing), the views are saved as a sequence,
// and `calibrate --sequence` on them gives the live run's calibration byte for byte.
TEST(LiveCalibration, KeepsViewsThatAddSomethingAndTheOfflineRerunGivesTheSameCalibration) {
  if (!fs::exists(stereo_fixture() / "r")) GTEST_SKIP() << "no cli_stereo fixture";
  const std::string name = out_dir();
  const Result live =
      run(emulated_board_views(name), std::string(kLiveCalibrate) + " --frames 14 --views-out " +
                                          name + "/views --out " + name + "/live.yaml");
  ASSERT_EQ(live.exit_code, 0) << live.err;
  EXPECT_NE(live.err.find("calibrate: views kept 3 / seen"), std::string::npos) << live.err;
  EXPECT_NE(live.err.find("coverage"), std::string::npos);
  const Sequence views = read_sequence(work_dir() / name / "views");
  ASSERT_GE(views.frames.size(), 3u);
  ASSERT_LE(views.frames.size(), 6u);
  std::vector<cv::Mat> images;
  for (const SequenceFrame& f : views.frames) {
    const cv::Mat image = read_image(f.low);
    for (const cv::Mat& other : images) {
      EXPECT_GT(cv::norm(image, other, cv::NORM_L1), 0.0) << f.low << " was kept twice";
    }
    images.push_back(image);
  }
  const Result offline = run("",
                             "calibrate --sequence " + name +
                                 "/views --board 9x6 --square 0.04 "
                                 "--out " +
                                 name + "/offline.yaml",
                             false);
  ASSERT_EQ(offline.exit_code, 0) << offline.err;
  EXPECT_EQ(read_text_file(work_dir() / name / "live.yaml"),
            read_text_file(work_dir() / name / "offline.yaml"));
}

// Targets that the first calibration (after 3 views) meets stop the run there; --max-views stops
// it after that many views.
TEST(LiveCalibration, StopsAtTheStdDevTargetsOrTheViewLimit) {
  if (!fs::exists(stereo_fixture() / "r")) GTEST_SKIP() << "no cli_stereo fixture";
  const std::string name = out_dir();
  const std::string env = emulated_board_views(name);
  const Result targets =
      run(env, std::string(kLiveCalibrate) + " --target-xi-std 10 --target-gamma-std 1000 " +
                   "--views-out " + name + "/targets --out " + name + "/t.yaml");
  ASSERT_EQ(targets.exit_code, 0) << targets.err;
  EXPECT_EQ(read_sequence(work_dir() / name / "targets").frames.size(), 3u) << targets.err;
  const Result limit = run(env, std::string(kLiveCalibrate) + " --max-views 2 --views-out " + name +
                                    "/limit --out " + name + "/l.yaml");
  EXPECT_EQ(read_sequence(work_dir() / name / "limit").frames.size(), 2u) << limit.err;
}

// SIGTERM ends a live calibration cleanly: the views kept so far are saved and calibrated.
TEST(LiveCalibration, SigtermStopsCleanlyAndCalibratesTheViewsKept) {
  if (!fs::exists(stereo_fixture() / "r")) GTEST_SKIP() << "no cli_stereo fixture";
  const std::string name = out_dir();
  const std::string env = emulated_board_views(name);
  const std::string command =
      "cd " + work_dir().string() + " && (env LD_PRELOAD=" + OMNI3D_EMU_LIB + " " + env + " " +
      OMNI3D_BINARY_DIR + "/apps/omni3d " + kLiveCalibrate + " --views-out " + name +
      "/views --out " + name + "/c.yaml >" + name + "/out.txt 2>&1 & pid=$!; " +
      "for i in $(seq 300); do grep -q 'views kept 3' " + name +
      "/out.txt 2>/dev/null && break; sleep 0.1; done; kill -TERM $pid; wait $pid)";
  const int status = std::system(command.c_str());
  const std::string out = read_text_file(work_dir() / name / "out.txt");
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << out;
  EXPECT_GE(read_sequence(work_dir() / name / "views").frames.size(), 3u) << out;
  EXPECT_TRUE(fs::exists(work_dir() / name / "c.yaml")) << out;
}

// The text of a calibration file before its list of images (their paths differ between runs).
std::string parameters_of(const fs::path& calib_yaml) {
  const std::string text = read_text_file(calib_yaml);
  return text.substr(0, text.find("images_used:"));
}

// A sequence replayed at its recorded rate (2 s a frame) through the live view selection: the
// replay takes the recorded time at least, keeps distinct views of the sequence (a view the
// detector was too slow for is dropped), and when it kept all six, its calibration is that of
// `--sequence` without --realtime.
TEST(LiveCalibration, RealtimeReplayOfASequenceKeepsItsViewsAndGivesItsCalibration) {
  if (!fs::exists(stereo_fixture() / "r")) GTEST_SKIP() << "no cli_stereo fixture";
  const std::string name = out_dir();
  {
    SequenceWriter views(work_dir() / name / "seq", /*stereo=*/false);
    std::int64_t t_ns = 1'000'000'000;
    for (const char* camera : {"cam0", "cam1"}) {
      for (const SequenceFrame& f : read_sequence(stereo_fixture() / "r").frames) {
        views.add(t_ns += 2'000'000'000, read_image(camera == std::string("cam0") ? f.low : f.high),
                  cv::Mat(), ImageBits::k16);
      }
    }
  }
  const std::string calibrate = "calibrate --sequence " + name + "/seq --board 9x6 --square 0.04";
  const auto start = std::chrono::steady_clock::now();
  const Result paced =
      run("", calibrate + " --realtime --views-out " + name + "/views --out " + name + "/rt.yaml",
          false);
  const double paced_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(paced.exit_code, 0) << paced.err;
  EXPECT_GE(paced_s, 10.0) << "the replay did not wait for the recorded times";
  const Sequence kept = read_sequence(work_dir() / name / "views");
  const Sequence all_views = read_sequence(work_dir() / name / "seq");
  for (const SequenceFrame& f : kept.frames) {
    const auto same_time = [&](const SequenceFrame& g) { return g.t_ns == f.t_ns; };
    const auto original = std::find_if(all_views.frames.begin(), all_views.frames.end(), same_time);
    ASSERT_NE(original, all_views.frames.end()) << f.low;
    EXPECT_EQ(cv::norm(read_image(f.low), read_image(original->low), cv::NORM_L1), 0.0) << f.low;
  }
  if (kept.frames.size() == all_views.frames.size()) {
    const Result all = run("", calibrate + " --out " + name + "/all.yaml", false);
    ASSERT_EQ(all.exit_code, 0) << all.err;
    EXPECT_EQ(parameters_of(work_dir() / name / "rt.yaml"),
              parameters_of(work_dir() / name / "all.yaml"));
  }
}

// A stereo sequence replayed at its recorded rate (2 s a pair) through stereo-calibrate: the
// replay takes the recorded time at least, counts the pairs it dropped, and when it dropped none,
// its rig is that of `--sequence` without --realtime, byte for byte.
TEST(Replay, RealtimeStereoCalibrationDetectsThePairsAsTheyComeAndGivesTheSameRig) {
  if (!fs::exists(stereo_fixture() / "r")) GTEST_SKIP() << "no cli_stereo fixture";
  const std::string name = out_dir();
  const std::vector<SequenceFrame> fixture = read_sequence(stereo_fixture() / "r").frames;
  {
    SequenceWriter pairs(work_dir() / name / "seq", /*stereo=*/true);
    std::int64_t t_ns = 1'000'000'000;
    for (const SequenceFrame& f : fixture) {
      pairs.add(t_ns += 2'000'000'000, read_image(f.low), read_image(f.high), ImageBits::k16);
    }
  }
  const std::string calib = (stereo_fixture() / "calib_512.yaml").string();
  const std::string stereo = "stereo-calibrate --sequence " + name + "/seq --board 9x6 " +
                             "--square 0.04 --calib-low " + calib + " --calib-high " + calib;
  const auto start = std::chrono::steady_clock::now();
  const Result paced = run("", stereo + " --realtime --out " + name + "/rt.yaml", false);
  const double paced_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(paced.exit_code, 0) << paced.err;
  EXPECT_GE(paced_s, 2.0 * static_cast<double>(fixture.size() - 1))
      << "the replay did not wait for the recorded times";
  const std::string counted = "realtime: ";
  const size_t at = paced.out.find(counted);
  ASSERT_NE(at, std::string::npos) << paced.out;
  const int late = std::stoi(paced.out.substr(at + counted.size()));
  EXPECT_NE(paced.out.find(" of " + std::to_string(fixture.size()) + " pairs late"),
            std::string::npos)
      << paced.out;
  if (late == 0) {
    const Result all = run("", stereo + " --out " + name + "/all.yaml", false);
    ASSERT_EQ(all.exit_code, 0) << all.err;
    EXPECT_EQ(read_text_file(work_dir() / name / "rt.yaml"),
              read_text_file(work_dir() / name / "all.yaml"));
  }
  const Result images =
      run("", "stereo-calibrate --low " + fixture[0].low.string() + " --high " +
                  fixture[0].high.string() + " --realtime --board 9x6 --square 0.04 --out " + name +
                  "/x.yaml");
  EXPECT_EQ(images.exit_code, 2);
  EXPECT_NE(images.err.find("--realtime: replays a --sequence only"), std::string::npos)
      << images.err;
  EXPECT_FALSE(fs::exists(work_dir() / name / "x.yaml"));
}

TEST(LiveCalibration, BadFlagsAndAMissingDeviceAreNamedAndWriteNothing) {
  const std::string name = out_dir();
  fs::create_directories(work_dir() / name);
  const std::string board = " --board 9x6 --square 0.04 --out " + name + "/c.yaml";
  struct Case {
    std::string args, message;
    int exit_code;
  };
  const std::vector<Case> cases = {
      {"calibrate --live" + board, "--live: needs --device DEV", 2},
      {"calibrate --device /dev/video-emu0 --images x.png" + board, "requires --live", 2},
      {"calibrate --live --device /dev/video-emu0 --images x.png" + board,
       "--live: give --live or --images/--sequence/--corners", 2},
      {"calibrate --live --device /dev/video-missing9 --views-out " + name + "/v" + board,
       "device error: /dev/video-missing9: ", 5},
      {"calibrate --sequence s --realtime --live --device d" + board, "excludes", 2},
      {"calibrate --images x.png --realtime" + board, "--realtime: replays a --sequence only", 2},
      {"calibrate --images x.png --views-out " + name + "/v" + board,
       "only with --live or --realtime", 2},
  };
  for (const Case& c : cases) {
    const Result r = run("", c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(work_dir() / name / "c.yaml")) << c.args;
    EXPECT_FALSE(fs::exists(work_dir() / name / "v")) << c.args;
  }
}

}  // namespace
}  // namespace omni3d
