#pragma once
// What the command-line tests of capture/ and of the live modes share: the omni3d binary run in a
// folder of its own, with the emulated V4L2 devices (v4l2_emu.cpp) preloaded or not.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "omni3d/io/atomic_file.h"

namespace omni3d {
namespace fs = std::filesystem;

inline fs::path work_dir() {
  const fs::path dir = fs::path(OMNI3D_BINARY_DIR) / "test_out" / "capture";
  fs::create_directories(dir);
  return dir;
}

inline std::string test_name() {
  return ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

struct Result {
  int exit_code;
  std::string out, err;
};

// Runs `ENV omni3d ARGS` (with the emulator preloaded) in work_dir().
inline Result run(const std::string& env, const std::string& args, bool preload = true) {
  const fs::path out = work_dir() / (test_name() + ".stdout"),
                 err = work_dir() / (test_name() + ".stderr");
  const std::string command = "cd " + work_dir().string() + " && env " +
                              (preload ? std::string("LD_PRELOAD=") + OMNI3D_EMU_LIB + " " : "") +
                              env + " " + OMNI3D_BINARY_DIR + "/apps/omni3d " + args + " >" +
                              out.string() + " 2>" + err.string();
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text_file(out), read_text_file(err)};
}

// A fresh output folder named after the test.
inline std::string out_dir() {
  fs::remove_all(work_dir() / test_name());
  return test_name();
}

// The poses of a TUM file without their times ("tx ty tz qx qy qz qw" a line).
inline std::vector<std::string> poses_of(const fs::path& tum) {
  std::vector<std::string> poses;
  std::istringstream lines(read_text_file(tum));
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    poses.push_back(line.substr(line.find(' ') + 1));
  }
  return poses;
}

inline fs::path stereo_fixture() { return fs::path(OMNI3D_BINARY_DIR) / "test_out" / "cli_stereo"; }

// Six 8-bit frames, 1 s and 0.5 m apart along the building front, rendered with the cli_stereo
// fixture's 512 x 512 rig into work_dir()/name/render. The mirror masks are removed, so that SLAM
// finds the mirror discs from the images, as it does on a capture (which has no mask file).
inline Result render_drive(const std::string& name) {
  const fs::path dir = work_dir() / name;
  fs::create_directories(dir);
  std::ofstream(dir / "drive.yaml") << "kind: spline\nframe_rate: 1\nspeed: 0.5\nheight: 0.8\n"
                                       "waypoints: [[0, 0], [2.5, 0.1]]\n";
  const Result render =
      run("",
          "render " + std::string(OMNI3D_SOURCE_DIR) + "/scenes/building_front.yaml --design " +
              (stereo_fixture() / "design_512.yaml").string() + " --trajectory " + name +
              "/drive.yaml --bits 8 --spp-axis 1 --quiet --out " + name + "/render",
          false);
  fs::remove(dir / "render" / "mask_low.png");
  fs::remove(dir / "render" / "mask_high.png");
  return render;
}

}  // namespace omni3d
