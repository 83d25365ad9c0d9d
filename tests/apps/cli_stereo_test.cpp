// `omni3d stereo-calibrate` and `omni3d epipolar` through the real binary. Inputs: three pairs of
// the Table 3 board scene rendered once (`omni3d render`) by a 512 x 512 version of the paper's
// rig, 2 x 2 samples per pixel, and the sensors' exact unified model as calibration files.
// Success writes stereo_calib.yaml with the fields of issue 6 / the drawn images; bad input exits
// non-zero with a message naming the file or flag and leaves nothing behind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "cli.h"
#include "omni3d/io/config.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;

const fs::path& dir() { return test_support::cli_stereo_inputs(); }

using test_support::read_text;
using Result = test_support::CliResult;

Result omni3d(const std::string& args) { return test_support::run_omni3d(dir(), args); }

std::string frames(int count, const std::string& sensor) {
  std::string list;
  for (int i = 0; i < count; ++i) list += " " + test_support::rendered_frame("r", i, sensor);
  return list;
}

class CliStereo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test_support::make_cli_stereo_inputs(); }

  std::string calibrate_args(int pairs) const {
    return "stereo-calibrate --low" + frames(pairs, "low") + " --high" + frames(pairs, "high") +
           " --board 9x6 --square 0.04 --calib-low calib_512.yaml --calib-high calib_512.yaml";
  }
};

TEST_F(CliStereo, RenderedInputsAgreeWithTheCalibrationFile) {
  // The hand-written calib_512.yaml is the render's own truth (so the tests below are meaningful).
  const std::string truth = read_text(dir() / "r" / "truth.json");
  EXPECT_NE(truth.find("\"gamma_u\": 173.78525282351725"), std::string::npos);
  EXPECT_NE(truth.find("\"xi\": 0.9662890545572131"), std::string::npos);
}

TEST_F(CliStereo, StereoCalibrateWritesTheRigFile) {
  fs::remove(dir() / "stereo_calib.yaml");
  const Result r = omni3d(calibrate_args(3) + " --out stereo_calib.yaml");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrote stereo_calib.yaml"), std::string::npos) << r.out;
  const ConfigNode rig = ConfigNode::load(dir() / "stereo_calib.yaml");
  for (const char* sensor : {"low", "high"}) {
    EXPECT_NEAR(rig.at(sensor).at("xi").as_double(), 0.96629, 1e-5);
    EXPECT_NEAR(rig.at(sensor).at("gamma_u").as_double(), 173.785, 1e-3);
  }
  const ConfigNode pose = rig.at("high_from_low");
  const ConfigNode q = pose.at("rotation");
  const double w = q.at("w").as_double(), x = q.at("x").as_double(), y = q.at("y").as_double(),
               z = q.at("z").as_double();
  EXPECT_NEAR(w * w + x * x + y * y + z * z, 1.0, 1e-9);
  EXPECT_GT(std::abs(w), 0.99999);  // the sensors are aligned
  const std::vector<ConfigNode> rows = pose.at("rotation_matrix").items();
  ASSERT_EQ(rows.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const std::vector<double> row = rows[i].as_doubles(3);
    for (size_t j = 0; j < 3; ++j) EXPECT_NEAR(row[j], i == j ? 1.0 : 0.0, 1e-3);
  }
  const std::vector<double> t = pose.at("translation_m").as_doubles(3);
  EXPECT_NEAR(t[2], 0.10, 1e-3);  // the high sensor's frame: +z toward its camera, i.e. down
  EXPECT_NEAR(rig.at("baseline_m").as_double(), 0.10, 1e-3);
  EXPECT_NEAR(rig.at("baseline_m").as_double(), std::hypot(t[0], t[1], t[2]), 1e-12);
  EXPECT_LT(rig.at("quality").at("rms_px").as_double(), 0.5);
  EXPECT_EQ(rig.at("quality").at("views").as_int(), 3);
  EXPECT_TRUE(rig.at("std_dev").at("available").as_bool());
  EXPECT_GT(rig.at("std_dev").at("baseline_m").as_double(), 0.0);
}

// Issue 26: without --calib-*, each sensor is calibrated from its own images and its intrinsics
// are then refined jointly with the rig (their standard deviations in stereo_calib.yaml); a sensor
// read from a calibration file is held as given (the fixture's stereo_calib_fixture.yaml).
TEST_F(CliStereo, StereoCalibrateWithoutCalibrationsRefinesTheIntrinsicsJointly) {
  const Result r = omni3d("stereo-calibrate --low" + frames(3, "low") + " --high" +
                          frames(3, "high") + " --board 9x6 --square 0.04 --out RIG_joint.yaml");
  ASSERT_EQ(r.status, 0) << r.err;
  const ConfigNode joint = ConfigNode::load(dir() / "RIG_joint.yaml");
  const ConfigNode held = ConfigNode::load(dir() / "stereo_calib_fixture.yaml");
  for (const char* sensor : {"low", "high"}) {
    EXPECT_GT(joint.at("std_dev").at(sensor).at("xi").as_double(), 0.0) << sensor;
    EXPECT_GT(joint.at("std_dev").at(sensor).at("u0").as_double(), 0.0) << sensor;
    EXPECT_EQ(held.at("std_dev").at(sensor).at("xi").as_double(), 0.0) << sensor;
  }
  EXPECT_NEAR(joint.at("baseline_m").as_double(), 0.10, 2e-3);
}

// Issue 26: --low and --high exchanged fit a rig as well as the true one, upside down; and pairs
// in the wrong order without calibration files. Both exit 3 with the reason, no stereo_calib.yaml.
TEST_F(CliStereo, StereoCalibrateOfSwappedSensorsOrMismatchedPairsIsRefused) {
  const std::string board = " --board 9x6 --square 0.04";
  const std::string calibs = " --calib-low calib_512.yaml --calib-high calib_512.yaml";
  const std::string swapped =
      "stereo-calibrate --low" + frames(3, "high") + " --high" + frames(3, "low") + board;
  std::string shuffled = "stereo-calibrate --low" + frames(3, "low") + " --high";
  for (int i : {1, 2, 0}) shuffled += " " + test_support::rendered_frame("r", i, "high");
  shuffled += board;
  for (const std::string& command : {swapped + calibs, swapped, shuffled}) {
    SCOPED_TRACE(command);
    fs::remove(dir() / "RIG_refused.yaml");
    const Result r = omni3d(command + " --out RIG_refused.yaml");
    EXPECT_EQ(r.status, 3) << r.err;
    EXPECT_NE(r.err.find("no RIG_refused.yaml written"), std::string::npos) << r.err;
    if (command != shuffled) {
      EXPECT_NE(r.err.find("are --low and --high swapped?"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(dir() / "RIG_refused.yaml"));
  }
}

// The sequence folder (io/SEQUENCE.md) stands for its pairs in time order: the same rig.
TEST_F(CliStereo, StereoCalibrateOnASequenceFolderEqualsItsImageLists) {
  const Result r = omni3d(
      "stereo-calibrate --sequence r --board 9x6 --square 0.04 --calib-low calib_512.yaml "
      "--calib-high calib_512.yaml --out RIG_sequence.yaml");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(dir() / "RIG_sequence.yaml"), read_text(dir() / "stereo_calib_fixture.yaml"));
  const Result both = omni3d(
      "stereo-calibrate --sequence r --low r/cam0/data/0.png --board 9x6 "
      "--square 0.04 --out RIG_both.yaml");
  EXPECT_EQ(both.status, 2);
  EXPECT_NE(both.err.find("give --sequence or --low/--high"), std::string::npos) << both.err;
  const Result bad = omni3d(
      "stereo-calibrate --sequence calib_512.yaml --board 9x6 --square 0.04 "
      "--out RIG_bad.yaml");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("no such sequence folder"), std::string::npos) << bad.err;
}

TEST_F(CliStereo, StereoCalibrateMissingImageNamesItAndWritesNothing) {
  const Result r =
      omni3d("stereo-calibrate --low r/cam0/data/0.png nothere_low.png --high" + frames(2, "high") +
             " --board 9x6 --square 0.04 --calib-low calib_512.yaml --calib-high "
             "calib_512.yaml --out missing.yaml");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("nothere_low.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "missing.yaml"));
}

TEST_F(CliStereo, StereoCalibrateMissingCalibrationNamesIt) {
  const Result r =
      omni3d("stereo-calibrate --low" + frames(2, "low") + " --high" + frames(2, "high") +
             " --board 9x6 --square 0.04 --calib-low nocalib.yaml --out nocalib_rig.yaml");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("nocalib.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "nocalib_rig.yaml"));
}

TEST_F(CliStereo, StereoCalibrateBadBoardSizeNamesTheFlag) {
  for (const char* size : {"9y6", "1x6", "9x"}) {
    const Result r = omni3d("stereo-calibrate --low" + frames(2, "low") + " --high" +
                            frames(2, "high") + " --board " + size +
                            " --square 0.04 --calib-low calib_512.yaml --out badboard.yaml");
    EXPECT_NE(r.status, 0) << size;
    EXPECT_NE(r.err.find("--board"), std::string::npos) << size << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir() / "badboard.yaml"));
  }
}

TEST_F(CliStereo, StereoCalibrateTooFewPairsFails) {
  // One pair fits the relative pose exactly: below the default --min-pairs of 2.
  const Result one = omni3d(calibrate_args(1) + " --out one.yaml");
  EXPECT_EQ(one.status, 3) << one.err;
  EXPECT_NE(one.err.find("only 1 of 1 pairs"), std::string::npos) << one.err;
  EXPECT_NE(one.err.find("--min-pairs"), std::string::npos) << one.err;
  EXPECT_FALSE(fs::exists(dir() / "one.yaml"));
  // Unequal image counts.
  const Result unequal =
      omni3d("stereo-calibrate --low" + frames(2, "low") + " --high" + frames(1, "high") +
             " --board 9x6 --square 0.04 --calib-low calib_512.yaml --calib-high "
             "calib_512.yaml --out unequal.yaml");
  EXPECT_NE(unequal.status, 0);
  EXPECT_NE(unequal.err.find("--high"), std::string::npos) << unequal.err;
  EXPECT_FALSE(fs::exists(dir() / "unequal.yaml"));
}

TEST_F(CliStereo, StereoCalibrateSameImagesOnBothSidesIsRefused) {
  // Before: exit 0 with a baseline of 6e-11 mm.
  const Result r =
      omni3d("stereo-calibrate --low" + frames(2, "low") + " --high" + frames(2, "low") +
             " --board 9x6 --square 0.04 --calib-low calib_512.yaml --calib-high "
             "calib_512.yaml --out same.yaml");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--high: has the same pixels as the --low image"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir() / "same.yaml"));
  // A copy under another name is the same image too.
  fs::copy_file(dir() / test_support::rendered_frame("r", 1, "low"), dir() / "copy_of_low1.png",
                fs::copy_options::overwrite_existing);
  const Result copy = omni3d("stereo-calibrate --low" + frames(2, "low") + " --high " +
                             test_support::rendered_frame("r", 0, "high") +
                             " copy_of_low1.png --board 9x6 "
                             "--square 0.04 --calib-low calib_512.yaml --calib-high calib_512.yaml "
                             "--out same.yaml");
  EXPECT_EQ(copy.status, 2) << copy.err;
  EXPECT_NE(copy.err.find("copy_of_low1.png"), std::string::npos) << copy.err;
  EXPECT_FALSE(fs::exists(dir() / "same.yaml"));
}

TEST_F(CliStereo, StereoCalibrateMixedImageSizesAreRefused) {
  cv::Mat small;
  cv::resize(read_image(dir() / test_support::rendered_frame("r", 2, "high")), small,
             cv::Size(256, 256));
  write_image(dir() / "small_high.png", small, ImageBits::k16);
  const Result r =
      omni3d("stereo-calibrate --low" + frames(3, "low") + " --high" + frames(2, "high") +
             " small_high.png --board 9x6 --square 0.04 --calib-low calib_512.yaml "
             "--calib-high calib_512.yaml --out mixed.yaml");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("small_high.png: image size 256x256 differs from " +
                       test_support::rendered_frame("r", 0, "high") + "'s 512x512"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir() / "mixed.yaml"));
}

TEST_F(CliStereo, BoardThatCannotFitInTheImageIsRefusedAtOnce) {
  // 200 x 150 inner corners need 201 squares of 4 pixels: more than 512 pixels.
  const Result r = omni3d(calibrate_args(2).replace(calibrate_args(2).find("9x6"), 3, "200x150") +
                          " --out huge_board.yaml");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("a board of 200x150 inner corners cannot be seen in a 512x512 image"),
            std::string::npos)
      << r.err;
  // Beyond the stated limit of corners per side: refused from the flag alone.
  const Result limit =
      omni3d(calibrate_args(2).replace(calibrate_args(2).find("9x6"), 3, "100000x100000") +
             " --out huge_board.yaml");
  EXPECT_EQ(limit.status, 2) << limit.err;
  EXPECT_NE(limit.err.find("--board: 100000x100000 inner corners: above the limit of 200"),
            std::string::npos)
      << limit.err;
  EXPECT_FALSE(fs::exists(dir() / "huge_board.yaml"));
}

TEST_F(CliStereo, ThreadCountsAboveTheLimitAreRefusedBeforeAnythingIsStaged) {
  // Before: 40000 aborted (SIGABRT) leaving its staging folder; 10^9 threw std::bad_alloc.
  for (const std::string threads : {"40000", "1000000000", "-1", "4x"}) {
    const Result r = omni3d("render " + std::string(OMNI3D_SOURCE_DIR) +
                            "/scenes/stereo_pairs_board.yaml --design design_512.yaml --out thr "
                            "--spp-axis 1 --quiet --threads " +
                            threads);
    EXPECT_EQ(r.status, 2) << threads << ": " << r.err;
    EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
    for (const auto& entry : fs::directory_iterator(dir())) {
      EXPECT_NE(entry.path().filename().string().rfind("thr", 0), 0u) << entry.path();
    }
  }
  const Result big = omni3d("run " + std::string(OMNI3D_SOURCE_DIR) +
                            "/scenarios/model/mirror_fidelity.yaml --out thr --threads 40000");
  EXPECT_EQ(big.status, 2) << big.err;
  EXPECT_NE(big.err.find("command line: --threads: 40000 is above the limit of 256"),
            std::string::npos)
      << big.err;
}

TEST_F(CliStereo, CalibrateGivesTheSameBytesOnAnyThreadCount) {
  // --threads 2 once fed the Ceres solve, whose per-thread sums gave other bytes than 1 thread
  // (and other bytes from run to run: 1 of 4 runs on tests/data's VMRImage differed).
  const std::string calibrate = "calibrate --board 9x6 --square 0.04 --quiet";
  const Result detect = omni3d(calibrate + " --images" + frames(3, "low") +
                               " --corners-out solve_corners.yaml --out solve_1.yaml "
                               "--threads 1");
  ASSERT_EQ(detect.status, 0) << detect.err;
  const std::string one = read_text(dir() / "solve_1.yaml");
  for (int run = 0; run < 3; ++run) {
    const std::string out = "solve_2_" + std::to_string(run) + ".yaml";
    const Result r = omni3d(calibrate + " --corners solve_corners.yaml --threads 2 --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_text(dir() / out), one) << out;
  }
}

TEST_F(CliStereo, CornersFileWhoseSquareContradictsTheFlagIsRefused) {
  std::ofstream(dir() / "corners_1000.yaml")
      << "image_width: 512\nimage_height: 512\nboard: {cols: 9, rows: 6, square_m: 1000}\n"
         "views: []\n";
  const Result r = omni3d(
      "calibrate --corners corners_1000.yaml --board 9x6 --square 0.04 "
      "--out corners_calib.yaml");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("corners_1000.yaml: board.square_m: the file's square_m is 1000, --square "
                       "says 0.04"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir() / "corners_calib.yaml"));
}

TEST_F(CliStereo, StereoCalibrateDecidesTheCornerOrderOfAnEvenBoard) {
  // An 8 x 6 board looks the same turned by 180 degrees: each pair's order is decided by the
  // pairs' agreement (or by --stereo-calib-prior), and the rig comes out as with the 9 x 6 board.
  std::string images;
  for (const char* sensor : {"low", "high"}) {
    images += std::string(" --") + sensor;
    for (int i = 0; i < 3; ++i) images += " " + test_support::rendered_frame("r8", i, sensor);
  }
  const std::string args = "stereo-calibrate" + images +
                           " --board 8x6 --square 0.04 --calib-low calib_512.yaml --calib-high "
                           "calib_512.yaml";
  for (const std::string& prior :
       {std::string(), std::string(" --stereo-calib-prior stereo_calib_fixture.yaml")}) {
    fs::remove(dir() / "RIG8.yaml");
    const Result r = omni3d(args + prior + " --out RIG8.yaml");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("3 of 3 views with the 180-degree corner order ambiguous"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(prior.empty() ? "agreement" : "prior"), std::string::npos) << r.out;
    const ConfigNode rig = ConfigNode::load(dir() / "RIG8.yaml");
    EXPECT_NEAR(rig.at("baseline_m").as_double(), 0.10, 1e-3);
    EXPECT_GT(std::abs(rig.at("high_from_low").at("rotation").at("w").as_double()), 0.99999);
    EXPECT_LT(rig.at("quality").at("rms_px").as_double(), 0.5);
  }
}

// Counts pixels of `image` (8-bit RGB) that are pure green / pure red, as drawn.
int count_colour(const cv::Mat& image, int channel) {
  int n = 0;
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      const cv::Vec3b p = image.at<cv::Vec3b>(v, u);
      const int other = channel == 1 ? std::max(p[0], p[2]) : std::max(p[1], p[2]);
      if (p[channel] > 200 && other < 60) ++n;
    }
  }
  return n;
}

TEST_F(CliStereo, EpipolarDrawsCurvesOnBothImages) {
  fs::remove_all(dir() / "epi");
  const Result r = omni3d(
      "epipolar --stereo-calib stereo_calib_fixture.yaml --low r/cam0/data/0.png --high "
      "r/cam1/data/0.png "
      "--pixels 400,256 --pixels 256,120 --pixels-high 150,300 --out epi");
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat low = read_image(dir() / "epi" / "epipolar_low.png");
  const cv::Mat high = read_image(dir() / "epi" / "epipolar_high.png");
  ASSERT_EQ(low.type(), CV_8UC3);
  ASSERT_EQ(low.size(), cv::Size(512, 512));
  ASSERT_EQ(high.size(), cv::Size(512, 512));
  // Crosses (red) where the pixels are, curves (green) on the other image; both ways.
  EXPECT_GT(count_colour(low, 0), 20);
  EXPECT_GT(count_colour(high, 1), 100);
  EXPECT_GT(count_colour(high, 0), 10);
  EXPECT_GT(count_colour(low, 1), 50);
  EXPECT_EQ(low.at<cv::Vec3b>(256, 400), cv::Vec3b(255, 0, 0));
}

TEST_F(CliStereo, EpipolarBadInputNamesItAndWritesNothing) {
  const std::string images = " --low r/cam0/data/0.png --high r/cam1/data/0.png";
  struct Case {
    std::string args, must_name;
  };
  const std::vector<Case> cases = {
      {"epipolar --stereo-calib norig.yaml" + images + " --pixels 1,2 --out bad_epi", "norig.yaml"},
      {"epipolar --stereo-calib calib_512.yaml" + images + " --pixels 1,2 --out bad_epi",
       "calib_512.yaml"},
      {"epipolar --stereo-calib stereo_calib_fixture.yaml --low nolow.png --high r/cam1/data/0.png "
       "--pixels "
       "1,2 "
       "--out bad_epi",
       "nolow.png"},
      {"epipolar --stereo-calib stereo_calib_fixture.yaml" + images +
           " --pixels 12x5 --out bad_epi",
       "--pixels"},
      {"epipolar --stereo-calib stereo_calib_fixture.yaml" + images +
           " --pixels nan,nan --out bad_epi",
       "--pixels"},
      {"epipolar --stereo-calib stereo_calib_fixture.yaml" + images +
           " --pixels 1,2 --pixels-high inf,3 --out bad_epi",
       "--pixels-high"},
  };
  for (const Case& c : cases) {
    const Result r = omni3d(c.args);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_NE(r.err.find(c.must_name), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir() / "bad_epi")) << c.args;
  }
}

}  // namespace
}  // namespace omni3d
