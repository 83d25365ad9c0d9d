#include "omni3d/camera_files/files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core/persistence.hpp>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "omni3d/camera_files/conversions.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/limits.h"

namespace omni3d {
namespace fs = std::filesystem;
using Camera = UnifiedCamera<double>;

namespace {

std::string exact(double value) {  // round-trips through text
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

template <size_t K>
std::string exact_list(const std::array<double, K>& values) {
  std::string out = "[";
  for (size_t i = 0; i < K; ++i) out += (i ? ", " : "") + exact(values[i]);
  return out + "]";
}

Camera checked(const Camera& camera, const ConfigNode& node) {
  const std::string reason = camera.invalid_reason();
  if (!reason.empty()) throw node.error("invalid camera: " + reason);
  return camera;
}

// The first parameter beyond its plausibility bound (limits.h, docs/LIMITS.md) as {index, what};
// index -1 when every one is within.
std::pair<int, std::string> implausible_parameter(const Camera& camera) {
  using namespace limits;
  for (int i = 0; i < Camera::N; ++i) {
    const double value = camera.params()[i];
    const double bound = i == Camera::kXi                               ? kMaxXi
                         : i >= Camera::kK1 && i <= Camera::kK5         ? kMaxDistortion
                         : i == Camera::kAlpha                          ? kMaxSkew
                         : i == Camera::kGammaU || i == Camera::kGammaV ? kMaxFocalPx
                                                                        : kMaxPrincipalPointPx;
    if (std::abs(value) > bound) {
      return {i, std::string(Camera::names()[i]) + " is " + exact(value) +
                     ", beyond the plausible bound of " + exact(bound) +
                     " (docs/LIMITS.md): no real sensor's calibration"};
    }
  }
  return {-1, ""};
}

}  // namespace

// ----- our named fields

UnifiedCamera<double> read_calibration_file(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::load(file);
  if (root.has("camera")) return read_unified_camera(root.at("camera"));
  return read_unified_camera(root);
}

void check_calibration_image_size(const fs::path& calib_file, const fs::path& image) {
  const ConfigNode root = ConfigNode::load(calib_file);
  const cv::Size size = read_image_size(image);
  for (const auto& [key, pixels] :
       {std::pair{"image_width", size.width}, {"image_height", size.height}}) {
    const auto node = root.find(key);
    if (!node) continue;
    const int side = node->as_int(1, limits::kMaxImageSide);
    if (side != pixels) {
      throw node->error("is " + std::to_string(side) + ", but " + image.string() + " is " +
                        std::to_string(size.width) + " x " + std::to_string(size.height) +
                        " pixels: a calibration of other images");
    }
  }
}

Camera read_unified_camera(const ConfigNode& node) {
  if (!node.is_map()) throw node.error("expected a mapping with xi, gamma_u, gamma_v, u0, v0, k");
  Camera::VecN p = Camera::VecN::Zero();
  p[Camera::kXi] = node.at("xi").as_double(0.0);
  p[Camera::kGammaU] = node.at("gamma_u").as_double();
  if (!(p[Camera::kGammaU] > 0)) throw node.at("gamma_u").error("must be > 0");
  p[Camera::kGammaV] = node.at("gamma_v").as_double();
  if (p[Camera::kGammaV] == 0) throw node.at("gamma_v").error("must be non-zero");
  p[Camera::kU0] = node.at("u0").as_double();
  p[Camera::kV0] = node.at("v0").as_double();
  p[Camera::kAlpha] = node.get_or<double>("skew", 0.0);
  if (auto k = node.find("k")) {
    const std::vector<double> values = k->as_doubles(5);
    p[Camera::kK1] = values[0];
    p[Camera::kK2] = values[1];
    p[Camera::kK3] = values[2];
    p[Camera::kK4] = values[3];
    p[Camera::kK5] = values[4];
  }
  const Camera camera = checked(Camera(p), node);
  if (const auto [index, why] = implausible_parameter(camera); index >= 0) {
    const bool distortion = index >= Camera::kK1 && index <= Camera::kK5;
    throw node.at(distortion ? "k" : Camera::names()[index]).error(why);  // names: the keys
  }
  return camera;
}

std::string unified_camera_yaml(const Camera& camera, int indent) {
  const std::string pad(indent, ' ');
  const auto& p = camera.params();
  std::string out;
  out += pad + "xi: " + exact(p[Camera::kXi]) + "\n";
  out += pad + "gamma_u: " + exact(p[Camera::kGammaU]) + "\n";
  out += pad + "gamma_v: " + exact(p[Camera::kGammaV]) + "\n";
  out += pad + "u0: " + exact(p[Camera::kU0]) + "\n";
  out += pad + "v0: " + exact(p[Camera::kV0]) + "\n";
  out += pad + "skew: " + exact(p[Camera::kAlpha]) + "\n";
  out += pad + "k: " +
         exact_list<5>(
             {p[Camera::kK1], p[Camera::kK2], p[Camera::kK3], p[Camera::kK4], p[Camera::kK5]}) +
         "  # k1, k2, k3, k4, k5 (eq 3)\n";
  return out;
}

// ----- OpenCV omnidir (cv::FileStorage)

namespace {

// An !!opencv-matrix node (rows, cols, data) of exactly rows x cols elements.
bool opencv_matrix_header_is(const cv::FileNode& node, int rows, int cols) {
  if (!node.isMap()) return false;
  const cv::FileNode r = node["rows"], c = node["cols"], data = node["data"];
  return r.isInt() && c.isInt() && static_cast<int>(r) == rows && static_cast<int>(c) == cols &&
         data.isSeq() && data.size() == static_cast<size_t>(rows) * static_cast<size_t>(cols);
}

// image_width / image_height: absent (0), or a positive integer up to limits::kMaxImageSide.
int optional_image_side(const cv::FileNode& node, const fs::path& file, const char* key) {
  if (node.empty()) return 0;
  const int side = node.isInt() ? static_cast<int>(node) : 0;
  if (side < 1) throw InputError(file.string(), 0, key, "expected a positive integer");
  check_limit(side, limits::kMaxImageSide, file.string(), 0, key);
  return side;
}

// The rows x cols matrix under `key` of an OpenCV FileStorage map, as doubles.
cv::Mat omnidir_matrix(const cv::FileNode& root, const fs::path& file, const char* key, int rows,
                       int cols) {
  const cv::FileNode node = root[key];
  if (node.empty()) throw InputError(file.string(), 0, key, "required key is missing");
  const std::string expected =
      "expected a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix";
  // The header is checked before OpenCV allocates what it claims (rows x cols of any size).
  if (!opencv_matrix_header_is(node, rows, cols)) throw InputError(file.string(), 0, key, expected);
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception&) {
  }
  if (m.total() != static_cast<size_t>(rows) * static_cast<size_t>(cols) || m.channels() != 1) {
    throw InputError(file.string(), 0, key, expected);
  }
  m.convertTo(m, CV_64F);
  return m.reshape(1, rows);
}

// The camera of an OpenCV omnidir file's top-level map (K, D, xi, image_width, image_height).
CameraFile omnidir_camera_file(const cv::FileNode& root, const fs::path& file) {
  OmnidirParams params;
  params.K = cv::Matx33d(omnidir_matrix(root, file, "K", 3, 3));
  const cv::Mat d = omnidir_matrix(root, file, "D", 1, 4);
  params.D = cv::Vec4d(d.at<double>(0), d.at<double>(1), d.at<double>(2), d.at<double>(3));
  const cv::FileNode xi = root["xi"];
  if (xi.empty() || !xi.isReal()) throw InputError(file.string(), 0, "xi", "expected a number");
  params.xi = xi.real();
  CameraFile out;
  try {
    out.camera = from_omnidir(params);
  } catch (const std::invalid_argument& e) {
    throw InputError(file.string(), 0, "K", e.what());
  }
  if (const auto [index, why] = implausible_parameter(out.camera); index >= 0) {
    throw InputError(file.string(), 0,
                     index == Camera::kXi   ? "xi"
                     : index <= Camera::kK4 ? "D"
                                            : "K",
                     why);
  }
  out.width = optional_image_side(root["image_width"], file, "image_width");
  out.height = optional_image_side(root["image_height"], file, "image_height");
  return out;
}

// ----- the same file read by yaml-cpp (OpenCV's YAML dialect)

// A rows x cols !!opencv-matrix (rows, cols, dt, data) under `key`, as row-major doubles.
std::vector<double> omnidir_yaml_matrix(const ConfigNode& root, const char* key, int rows,
                                        int cols) {
  const ConfigNode node = root.at(key);
  const std::string expected =
      "expected a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix";
  if (!node.is_map()) throw node.error(expected);
  if (node.at("rows").as_int() != rows || node.at("cols").as_int() != cols) {
    throw node.error(expected);
  }
  if (auto dt = node.find("dt")) dt->as_string();  // the element type: read as doubles
  const ConfigNode data = node.at("data");
  if (!data.is_sequence() || data.size() != static_cast<size_t>(rows) * cols) {
    throw node.error(expected);
  }
  return data.as_doubles(rows * cols);
}

// OpenCV's YAML files read by yaml-cpp: OpenCV 4.6's own YAML parser can loop for ever on a
// malformed file (found by the fuzzer: tests/fuzz/regressions/opencv_omnidir/), and yaml-cpp's
// errors name the line. OpenCV's "%YAML:1.0" directive is not YAML 1.2: it becomes a comment.
// Keys other than the camera's (a calibration script's rms, rvecs...) are left unread, as
// OpenCV's reader leaves them.
CameraFile read_omnidir_yaml(std::string text, const fs::path& file) {
  if (text.rfind("%YAML", 0) == 0) text[0] = '#';
  const ConfigNode root = ConfigNode::parse(text, file.string());
  if (!root.is_map()) throw root.error("expected a map of keys (K, D, xi) at the top");
  const std::vector<double> k = omnidir_yaml_matrix(root, "K", 3, 3);
  const std::vector<double> d = omnidir_yaml_matrix(root, "D", 1, 4);
  OmnidirParams params;
  params.K = cv::Matx33d(k.data());
  params.D = cv::Vec4d(d[0], d[1], d[2], d[3]);
  params.xi = root.at("xi").as_double();
  CameraFile out;
  try {
    out.camera = from_omnidir(params);
  } catch (const std::invalid_argument& e) {
    throw root.at("K").error(e.what());
  }
  if (const auto [index, why] = implausible_parameter(out.camera); index >= 0) {
    throw root.at(index == Camera::kXi ? "xi" : index <= Camera::kK4 ? "D" : "K").error(why);
  }
  auto optional_side = [&root](const char* key) {
    const std::optional<ConfigNode> side = root.find(key);
    if (!side) return 0;
    const int value = side->as_int(1);
    check_limit(value, limits::kMaxImageSide, side->file(), side->line(), key);
    return value;
  };
  out.width = optional_side("image_width");
  out.height = optional_side("image_height");
  return out;
}

// XML and JSON, through cv::FileStorage from the text already read.
CameraFile read_omnidir_storage(const std::string& text, const fs::path& file) {
  try {
    cv::FileStorage storage(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!storage.isOpened()) throw InputError(file.string(), 0, "", "cannot parse the file");
    // OpenCV asserts (throws) when a key is looked up in anything but a map.
    const cv::FileNode root = storage.root();
    if (!root.isMap()) {
      throw InputError(file.string(), 0, "", "expected a map of keys (K, D, xi) at the top");
    }
    return omnidir_camera_file(root, file);
  } catch (const cv::Exception& e) {
    throw InputError(file.string(), 0, "", "not an OpenCV FileStorage file: " + e.msg);
  }
}

}  // namespace

CameraFile read_omnidir_file(const fs::path& file) {
  // YAML, XML and JSON are text: OpenCV 4.6's XML parser reads past a NUL byte (a SEGV found by
  // the fuzzer, tests/fuzz/regressions/opencv_omnidir/), so a NUL is refused before it parses.
  const std::string text = read_input_file(file, limits::kMaxTextFileBytes);
  const size_t nul = text.find('\0');
  if (nul != std::string::npos) {
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + nul, '\n'));
    throw InputError(file.string(), line, "", "not a text file: a NUL byte");
  }
  // OpenCV tells the formats apart by the first character: '<' XML, '{' JSON, else YAML.
  const size_t first = text.find_first_not_of(" \t\r\n");
  const char lead = first == std::string::npos ? '\0' : text[first];
  if (lead == '<' || lead == '{') return read_omnidir_storage(text, file);
  return read_omnidir_yaml(text, file);
}

void write_omnidir_file(const fs::path& file, const CameraFile& camera) {
  const OmnidirParams params = to_omnidir(camera.camera);
  cv::FileStorage storage(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  storage << "K" << cv::Mat(params.K);
  storage << "D" << cv::Mat(cv::Matx14d(params.D[0], params.D[1], params.D[2], params.D[3]));
  storage << "xi" << params.xi;
  if (camera.width > 0) storage << "image_width" << camera.width;
  if (camera.height > 0) storage << "image_height" << camera.height;
  write_file_atomic(file, storage.releaseAndGetString());
}

// ----- Kalibr camchain, omni-radtan

CameraFile read_kalibr_file(const fs::path& file) {
  const ConfigNode root = ConfigNode::load(file);
  const std::vector<std::string> keys = root.keys();
  if (keys.empty()) throw root.error("expected a camchain with cam0");
  const ConfigNode cam = root.at(root.has("cam0") ? "cam0" : keys.front());
  const ConfigNode model = cam.at("camera_model");
  if (model.as_string() != "omni") {
    throw model.error("camera_model '" + model.as_string() + "' is not supported (need omni)");
  }
  const ConfigNode distortion_model = cam.at("distortion_model");
  if (distortion_model.as_string() != "radtan") {
    throw distortion_model.error("distortion_model '" + distortion_model.as_string() +
                                 "' is not supported (need radtan)");
  }
  KalibrOmniRadtan params;
  const std::vector<double> intrinsics = cam.at("intrinsics").as_doubles(5);
  const std::vector<double> coeffs = cam.at("distortion_coeffs").as_doubles(4);
  std::copy(intrinsics.begin(), intrinsics.end(), params.intrinsics.begin());
  std::copy(coeffs.begin(), coeffs.end(), params.distortion.begin());
  CameraFile out;
  try {
    out.camera = from_kalibr(params);
  } catch (const std::invalid_argument& e) {
    throw cam.at("intrinsics").error(e.what());
  }
  if (const auto [index, why] = implausible_parameter(out.camera); index >= 0) {
    const bool distortion = index >= Camera::kK1 && index <= Camera::kK4;
    throw cam.at(distortion ? "distortion_coeffs" : "intrinsics").error(why);
  }
  if (auto resolution = cam.find("resolution")) {
    // Integers read as such: a double cast to int is undefined beyond its range (fuzzing found
    // resolution: [1e300, 512], tests/fuzz/regressions/kalibr).
    const std::vector<ConfigNode> wh = resolution->items();
    if (wh.size() != 2) throw resolution->error("expected [width, height]");
    out.width = wh[0].as_int(1, 1 << 20);
    out.height = wh[1].as_int(1, 1 << 20);
  }
  // Kalibr's other per-camera keys say nothing about the intrinsics.
  for (const char* ignored :
       {"rostopic", "cam_overlaps", "T_cn_cnm1", "T_cam_imu", "timeshift_cam_imu"}) {
    if (auto node = cam.find(ignored)) node->mark_all_used();
  }
  cam.check_all_used();
  return out;
}

void write_kalibr_file(const fs::path& file, const CameraFile& camera) {
  const KalibrOmniRadtan params = to_kalibr(camera.camera);
  std::string text = "cam0:\n";
  text += "  camera_model: omni\n";
  text += "  intrinsics: " + exact_list<5>(params.intrinsics) + "  # xi, fu, fv, pu, pv\n";
  text += "  distortion_model: radtan\n";
  text += "  distortion_coeffs: " + exact_list<4>(params.distortion) + "  # k1, k2, r1, r2\n";
  text += "  resolution: [" + std::to_string(camera.width) + ", " + std::to_string(camera.height) +
          "]\n";
  write_file_atomic(file, text);
}

}  // namespace omni3d
