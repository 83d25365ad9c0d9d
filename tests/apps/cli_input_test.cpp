// Issue 22's low items through the real binary: inputs that passed without a word, and messages
// that did not say what omni3d says. Each bad input is exit 2 with one sentence naming the file,
// line and key (or the flag) and writes nothing; a stereo calibration that no real rig gives is
// exit 3. Inputs: the renders of the cli_stereo fixture (make_inputs.sh), 512 x 512 pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "cli.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using test_support::CliResult;

const fs::path& inputs() { return test_support::cli_stereo_inputs(); }

std::string frame(int index, const std::string& sensor) {
  return (inputs() / test_support::rendered_frame("r", index, sensor)).string();
}

std::string images(const std::string& sensor, const std::vector<int>& order = {0, 1, 2}) {
  std::string list;
  for (const int i : order) list += " " + frame(i, sensor);
  return list;
}

std::string calib() { return (inputs() / "calib_512.yaml").string(); }
std::string rig() { return (inputs() / "stereo_calib_fixture.yaml").string(); }

using test_support::tree;

class CliInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test_support::make_cli_stereo_inputs(); }

  void SetUp() override { dir_ = test_support::fresh_test_folder("cli_input"); }

  CliResult omni3d(const std::string& args, const std::string& prefix = "") const {
    return test_support::run_omni3d(dir_, args, prefix);
  }

  // `name` in the test's folder holding `text`; its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }

  // Exit status `status`, `lines` lines on stderr holding `part`, and the folder as it was.
  void expect_refused(const std::string& args, const std::string& part, int lines = 1,
                      int status = 2) const {
    SCOPED_TRACE(args);
    const std::vector<std::string> before = tree(dir_);
    const CliResult r = omni3d(args);
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), lines) << r.err;
    EXPECT_EQ(tree(dir_), before);
  }

  fs::path dir_;
};

// A folder of images gives every format that read_image reads (.pgm, .ppm, .bmp were left out:
// "the folder holds no images"). The last one is a PGM of maxval 0, refused by name.
TEST_F(CliInput, AnImageFolderGivesEveryFormatThatAFileWould) {
  fs::create_directories(dir_ / "views");
  const cv::Mat image = read_image(frame(0, "low"));
  write_image(dir_ / "views" / "a.ppm", image, ImageBits::k8);
  write_image(dir_ / "views" / "b.bmp", image, ImageBits::k8);
  write("views/c.pgm", "P5\n512 512\n0\n" + std::string(512 * 512, '\0'));
  write("views/notes.txt", "not an image\n");
  expect_refused("calibrate --images views --board 9x6 --square 0.04 --out c.yaml",
                 "views/c.pgm: cannot read image: PNM maxval 0 (it must be 1 to 65535)");
}

// CALIB.yaml's image_width / image_height are compared with the images it is used with.
TEST_F(CliInput, ACalibrationOfOtherImagesIsRefused) {
  const std::string calib_text = test_support::read_text(calib());
  const std::string wide =
      write("wide.yaml", calib_text + "image_width: 1024\nimage_height: 512\n");
  const std::string huge = write("huge.yaml", calib_text + "image_width: 100000\n");
  const std::string pairs = " --low" + images("low") + " --high" + images("high") +
                            " --board 9x6 --square 0.04 --out stereo_calib.yaml";
  expect_refused("stereo-calibrate --calib-low " + wide + " --calib-high " + calib() + pairs,
                 "wide.yaml:8: image_width: is 1024, but " + frame(0, "low") +
                     " is 512 x 512 pixels: a calibration of other images");
  expect_refused("stereo-calibrate --calib-low " + calib() + " --calib-high " + huge + pairs,
                 "huge.yaml:8: image_width: must be in [1, 16384], got 100000");
  expect_refused("slam " + (inputs() / "r").string() + " --stereo-calib " + rig() +
                     " --calib-high " + wide + " --out s",
                 "wide.yaml:8: image_width: is 1024, but " + frame(0, "high") + " is 512 x 512");
  // The file's own size passes.
  const std::string same = write("same.yaml", calib_text + "image_width: 512\nimage_height: 512\n");
  const CliResult ok =
      omni3d("stereo-calibrate --calib-low " + same + " --calib-high " + same + pairs);
  EXPECT_EQ(ok.status, 0) << ok.err;
}

// Finite values that no real sensor has are refused when the file is read (docs/LIMITS.md).
TEST_F(CliInput, ImplausibleCalibrationAndRigValuesAreRefused) {
  const std::string calib_text = test_support::read_text(calib());
  std::string k1 = calib_text + "k: [1e300, 0, 0, 0, 0]\n";
  expect_refused("stereo-calibrate --calib-low " + write("k1.yaml", k1) + " --calib-high " +
                     calib() + " --low" + images("low") + " --high" + images("high") +
                     " --board 9x6 --square 0.04 --out stereo_calib.yaml",
                 "k1.yaml:8: k: k1 is 1.0000000000000001e+300, beyond the plausible bound of 100 "
                 "(docs/LIMITS.md): no real sensor's calibration");
  std::string rig_text = test_support::read_text(rig());
  const size_t u0 = rig_text.find("u0: ");
  rig_text.replace(u0, rig_text.find('\n', u0) - u0, "u0: 1e9");
  const std::string epipolar =
      " --low " + frame(0, "low") + " --high " + frame(0, "high") + " --pixels 300,200 --out e";
  expect_refused(
      "epipolar --stereo-calib " + write("pp.yaml", rig_text) + epipolar,
      "pp.yaml:" + std::to_string(1 + std::count(rig_text.begin(), rig_text.begin() + u0, '\n')) +
          ": low.u0: u0 is 1000000000, beyond the plausible bound of 65536");
  std::string far = test_support::read_text(rig());
  const size_t t = far.find("translation_m: [");
  far.replace(t, far.find('\n', t) - t, "translation_m: [1e300, 0, 0]");
  expect_refused("epipolar --stereo-calib " + write("far.yaml", far) + epipolar,
                 ": high_from_low.translation_m[0]: must be in [-1000, 1000], got 1e+300");
  std::string design = test_support::read_text(inputs() / "design_512.yaml");
  const size_t camera = design.find("  camera:");
  ASSERT_NE(camera, std::string::npos) << design;
  design.insert(camera, "  placement: {offset: [1e300, 0, 0]}\n");
  expect_refused("render " + std::string(OMNI3D_SOURCE_DIR) + "/scenes/stereo_pairs_board.yaml" +
                     " --design " + write("offset.yaml", design) + " --out r",
                 "placement.offset[0]: must be in [-10, 10], got 1e+300");
}

// A pixel outside the image (lround overflowed for 1e308) is refused by flag.
TEST_F(CliInput, EpipolarPixelsOutsideTheImageAreRefused) {
  const std::string args = "epipolar --stereo-calib " + rig() + " --low " + frame(0, "low") +
                           " --high " + frame(0, "high") + " --out e";
  expect_refused(args + " --pixels 1e308,1", "command line: --pixels: 1e+308,1 is outside " +
                                                 frame(0, "low") + " (512 x 512 pixels)");
  expect_refused(args + " --pixels 300,200 --pixels-high 10,512",
                 "command line: --pixels-high: 10,512 is outside " + frame(0, "high"));
  expect_refused(args + " --pixels -1,0", "--pixels: -1,0 is outside");
  EXPECT_EQ(omni3d(args + " --pixels 0,511.5").status, 0);
}

// Pairs given in the wrong order fit a rig that no real rig is; exit 3 with the reason, and no
// stereo_calib.yaml (was rms 8.35 px, a 1.006 m baseline, exit 0).
TEST_F(CliInput, StereoCalibrationOfMismatchedPairsFailsTheSanityGate) {
  expect_refused("stereo-calibrate --low" + images("low") + " --high" + images("high", {1, 2, 0}) +
                     " --board 9x6 --square 0.04 --calib-low " + calib() + " --calib-high " +
                     calib() + " --out stereo_calib.yaml",
                 "estimation failed: ", 1, 3);
}

// CLI11's errors read as ours; an unknown command is named; no 300-digit float maximum.
TEST_F(CliInput, FlagErrorsReadAsOmni3dErrors) {
  expect_refused("frobnicate --out x",
                 "omni3d: error: command line: unknown command 'frobnicate'; the commands are run, "
                 "render, epipolar");
  const std::string scene = std::string(OMNI3D_SOURCE_DIR) + "/scenes/stereo_pairs_board.yaml";
  expect_refused("render " + scene + " --out x",
                 "omni3d: error: command line: --design is required\nRun with --help", 2);
  const std::string scene_rig = scene + " --design " + (inputs() / "design_512.yaml").string();
  for (const std::string& command : {"render " + scene_rig + " --out x --seed -5",
                                     "export-pov " + scene_rig + " --out x --frame -1"}) {
    SCOPED_TRACE(command);
    const CliResult r = omni3d(command);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("omni3d: error: command line: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("must be >= 0, got -"), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 200u) << r.err;
  }
}

// A PNG cut short, or with its compressed data damaged, is one error line: the chunks' lengths and
// CRCs are checked before libpng sees the file, so its own "libpng error: ..." (printed after
// OpenImageIO's handler returns) does not reach the terminal.
TEST_F(CliInput, ADamagedPngIsOneErrorWithoutLibpngLines) {
  const std::string png = test_support::read_text(frame(0, "low"));
  std::string damaged = png;
  damaged[damaged.find("IDAT") + 200] ^= '\xff';
  for (const std::string& file :
       {write("cut.png", png.substr(0, png.size() / 2)), write("damaged.png", damaged)}) {
    expect_refused("epipolar --stereo-calib " + rig() + " --low " + file + " --high " +
                       frame(0, "high") + " --pixels 300,200 --out e",
                   file + ": cannot read image: ");  // one line: no "libpng error: ..." first
  }
}

// Runs `omni3d ARGS` in `dir` with a fresh tmpfs at dir/mnt filled by `setup` (nullopt where
// mounting is not allowed): see CliOutput's with_tmpfs.
std::optional<CliResult> with_tmpfs(const fs::path& dir, const std::string& setup,
                                    const std::string& args) {
  fs::create_directories(dir / "mnt");
  const std::string probe = "unshare -m sh -c 'mount -t tmpfs -o size=64k tmpfs " +
                            (dir / "mnt").string() + "' 2>/dev/null";
  if (std::system(probe.c_str()) != 0) return std::nullopt;
  const std::string script = "mount -t tmpfs -o size=4m tmpfs mnt && " + setup +
                             " && { \"$0\" \"$@\"; s=$?; ls -A mnt >&2; exit $s; }";
  return test_support::run_omni3d(dir, args, "unshare -m sh -c '" + script + "'");
}

// A disk that this run's own output fills is no "command line: --out" error: an output that fits
// exactly is committed, and one a page too big names the file that could not be written.
TEST_F(CliInput, ADiskFilledDuringTheRunNamesWhatCouldNotBeWritten) {
  const std::string args = "epipolar --stereo-calib " + rig() + " --low " + frame(0, "low") +
                           " --high " + frame(0, "high") + " --pixels 300,200 --out ";
  ASSERT_EQ(omni3d(args + "sized").status, 0);
  std::uintmax_t pages = 0;  // tmpfs gives each file whole 4 KiB pages; folders take none
  for (const auto& entry : fs::directory_iterator(dir_ / "sized")) {
    pages += (entry.file_size() + 4095) / 4096;
  }
  for (const std::uintmax_t short_by : {0, 1}) {
    SCOPED_TRACE(short_by);
    const std::string fill = "head -c $(( $(df -B1 --output=avail mnt | tail -1) - " +
                             std::to_string((pages - short_by) * 4096) + " )) /dev/zero >mnt/f";
    const auto r = with_tmpfs(dir_, fill, args + "mnt/e");
    if (!r) GTEST_SKIP() << "cannot mount a tmpfs here (unshare -m)";
    EXPECT_EQ(r->err.find("command line"), std::string::npos) << r->err;
    if (short_by == 0) {
      EXPECT_EQ(r->status, 0) << r->err;
      EXPECT_NE(r->err.find("e\nf\n"), std::string::npos) << r->err;
    } else {
      EXPECT_EQ(r->status, 2) << r->err;
      EXPECT_NE(r->err.find("mnt/e.partial-"), std::string::npos) << r->err;
      EXPECT_NE(r->err.find("disk"), std::string::npos) << r->err;
      EXPECT_NE(r->err.find("\nf\n"), std::string::npos) << r->err;  // nothing staged is left
    }
  }
}

}  // namespace
}  // namespace omni3d
