// `omni3d capture` and `omni3d devices` through the real V4L2 code path, against the emulated
// devices of v4l2_emu.cpp (LD_PRELOAD): synthetic and rendered frames, every fault, a signal.
// The real-device test runs where two /dev/video* capture nodes exist and is skipped otherwise.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "capture_cli.h"
#include "omni3d/capture/v4l2_device.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/sequence.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;

nlohmann::json capture_json(const std::string& seq) {
  return nlohmann::json::parse(read_text_file(work_dir() / seq / "capture.json"));
}

// The emulator's synthetic frame k: pixel (x, y) = (k + x + 2y) mod 256, 32 frames a cycle.
cv::Mat synthetic(int k, int width, int height) {
  cv::Mat image(height, width, CV_8U);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x)
      image.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>((k % 32 + x + 2 * y) & 255);
  }
  return image;
}

double mean_abs_difference(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_L1) / static_cast<double>(a.total());
}

const char* kArgs = "capture --low /dev/video-emu0 --high /dev/video-emu1 --quiet --format GREY";

TEST(Capture, PairsTheTwoStreamsAndRecordsTheirSkew) {
  const std::string seq = out_dir();
  const Result r =
      run("OMNI3D_EMU1_OFFSET_US=3000", std::string(kArgs) + " --frames 12 --out " + seq);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Sequence s = read_sequence(work_dir() / seq);
  ASSERT_EQ(s.frames.size(), 12u);
  const nlohmann::json c = capture_json(seq);
  EXPECT_EQ(c["pairs_written"], 12);
  EXPECT_EQ(c["cameras"][0]["frames_lost"], 0);
  EXPECT_EQ(c["cameras"][0]["timestamps"], "monotonic");
  EXPECT_NEAR(c["skew_ms"]["max_abs"].get<double>(), 3.0, 1e-3);
  for (size_t i = 0; i < s.frames.size(); ++i) {
    const nlohmann::json& pair = c["pairs"][i];
    EXPECT_EQ(pair["t_ns"].get<std::int64_t>(), s.frames[i].t_ns);
    EXPECT_EQ(pair["skew_ns"], 3'000'000);
    const cv::Mat low = read_image(s.frames[i].low);
    const int k = low.at<std::uint8_t>(0, 0);  // the frame of the emulator's cycle
    EXPECT_EQ(mean_abs_difference(low, synthetic(k, 640, 480)), 0.0) << i;
    EXPECT_EQ(mean_abs_difference(read_image(s.frames[i].high), synthetic(k, 640, 480)), 0.0) << i;
    if (i > 0) {
      EXPECT_EQ(k, (read_image(s.frames[i - 1].low).at<std::uint8_t>(0, 0) + 1) % 32);
    }
  }
}

TEST(Capture, DecodesYuyvExactlyAndMjpgClosely) {
  for (const std::string format : {"YUYV", "MJPG"}) {
    const std::string seq = out_dir() + format;
    fs::remove_all(work_dir() / seq);
    const Result r = run("",
                         "capture --low /dev/video-emu0 --high /dev/video-emu1 --quiet --frames 3 "
                         "--size 1280x1024 --format " +
                             format + " --out " + seq);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Sequence s = read_sequence(work_dir() / seq);
    ASSERT_EQ(s.frames.size(), 3u);
    const cv::Mat low = read_image(s.frames[0].low);
    const double difference =
        mean_abs_difference(low, synthetic(low.at<std::uint8_t>(0, 0), 1280, 1024));
    if (format == "YUYV") {
      EXPECT_EQ(difference, 0.0);
    } else {
      EXPECT_LT(difference, 2.0);
    }
  }
}

double baseline_m(const fs::path& rig_yaml) {
  const std::string text = read_text_file(rig_yaml);
  const size_t at = text.find("\nbaseline_m: ");
  return at == std::string::npos ? -1.0 : std::stod(text.substr(at + 13));
}

// A rendered sequence played through the two emulated cameras comes back with the same images.
TEST(Capture, RoundTripOfARenderedSequenceGivesTheSameImages) {
  const fs::path render = fs::path(OMNI3D_BINARY_DIR) / "test_out" / "cli_stereo" / "r";
  if (!fs::exists(render / "cam0" / "data.csv")) GTEST_SKIP() << "no render at " << render;
  const Sequence rendered = read_sequence(render);
  // The cameras are 8 bit: the render's 16-bit images as the emulator reads them.
  auto rendered_image = [](const fs::path& file) {
    return cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  };
  const std::string seq = out_dir();
  const std::string env = "OMNI3D_EMU0_FRAMES=" + (render / "cam0" / "data").string() +
                          " OMNI3D_EMU1_FRAMES=" + (render / "cam1" / "data").string();
  const Result r = run(env, std::string(kArgs) + " --size 512x512 --frames 6 --out " + seq);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Sequence s = read_sequence(work_dir() / seq);
  ASSERT_EQ(s.frames.size(), 6u);
  for (size_t i = 0; i < s.frames.size(); ++i) {
    // The pair shows one rendered frame in both images, and the next pair the next frame.
    const cv::Mat low = read_image(s.frames[i].low), high = read_image(s.frames[i].high);
    size_t k = rendered.frames.size();
    for (size_t j = 0; j < rendered.frames.size(); ++j) {
      if (mean_abs_difference(low, rendered_image(rendered.frames[j].low)) == 0.0) k = j;
    }
    ASSERT_LT(k, rendered.frames.size()) << "captured pair " << i << " is no rendered image";
    EXPECT_EQ(mean_abs_difference(high, rendered_image(rendered.frames[k].high)), 0.0) << i;
    if (i > 0) {
      EXPECT_EQ(
          mean_abs_difference(
              read_image(s.frames[i - 1].low),
              rendered_image(
                  rendered.frames[(k + rendered.frames.size() - 1) % rendered.frames.size()].low)),
          0.0);
    }
  }
  // The estimator on the capture gives the result it gives on the render as the 8-bit cameras
  // see it (the render itself is 16 bit: its own calibration, stereo_calib_fixture.yaml, differs by
  // a few micrometres), although the capture holds each view twice.
  const std::string render_8bit = seq + "_render_8bit";
  fs::remove_all(work_dir() / render_8bit);
  {
    SequenceWriter eight_bit(work_dir() / render_8bit, true);
    for (const SequenceFrame& f : rendered.frames) {
      eight_bit.add(f.t_ns, rendered_image(f.low), rendered_image(f.high));
    }
  }
  const fs::path fixture = render.parent_path();
  for (const std::string& input : {seq, render_8bit}) {
    const Result calib =
        run("",
            "stereo-calibrate --sequence " + input + " --board 9x6 --square 0.04 --calib-low " +
                (fixture / "calib_512.yaml").string() + " --calib-high " +
                (fixture / "calib_512.yaml").string() + " --out " + input + "_stereo_calib.yaml",
            false);
    ASSERT_EQ(calib.exit_code, 0) << calib.err;
  }
  EXPECT_NEAR(baseline_m(work_dir() / (seq + "_stereo_calib.yaml")),
              baseline_m(work_dir() / (render_8bit + "_stereo_calib.yaml")), 1e-9);
}

// The index in `rendered` of the frame whose low image equals `low` pixel for pixel, or -1.
int rendered_index(const cv::Mat& low, const std::vector<cv::Mat>& rendered) {
  for (size_t j = 0; j < rendered.size(); ++j) {
    if (mean_abs_difference(low, rendered[j]) == 0.0) return static_cast<int>(j);
  }
  return -1;
}

// Issue 11's round trip: a render played through the emulated cameras and captured, then SLAM
// on the capture and on the render: the same trajectory. The render is 8 bit, so the 8-bit
// cameras carry its pixels exactly; its mirror masks are removed so that both SLAM runs find the
// mirror disc the same way, from the images (a capture has no mask file).
TEST(Capture, RoundTripThroughSlamGivesTheRendersTrajectory) {
  const fs::path fixture = stereo_fixture();
  if (!fs::exists(fixture / "stereo_calib_fixture.yaml")) GTEST_SKIP() << "no cli_stereo fixture";
  const std::string name = out_dir();
  const fs::path dir = work_dir() / name;
  const Result render = render_drive(name);
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const Sequence rendered = read_sequence(dir / "render");
  const int m = static_cast<int>(rendered.frames.size());
  ASSERT_GE(m, 5);
  std::vector<cv::Mat> lows, highs;
  for (const SequenceFrame& f : rendered.frames) {
    lows.push_back(read_image(f.low));
    highs.push_back(read_image(f.high));
  }
  // The emulated cameras loop over the render from wherever the clock is: three cycles hold a
  // whole one from frame 0, which is cut out into a sequence of its own (the capture's times).
  const Result captured = run("OMNI3D_EMU0_FRAMES=" + (dir / "render/cam0/data").string() +
                                  " OMNI3D_EMU1_FRAMES=" + (dir / "render/cam1/data").string(),
                              std::string(kArgs) + " --size 512x512 --fps 15 --frames " +
                                  std::to_string(3 * m) + " --out " + name + "/capture");
  ASSERT_EQ(captured.exit_code, 0) << captured.err;
  const Sequence capture = read_sequence(dir / "capture");
  std::vector<int> index;
  for (const SequenceFrame& f : capture.frames) {
    index.push_back(rendered_index(read_image(f.low), lows));
    ASSERT_GE(index.back(), 0) << f.low << " is no rendered image";
    EXPECT_EQ(mean_abs_difference(read_image(f.high), highs[index.back()]), 0.0) << f.high;
  }
  size_t start = 0;
  while (start + m <= index.size() &&
         !(index[start] == 0 && index[start + m - 1] == m - 1 &&
           std::is_sorted(index.begin() + start, index.begin() + start + m))) {
    ++start;
  }
  ASSERT_LE(start + m, index.size()) << "no whole cycle of the render in the capture";
  {
    SequenceWriter one_pass(dir / "one_pass", true);
    for (int k = 0; k < m; ++k) {
      const SequenceFrame& f = capture.frames[start + k];
      one_pass.add(f.t_ns, read_image(f.low), read_image(f.high));
    }
  }
  // Vision alone on both: the capture has no odometry.tum (the render's would be its prior).
  for (const std::string seq : {"render", "one_pass"}) {
    const Result slam = run("",
                            "slam " + name + "/" + seq + " --stereo-calib " +
                                (fixture / "stereo_calib_fixture.yaml").string() +
                                " --max-features 800 --no-odometry --out " + name + "/slam_" + seq,
                            false);
    ASSERT_EQ(slam.exit_code, 0) << slam.err;
  }
  const std::vector<std::string> from_render = poses_of(dir / "slam_render" / "trajectory.tum");
  EXPECT_EQ(from_render.size(), static_cast<size_t>(m));
  EXPECT_EQ(poses_of(dir / "slam_one_pass" / "trajectory.tum"), from_render);
}

void expect_device_error(const Result& r, const std::string& device, const std::string& what) {
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("device error: " + device + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

TEST(CaptureFaults, AMissingOrBusyDeviceIsNamedAndNothingIsWritten) {
  const std::string seq = out_dir();
  expect_device_error(run("",
                          "capture --low /dev/video-missing9 --high /dev/video-emu1 --frames 2 "
                          "--out " +
                              seq),
                      "/dev/video-missing9", "no such device");
  expect_device_error(run("OMNI3D_EMU1_FAIL=busy", std::string(kArgs) + " --frames 2 --out " + seq),
                      "/dev/video-emu1", "device busy");
  EXPECT_FALSE(fs::exists(work_dir() / seq));
}

TEST(CaptureFaults, AFormatSizeOrRateTheDeviceDoesNotOfferIsNamed) {
  const std::string seq = out_dir();
  expect_device_error(run("", std::string(kArgs) + " --frames 2 --size 320x200 --out " + seq),
                      "/dev/video-emu0", "does not offer GREY 320x200; it offers GREY 640x480");
  expect_device_error(
      run("OMNI3D_EMU0_FAIL=einval", std::string(kArgs) + " --frames 2 --out " + seq),
      "/dev/video-emu0", "does not offer GREY 640x480");
  expect_device_error(run("", std::string(kArgs) + " --frames 2 --fps 60 --out " + seq),
                      "/dev/video-emu0", "does not offer 60");
}

// Unplugged or stalled mid-stream: the error names the device; what was written reads back.
TEST(CaptureFaults, AnUnplugOrAStallMidStreamKeepsWhatWasWritten) {
  for (const std::string fault : {"enodev@15", "stall@15"}) {
    const std::string seq = out_dir() + fault.substr(0, 5);
    fs::remove_all(work_dir() / seq);
    const Result r = run("OMNI3D_EMU1_FAIL=" + fault,
                         std::string(kArgs) + " --frames 100 --stall 300 --out " + seq);
    expect_device_error(r, "/dev/video-emu1", fault[0] == 'e' ? "device unplugged" : "stalled");
    const Sequence s = read_sequence(work_dir() / seq);
    EXPECT_GE(s.frames.size(), 1u);  // pairs still being paired or queued when it failed are lost
    EXPECT_LE(s.frames.size(), 15u);
    const nlohmann::json c = capture_json(seq);
    EXPECT_EQ(c["pairs_written"].get<size_t>(), s.frames.size());
    EXPECT_NE(c["stopped_by"].get<std::string>().find("/dev/video-emu1"), std::string::npos);
    for (const SequenceFrame& f : s.frames) EXPECT_EQ(read_image(f.high).cols, 640);
  }
}

// A full disk (a file size limit: data.csv cannot grow past 2 KiB): a clear error, a non-zero
// exit, and every listed pair complete.
TEST(CaptureFaults, AFullDiskStopsWithEveryListedPairComplete) {
  const std::string seq = out_dir();
  const std::string command =
      "bash -c 'trap \"\" XFSZ; ulimit -f 2; exec env LD_PRELOAD=" + std::string(OMNI3D_EMU_LIB) +
      " OMNI3D_EMU_SIZES=64x48 OMNI3D_EMU_FPS=120 " + OMNI3D_BINARY_DIR + "/apps/omni3d " + kArgs +
      " --size 64x48 --fps 120 --frames 300 --out " + seq + "'";
  const std::string full = "cd " + work_dir().string() + " && " + command + " 2>" + seq + ".err";
  const int status = std::system(full.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 0);
  const std::string err = read_text_file(work_dir() / (seq + ".err"));
  EXPECT_NE(err.find("write failed"), std::string::npos) << err;
  const Sequence s = read_sequence(work_dir() / seq);
  EXPECT_GT(s.frames.size(), 10u);
  EXPECT_LT(s.frames.size(), 300u);
  for (const SequenceFrame& f : s.frames) EXPECT_EQ(read_image(f.low).cols, 64);
}

TEST(Capture, SigintStopsCleanly) {
  const std::string seq = out_dir();
  const std::string command = "cd " + work_dir().string() +
                              " && (env LD_PRELOAD=" + OMNI3D_EMU_LIB + " " + OMNI3D_BINARY_DIR +
                              "/apps/omni3d " + kArgs + " --out " + seq + " >" + seq +
                              ".out 2>&1 & pid=$!; " +
                              // signal once it is capturing (before, SIGINT is still ignored:
                              // a background job of a non-interactive shell starts so)
                              "for i in $(seq 300); do [ $(wc -l < " + seq +
                              "/cam0/data.csv 2>/dev/null || echo 0) -gt 6 ] && break; sleep 0.1; "
                              "done; kill -INT $pid; wait $pid)";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_text_file(work_dir() / (seq + ".out"));
  EXPECT_EQ(capture_json(seq)["stopped_by"], "signal");
  EXPECT_GT(read_sequence(work_dir() / seq).frames.size(), 5u);
}

// Bad flags and outputs are refused (exit 2) before any device is opened: with every device
// missing, the flag is what the message names.
TEST(CaptureFlags, MalformedFlagsAreRefusedBeforeAnyDeviceIsOpened) {
  const std::string devices = "capture --low /dev/video-missing8 --high /dev/video-missing9 ";
  const std::string seq = out_dir();
  const std::pair<std::string, std::string> cases[] = {
      {"--size 640-480 --out " + seq, "--size"},
      {"--format RGB3 --out " + seq, "--format"},
      {"--fps 0 --out " + seq, "--fps"},
      {"--fps nan --out " + seq, "--fps"},
      {"--max-skew nan --out " + seq, "--max-skew"},
      {"--frames 0 --out " + seq, "--frames"},
      {"--frames 3 --duration 1 --out " + seq, "--frames"},
      {"--out .", "--out"},
  };
  for (const auto& [flags, named] : cases) {
    const Result r = run("", devices + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << flags << ": " << r.err;
    EXPECT_EQ(r.err.find("video-missing"), std::string::npos) << flags << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(work_dir() / seq));
}

// A rerun replaces a previous capture as a whole (it holds omni3d's marker); a folder omni3d did
// not write is refused and left as it was.
TEST(Capture, ARerunReplacesThePreviousCaptureButNotAForeignFolder) {
  const std::string seq = out_dir();
  for (const char* frames : {"5", "3"}) {
    const Result r = run("", std::string(kArgs) + " --frames " + frames + " --out " + seq);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(read_sequence(work_dir() / seq).frames.size(), 3u);
  const fs::path foreign = work_dir() / (seq + "_foreign");
  fs::remove_all(foreign);
  fs::create_directories(foreign);
  std::ofstream(foreign / "notes.txt") << "mine";
  const Result r = run("", std::string(kArgs) + " --frames 3 --out " + seq + "_foreign");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(read_text_file(foreign / "notes.txt"), "mine");
  EXPECT_FALSE(fs::exists(foreign / "cam0"));
}

TEST(Devices, ListsFormatsSizesAndRates) {
  const Result r = run("", "devices /dev/video-emu0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("/dev/video-emu0: Emulated camera 0 (omni3d-emu, emu:0)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("  YUYV 1280x1024 @ 30 15 fps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  MJPG 640x480 @ 30 15 fps"), std::string::npos) << r.out;
  const Result busy = run("OMNI3D_EMU0_FAIL=busy", "devices /dev/video-emu0");
  expect_device_error(busy, "/dev/video-emu0", "could not be queried");
}

// Real cameras: where two capture devices exist, five pairs from the first two.
TEST(RealDevices, CaptureFromTheFirstTwoCaptureDevices) {
  std::vector<std::string> cameras;
  for (const std::string& node : capture::list_video_nodes()) {
    try {
      if (capture::query_device(node).can_capture) cameras.push_back(node);
    } catch (const capture::DeviceError&) {
    }
  }
  if (cameras.size() < 2) GTEST_SKIP() << "fewer than two V4L2 capture devices on this machine";
  const std::string seq = out_dir();
  const Result r = run("",
                       "capture --quiet --frames 5 --max-skew 1000 --low " + cameras[0] +
                           " --high " + cameras[1] + " --out " + seq,
                       false);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_sequence(work_dir() / seq).frames.size(), 5u);
}

}  // namespace
}  // namespace omni3d
