// `omni3d stereo-calibrate` and `omni3d epipolar` through the real binary. Inputs: three pairs of
// the Table 3 board scene rendered once (`omni3d render`) by a 512 x 512 version of the paper's
// rig, 2 x 2 samples per pixel, and the sensors' exact unified model as calibration files.
// Success writes RIG.yaml with the fields of issue 6 / the drawn images; bad input exits non-zero
// with a message naming the file or flag and leaves nothing behind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>

#include "omni3d/io/config.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;

const fs::path& dir() {
  static const fs::path d = fs::path(OMNI3D_BINARY_DIR) / "test_out" / "cli_stereo";
  return d;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Result {
  int status = -1;
  std::string out, err;
};

// Runs `omni3d ARGS` in dir(); its output goes to files named after the running test (ctest may
// run the tests in parallel).
Result omni3d(const std::string& args) {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string out = name + ".stdout.txt", err = name + ".stderr.txt";
  const std::string command = "cd " + dir().string() + " && " + OMNI3D_BINARY_DIR +
                              "/apps/omni3d " + args + " >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(dir() / out),
          read_text(dir() / err)};
}

std::string frames(int count, const std::string& sensor) {
  std::string list;
  for (int i = 0; i < count; ++i)
    list += " r/cam" + std::to_string(sensor == "high") + "/data/" + std::to_string(i) +
            (i ? "000000000" : "") + ".png";  // t_ns of frame i at 1 frame per second
  return list;
}

class CliStereo : public ::testing::Test {
 protected:
  // The inputs (make_inputs.sh, normally run once by ctest's fixture cli_stereo.inputs).
  static void SetUpTestSuite() {
    if (fs::exists(dir() / "RIG_fixture.yaml")) return;
    const std::string command = std::string("sh ") + OMNI3D_SOURCE_DIR +
                                "/tests/apps/make_inputs.sh " + OMNI3D_BINARY_DIR +
                                "/apps/omni3d " + OMNI3D_SOURCE_DIR + " " + dir().string();
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }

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
  fs::remove(dir() / "RIG.yaml");
  const Result r = omni3d(calibrate_args(3) + " --out RIG.yaml");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrote RIG.yaml"), std::string::npos) << r.out;
  const ConfigNode rig = ConfigNode::load(dir() / "RIG.yaml");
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

// The sequence folder (io/SEQUENCE.md) stands for its pairs in time order: the same rig.
TEST_F(CliStereo, StereoCalibrateOnASequenceFolderEqualsItsImageLists) {
  const Result r = omni3d(
      "stereo-calibrate --sequence r --board 9x6 --square 0.04 --calib-low calib_512.yaml "
      "--calib-high calib_512.yaml --out RIG_sequence.yaml");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(dir() / "RIG_sequence.yaml"), read_text(dir() / "RIG_fixture.yaml"));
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
      "epipolar --rig RIG_fixture.yaml --low r/cam0/data/0.png --high "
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
      {"epipolar --rig norig.yaml" + images + " --pixels 1,2 --out bad_epi", "norig.yaml"},
      {"epipolar --rig calib_512.yaml" + images + " --pixels 1,2 --out bad_epi", "calib_512.yaml"},
      {"epipolar --rig RIG_fixture.yaml --low nolow.png --high r/cam1/data/0.png --pixels "
       "1,2 "
       "--out bad_epi",
       "nolow.png"},
      {"epipolar --rig RIG_fixture.yaml" + images + " --pixels 12x5 --out bad_epi", "--pixels"},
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
