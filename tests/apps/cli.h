#pragma once
// Runs the built `omni3d` through the shell, as a user would, for the tests of the command line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace omni3d::test_support {

struct CliResult {
  int status = -1;  // the exit status; -1 when killed by a signal
  std::string out, err;
};

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every name in `folder` and below, sorted, without the per-test stdout/stderr files (what a
// refused command must leave as it was).
inline std::vector<std::string> tree(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
    const std::string name = std::filesystem::relative(entry.path(), folder).string();
    if (name.find(".stdout.txt") == std::string::npos &&
        name.find(".stderr.txt") == std::string::npos) {
      names.push_back(name);
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

// `omni3d ARGS` run in `cwd` (after the shell words `prefix`, e.g. "HOME=/x"); its output goes to
// files in `cwd` named after the running test (ctest may run the tests in parallel).
inline CliResult run_omni3d(const std::filesystem::path& cwd, const std::string& args,
                            const std::string& prefix = "") {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::filesystem::path out = cwd / (name + ".stdout.txt"),
                              err = cwd / (name + ".stderr.txt");
  const std::string command = "cd '" + cwd.string() + "' && " + prefix + " " + OMNI3D_BINARY_DIR +
                              "/apps/omni3d " + args + " >'" + out.string() + "' 2>'" +
                              err.string() + "'";
  const int status = std::system(command.c_str());
  CliResult result{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

// A fresh, empty folder for the running test: OMNI3D_BINARY_DIR/test_out/SUITE/TEST (ctest may run
// the tests of one suite in parallel, each in its own folder).
inline std::filesystem::path fresh_test_folder(const std::string& suite) {
  const std::filesystem::path dir = std::filesystem::path(OMNI3D_BINARY_DIR) / "test_out" / suite /
                                    ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The folder of the cli_stereo fixture's inputs (make_inputs.sh): r/ (three rendered pairs of a
// 512 x 512 rig), design_512.yaml, poses_3.yaml, calib_512.yaml, stereo_calib_fixture.yaml.
inline const std::filesystem::path& cli_stereo_inputs() {
  static const std::filesystem::path d =
      std::filesystem::path(OMNI3D_BINARY_DIR) / "test_out" / "cli_stereo";
  return d;
}

// Frame `index` of `sensor` ("low": cam0, "high": cam1) in the fixture's render `folder` (r, r8):
// poses_3.yaml runs at 1 frame per second, so frame i is at t_ns = i * 10^9 (io/SEQUENCE.md).
inline std::string rendered_frame(const std::string& folder, int index, const std::string& sensor) {
  return folder + "/cam" + (sensor == "high" ? "1" : "0") + "/data/" + std::to_string(index) +
         (index ? "000000000" : "") + ".png";
}

// Makes the inputs unless ctest's fixture cli_stereo.inputs already did (a test binary run
// directly). For SetUpTestSuite.
inline void make_cli_stereo_inputs() {
  if (std::filesystem::exists(cli_stereo_inputs() / "stereo_calib_fixture.yaml") &&
      std::filesystem::exists(cli_stereo_inputs() / "r8" / "truth.json")) {
    return;
  }
  const std::string command = std::string("sh ") + OMNI3D_SOURCE_DIR +
                              "/tests/apps/make_inputs.sh " + OMNI3D_BINARY_DIR + "/apps/omni3d " +
                              OMNI3D_SOURCE_DIR + " " + cli_stereo_inputs().string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

// Runs `omni3d ARGS` in `dir` with a fresh tmpfs mounted at dir/mnt (mount options `options`),
// after the shell commands `setup`; stderr ends with "left: " and what mnt then holds (the mount
// ends with the command). nullopt when mounting is not allowed here.
inline std::optional<CliResult> with_tmpfs(const std::filesystem::path& dir,
                                           const std::string& options, const std::string& setup,
                                           const std::string& args) {
  std::filesystem::create_directories(dir / "mnt");
  const std::string probe = "unshare -m sh -c 'mount -t tmpfs -o size=64k tmpfs " +
                            (dir / "mnt").string() + "' 2>/dev/null";
  if (std::system(probe.c_str()) != 0) return std::nullopt;
  const std::string script =
      "mount -t tmpfs -o " + options + " tmpfs mnt && " + setup +
      " && { \"$0\" \"$@\"; s=$?; echo \"left: $(ls -A mnt | tr \"\\n\" \" \")\" >&2;"
      " exit $s; }";
  return test_support::run_omni3d(dir, args, "unshare -m sh -c '" + script + "'");
}

}  // namespace omni3d::test_support
