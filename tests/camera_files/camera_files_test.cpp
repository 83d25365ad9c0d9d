// Conversions to OpenCV omnidir and Kalibr: the same point gives the same pixel as
// cv::omnidir::projectPoints, files round-trip exactly, and what cannot be converted is an error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/ccalib/omnidir.hpp>
#include <random>

#include "omni3d/camera_files/conversions.h"
#include "omni3d/camera_files/files.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;
using Camera = UnifiedCamera<double>;

Camera random_camera(std::mt19937& rng, bool with_skew) {
  auto u = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  Camera::VecN p;
  p << u(0.3, 1.2), u(-0.05, 0.05), u(-0.01, 0.01), u(-2e-3, 2e-3), u(-2e-3, 2e-3), 0.0,
      with_skew ? u(-2e-3, 2e-3) : 0.0, u(200, 600), -u(200, 600), u(400, 600), u(400, 600);
  return Camera(p);
}

// Points in front of the model (Zs > -xi + margin), normalised radius below 1.5.
std::vector<cv::Vec3d> random_points(std::mt19937& rng, double xi, int count) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<cv::Vec3d> points;
  while (static_cast<int>(points.size()) < count) {
    Eigen::Vector3d v(n(rng), n(rng), n(rng));
    v.normalize();
    if (v.z() < -std::min(xi, 1.0 / xi) + 0.05 || v.head<2>().norm() / (v.z() + xi) > 1.5) continue;
    v *= std::uniform_real_distribution<double>(0.2, 20.0)(rng);
    points.emplace_back(v.x(), v.y(), v.z());
  }
  return points;
}

// Worst pixel distance between our projection and OpenCV's for the given OpenCV parameters.
double worst_vs_opencv(const Camera& ours, const OmnidirParams& theirs,
                       const std::vector<cv::Vec3d>& points) {
  std::vector<cv::Vec2d> pixels;
  cv::omnidir::projectPoints(points, pixels, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                             cv::Mat(theirs.K), theirs.xi, cv::Mat(theirs.D));
  double worst = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector2d px = Eigen::Vector2d::Constant(1e300);
    EXPECT_TRUE(ours.project(Eigen::Vector3d(points[i][0], points[i][1], points[i][2]), &px));
    worst = std::max(worst, (px - Eigen::Vector2d(pixels[i][0], pixels[i][1])).norm());
  }
  return worst;
}

TEST(OmnidirConversion, MatchesOpenCvProjectPoints) {
  std::mt19937 rng(11);
  double worst = 0.0;
  for (int c = 0; c < 100; ++c) {
    const Camera camera = random_camera(rng, /*with_skew=*/c % 2 == 0);
    worst = std::max(
        worst, worst_vs_opencv(camera, to_omnidir(camera), random_points(rng, camera.xi(), 100)));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(OmnidirConversion, TangentialTermsMapK3ToP1AndK4ToP2) {
  // The comparison above could pass with a wrong mapping only if it did not see the tangential
  // terms; with one tangential coefficient alone, the swapped mapping must be far off.
  std::mt19937 rng(12);
  for (int index : {Camera::kK3, Camera::kK4}) {
    Camera::VecN p = Camera::ideal(0.9, 300.0, -300.0, 512.0, 512.0).params();
    p[index] = 0.01;
    const Camera camera(p);
    const auto points = random_points(rng, camera.xi(), 200);
    OmnidirParams right = to_omnidir(camera);
    EXPECT_EQ(right.D[index == Camera::kK3 ? 2 : 3], 0.01);
    EXPECT_LT(worst_vs_opencv(camera, right, points), 1e-9);
    OmnidirParams swapped = right;
    std::swap(swapped.D[2], swapped.D[3]);
    EXPECT_GT(worst_vs_opencv(camera, swapped, points), 0.1);
  }
}

TEST(OmnidirConversion, SkewIsGammaUTimesAlpha) {
  Camera::VecN p = Camera::ideal(0.9, 300.0, -310.0, 512.0, 500.0).params();
  p[Camera::kAlpha] = 0.002;
  const OmnidirParams cv_params = to_omnidir(Camera(p));
  EXPECT_DOUBLE_EQ(cv_params.K(0, 1), 300.0 * 0.002);
  EXPECT_EQ(cv_params.K(1, 1), -310.0);
  EXPECT_EQ(from_omnidir(cv_params).params(), p);
}

TEST(OmnidirConversion, RoundTripIsExactAndK5IsRefused) {
  std::mt19937 rng(13);
  const Camera camera = random_camera(rng, true);
  const Camera back = from_omnidir(to_omnidir(camera));
  EXPECT_LT((back.params() - camera.params()).cwiseAbs().maxCoeff(), 1e-15 * 600);
  Camera::VecN p = camera.params();
  p[Camera::kK5] = 1e-4;
  EXPECT_THROW(to_omnidir(Camera(p)), std::invalid_argument);
  OmnidirParams bad = to_omnidir(camera);
  bad.K(1, 0) = 1.0;
  EXPECT_THROW(from_omnidir(bad), std::invalid_argument);
  bad = to_omnidir(camera);
  bad.xi = -0.5;
  EXPECT_THROW(from_omnidir(bad), std::invalid_argument);
}

TEST(KalibrConversion, RoundTripAndRefusals) {
  std::mt19937 rng(14);
  const Camera camera = random_camera(rng, false);
  const KalibrOmniRadtan k = to_kalibr(camera);
  EXPECT_EQ(k.intrinsics[0], camera.xi());
  EXPECT_EQ(k.intrinsics[2], camera.gamma_v());
  EXPECT_EQ(k.distortion[2], camera.params()[Camera::kK3]);
  EXPECT_EQ(from_kalibr(k).params(), camera.params());
  // Kalibr's omni-radtan is OpenCV's omnidir without skew: same D.
  const OmnidirParams cv_params = to_omnidir(camera);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(k.distortion[i], cv_params.D[i]);
  for (int index : {Camera::kK5, Camera::kAlpha}) {
    Camera::VecN p = camera.params();
    p[index] = 1e-4;
    try {
      to_kalibr(Camera(p));
      FAIL();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(Camera::names()[index]), std::string::npos);
    }
  }
}

class CameraFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("omni3d_camera_files_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(CameraFilesTest, OmnidirFileRoundTripsExactly) {
  std::mt19937 rng(15);
  const CameraFile original{random_camera(rng, true), 1024, 768};
  write_omnidir_file(dir_ / "omnidir.yaml", original);
  const CameraFile back = read_omnidir_file(dir_ / "omnidir.yaml");
  // K(0,1) holds gamma_u * alpha, so alpha comes back through one division (1 ulp).
  Camera::VecN diff = back.camera.params() - original.camera.params();
  EXPECT_LE(std::abs(diff[Camera::kAlpha]), 1e-15);
  diff[Camera::kAlpha] = 0.0;
  EXPECT_EQ(diff, Camera::VecN::Zero());
  EXPECT_EQ(back.width, 1024);
  EXPECT_EQ(back.height, 768);
  // OpenCV itself reads what we wrote.
  cv::FileStorage storage((dir_ / "omnidir.yaml").string(), cv::FileStorage::READ);
  cv::Mat K;
  storage["K"] >> K;
  EXPECT_EQ(K.at<double>(0, 2), original.camera.u0());
}

TEST_F(CameraFilesTest, OmnidirFileErrorsNameTheKey) {
  const fs::path file = write("no_xi.yaml",
                              "%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: 3\n   cols: 3\n"
                              "   dt: d\n   data: [300., 0., 512., 0., -300., 512., 0., 0., 1.]\n"
                              "D: !!opencv-matrix\n   rows: 1\n   cols: 4\n   dt: d\n"
                              "   data: [0., 0., 0., 0.]\n");
  try {
    read_omnidir_file(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "xi") << e.what();
  }
  EXPECT_THROW(read_omnidir_file(dir_ / "missing.yaml"), InputError);
}

// A matrix header that claims more than the file holds is refused before OpenCV allocates it
// (the opencv_omnidir fuzz target's out-of-memory: 10^10 elements from a 100-byte file).
TEST_F(CameraFilesTest, OmnidirMatrixHeadersAndSizesAreCheckedBeforeAllocation) {
  const std::string d =
      "D: !!opencv-matrix\n   rows: 1\n   cols: 4\n   dt: d\n   data: [0., 0., 0., 0.]\n";
  const std::string k =
      "K: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [300., 0., 512., 0., -300., 512., 0., 0., 1.]\n";
  auto key_of_error = [&](const std::string& text) {
    try {
      read_omnidir_file(write("bad.yaml", "%YAML:1.0\n---\n" + text));
    } catch (const InputError& e) {
      return e.key() + ": " + e.what();
    }
    return std::string("(no error)");
  };
  const std::string huge =
      "K: !!opencv-matrix\n   rows: 100000\n   cols: 100000\n   dt: d\n"
      "   data: [1., 2.]\n";
  EXPECT_EQ(key_of_error(huge + d + "xi: 1.\n").substr(0, 3), "K: ");
  const std::string short_data =
      "K: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [1., 2.]\n";
  EXPECT_EQ(key_of_error(short_data + d + "xi: 1.\n").substr(0, 3), "K: ");
  EXPECT_NE(key_of_error(k + d + "xi: 1.\nimage_width: 1e300\n").find("image_width: "),
            std::string::npos);
  EXPECT_NE(key_of_error(k + d + "xi: 1.\nimage_height: 100000\n").find("above the limit"),
            std::string::npos);
  EXPECT_EQ(key_of_error(k + d + "xi: 1.\nimage_width: 1024\nimage_height: 768\n"), "(no error)");
}

// XML and JSON as OpenCV writes them read back through cv::FileStorage; YAML through yaml-cpp.
TEST_F(CameraFilesTest, OmnidirFileReadsEveryFormatOpenCvWrites) {
  std::mt19937 rng(17);
  const CameraFile original{random_camera(rng, true), 800, 600};
  write_omnidir_file(dir_ / "omnidir.yaml", original);
  const CameraFile from_yaml = read_omnidir_file(dir_ / "omnidir.yaml");
  for (const char* name : {"omnidir.xml", "omnidir.json"}) {
    const OmnidirParams params = to_omnidir(original.camera);
    {
      cv::FileStorage storage((dir_ / name).string(), cv::FileStorage::WRITE);
      storage << "K" << cv::Mat(params.K) << "D" << cv::Mat(params.D.t()) << "xi" << params.xi;
      storage << "image_width" << 800 << "image_height" << 600 << "rms" << 0.25;
    }
    const CameraFile back = read_omnidir_file(dir_ / name);
    EXPECT_EQ(back.camera.params(), from_yaml.camera.params()) << name;
    EXPECT_EQ(back.width, 800) << name;
    EXPECT_EQ(back.height, 600) << name;
  }
}

// OpenCV 4.6's YAML parser never returned on this file (the opencv_omnidir fuzz target's hang,
// tests/fuzz/regressions/opencv_omnidir/); yaml-cpp reads the YAML now and names the line.
TEST_F(CameraFilesTest, OmnidirYamlSyntaxErrorsNameTheLine) {
  const fs::path file = write("loops.yaml",
                              "%YAML:1.02.54\n   cols:\xa0"
                              "4\n @[ -1.0et: 512\n");
  try {
    read_omnidir_file(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), 3) << e.what();
  }
  const fs::path bad_rows =
      write("rows.yaml", "%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: three\n");
  try {
    read_omnidir_file(bad_rows);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_EQ(e.key(), "K.rows") << e.what();
  }
}

TEST_F(CameraFilesTest, KalibrFileRoundTripsExactly) {
  std::mt19937 rng(16);
  const CameraFile original{random_camera(rng, false), 1280, 960};
  write_kalibr_file(dir_ / "camchain.yaml", original);
  const CameraFile back = read_kalibr_file(dir_ / "camchain.yaml");
  EXPECT_EQ(back.camera.params(), original.camera.params());
  EXPECT_EQ(back.width, 1280);
  EXPECT_EQ(back.height, 960);
}

TEST_F(CameraFilesTest, KalibrFileErrorsNameLineAndKey) {
  const std::string good =
      "cam0:\n  camera_model: omni\n  intrinsics: [0.9, 300, -300, 512, 512]\n"
      "  distortion_model: radtan\n  distortion_coeffs: [0, 0, 0, 0]\n  resolution: [1024, 1024]\n"
      "  rostopic: /cam0/image_raw\n";
  EXPECT_NO_THROW(read_kalibr_file(write("good.yaml", good)));
  struct Case {
    std::string from, to, key;
    int line;
  };
  for (const Case& c : std::vector<Case>{
           {"camera_model: omni", "camera_model: pinhole", "cam0.camera_model", 2},
           {"distortion_model: radtan", "distortion_model: equidistant", "cam0.distortion_model",
            4},
           {"[0.9, 300, -300, 512, 512]", "[0.9, 300, -300, 512]", "cam0.intrinsics", 3},
           {"  rostopic", "  colour: red\n  rostopic", "cam0.colour", 7},
       }) {
    std::string text = good;
    text.replace(text.find(c.from), c.from.size(), c.to);
    try {
      read_kalibr_file(write("bad.yaml", text));
      FAIL() << c.to;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_EQ(e.line(), c.line) << e.what();
    }
  }
}

TEST_F(CameraFilesTest, NamedFieldsRoundTripExactly) {
  std::mt19937 rng(17);
  Camera::VecN p = random_camera(rng, true).params();
  p[Camera::kK5] = 3.3e-4;
  const Camera camera(p);
  const std::string text = "sensor:\n  low:\n" + unified_camera_yaml(camera, 4);
  const ConfigNode root = ConfigNode::parse(text, "calib.yaml");
  EXPECT_EQ(read_unified_camera(root.at("sensor").at("low")).params(), camera.params());
  root.check_all_used();  // every field was read
}

TEST_F(CameraFilesTest, NamedFieldsErrorsNameLineAndKey) {
  const std::string good =
      "xi: 0.9\ngamma_u: 300\ngamma_v: -300\nu0: 512\nv0: 512\nskew: 0\n"
      "k: [0, 0, 0, 0, 0]\n";
  EXPECT_NO_THROW(read_unified_camera(ConfigNode::parse(good, "c.yaml")));
  struct Case {
    std::string from, to, key;
    int line;
    std::string message;  // a part of the error's text
  };
  for (const Case& c : std::vector<Case>{
           {"gamma_v: -300\n", "", "gamma_v", 1, ""},
           {"gamma_u: 300", "gamma_u: -300", "gamma_u", 2, ""},
           {"gamma_v: -300", "gamma_v: 0", "gamma_v", 3, ""},
           {"xi: 0.9", "xi: -0.1", "xi", 1, ""},
           {"k: [0, 0, 0, 0, 0]", "k: [0, 0, 0, 0]", "k", 7, ""},
           {"u0: 512", "u0: .nan", "u0", 4, ""},
           // Issue 22: finite values that no real sensor has (docs/LIMITS.md).
           {"u0: 512", "u0: 1e9", "u0", 4, "u0 is 1000000000, beyond the plausible bound of 65536"},
           {"v0: 512", "v0: -70000", "v0", 5, "v0 is -70000, beyond the plausible bound of 65536"},
           {"k: [0, 0, 0, 0, 0]", "k: [1e300, 0, 0, 0, 0]", "k", 7,
            "k1 is 1.0000000000000001e+300"},
           {"k: [0, 0, 0, 0, 0]", "k: [0, 0, 0, 0, -101]", "k", 7, "k5 is -101"},
           {"gamma_u: 300", "gamma_u: 2e7", "gamma_u", 2, "bound of 10000000"},
           {"xi: 0.9", "xi: 150", "xi", 1, "xi is 150"},
           {"skew: 0", "skew: 2", "skew", 6, "skew is 2, beyond the plausible bound of 1"},
       }) {
    std::string text = good;
    text.replace(text.find(c.from), c.from.size(), c.to);
    try {
      read_unified_camera(ConfigNode::parse(text, "c.yaml"));
      FAIL() << c.to;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

// Issue 22: finite values that no real sensor has are refused in the peers' files too, naming
// the key (our named fields: NamedFieldsErrorsNameLineAndKey).
TEST_F(CameraFilesTest, ImplausibleValuesNameTheKey) {
  const std::string kalibr =
      "cam0:\n  camera_model: omni\n  intrinsics: [0.9, 300, -300, 512, 1e9]\n"
      "  distortion_model: radtan\n  distortion_coeffs: [0, 0, 0, 0]\n";
  try {
    read_kalibr_file(write("far.yaml", kalibr));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "cam0.intrinsics") << e.what();
    EXPECT_EQ(e.line(), 3) << e.what();
  }
  const fs::path omnidir =
      write("d.yaml",
            "%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: 3\n   cols: 3\n"
            "   dt: d\n   data: [300., 0., 512., 0., -300., 512., 0., 0., 1.]\n"
            "D: !!opencv-matrix\n   rows: 1\n   cols: 4\n   dt: d\n"
            "   data: [1e300, 0., 0., 0.]\nxi: 0.9\n");
  try {
    read_omnidir_file(omnidir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "D") << e.what();
    EXPECT_NE(std::string(e.what()).find("k1 is 1.0000000000000001e+300"), std::string::npos);
  }
}

}  // namespace
}  // namespace omni3d
