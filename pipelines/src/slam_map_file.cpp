#include "omni3d/pipelines/slam_map_file.h"

#include <opencv2/core.hpp>

#include <nlohmann/json.hpp>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/renamed.h"
#include "omni3d/pipelines/stereo_calib_file.h"

namespace omni3d::pipelines {
namespace {

using nlohmann::json;

// The features of one sensor that observe a landmark, in the order of the keyframe's.
void write_sensor(cv::FileStorage& fs, const SensorFeatures& f, const std::vector<int>& landmark) {
  std::vector<int> landmarks;
  cv::Mat keypoints(0, 7, CV_64F), bearings(0, 3, CV_64F), descriptors;
  for (int i = 0; i < f.size(); ++i) {
    if (landmark[i] < 0) continue;
    const cv::KeyPoint& k = f.keypoints[i];
    keypoints.push_back(cv::Mat(
        cv::Matx<double, 1, 7>(k.pt.x, k.pt.y, k.size, k.angle, k.response, k.octave, k.class_id)));
    landmarks.push_back(landmark[i]);
    const Eigen::Vector3d& b = f.bearings[i];
    bearings.push_back(cv::Mat(cv::Matx13d(b.x(), b.y(), b.z())));
    descriptors.push_back(f.descriptors.row(i));
  }
  fs << "{"
     << "keypoints" << keypoints << "bearings" << bearings << "descriptors" << descriptors
     << "landmarks" << landmarks << "}";
}

std::string features_yml(const FixedSlamMap& map) {
  cv::FileStorage fs(".yml",
                     cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::BASE64);
  fs << "version" << kSlamMapVersion << "keyframes"
     << "[";
  for (const SlamKeyframeFeatures& k : map.keyframes) {
    fs << "{"
       << "low";
    write_sensor(fs, k.features.low, k.landmark_of_low);
    fs << "high";
    write_sensor(fs, k.features.high, k.landmark_of_high);
    fs << "}";
  }
  fs << "]";
  return fs.releaseAndGetString();
}

json map_json(const SlamMapFolder& folder) {
  json keyframes = json::array(), landmarks = json::array();
  for (const Keyframe& k : folder.map.map.keyframes) {
    const Eigen::Quaterniond& q = k.low_from_world.rotation;
    const Eigen::Vector3d& t = k.low_from_world.translation;
    keyframes.push_back(
        {{"frame", k.frame},
         {"t", k.t},
         {"segment", k.segment},
         {"low_from_world",
          {{"rotation", {q.w(), q.x(), q.y(), q.z()}}, {"translation", {t.x(), t.y(), t.z()}}}}});
  }
  for (const Landmark& l : folder.map.map.landmarks) {
    json observations = json::array();
    for (const Observation& o : l.observations) {
      observations.push_back({o.keyframe, static_cast<int>(o.sensor), o.pixel.x(), o.pixel.y()});
    }
    landmarks.push_back(
        {{"point", {l.point_in_world.x(), l.point_in_world.y(), l.point_in_world.z()}},
         {"observations", observations}});
  }
  return {{"format", "omni3d slam map"},
          {"version", kSlamMapVersion},
          {"features", folder.features},
          {"keyframes", keyframes},
          {"landmarks", landmarks}};
}

// ----- reading

// j[key] of a JSON object, else an InputError naming file and key (path: where j is).
const json& member(const json& j, const std::string& key, const std::string& path,
                   const std::filesystem::path& file) {
  const std::string name = path.empty() ? key : path + "." + key;
  if (!j.is_object() || !j.contains(key)) {
    throw InputError(file.string(), 0, name, "required key is missing");
  }
  return j.at(key);
}

void check_version(int version, const std::filesystem::path& file) {
  if (version != kSlamMapVersion) {
    throw InputError(file.string(), 0, "version",
                     "is " + std::to_string(version) + "; this omni3d reads map version " +
                         std::to_string(kSlamMapVersion) + " (save the map again)");
  }
}

Keyframe read_keyframe(const json& j, const std::string& at, const std::filesystem::path& file) {
  Keyframe k;
  k.frame = member(j, "frame", at, file).get<int>();
  k.t = member(j, "t", at, file).get<double>();
  k.segment = member(j, "segment", at, file).get<int>();
  const json& pose = member(j, "low_from_world", at, file);
  const auto q = member(pose, "rotation", at + ".low_from_world", file).get<std::vector<double>>();
  const auto t =
      member(pose, "translation", at + ".low_from_world", file).get<std::vector<double>>();
  if (q.size() != 4 || t.size() != 3) {
    throw InputError(file.string(), 0, at + ".low_from_world", "needs 4 + 3 numbers");
  }
  k.low_from_world = {Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized(),
                      Eigen::Vector3d(t[0], t[1], t[2])};
  return k;
}

Landmark read_landmark(const json& j, const std::string& at, const std::filesystem::path& file) {
  Landmark l;
  const auto p = member(j, "point", at, file).get<std::vector<double>>();
  if (p.size() != 3) throw InputError(file.string(), 0, at + ".point", "needs 3 numbers");
  l.point_in_world = Eigen::Vector3d(p[0], p[1], p[2]);
  for (const json& o : member(j, "observations", at, file)) {
    const auto v = o.get<std::vector<double>>();
    if (v.size() != 4 || (v[1] != 0 && v[1] != 1)) {
      throw InputError(file.string(), 0, at + ".observations",
                       "each is [keyframe, sensor 0 or 1, u, v]");
    }
    l.observations.push_back({static_cast<int>(v[0]), v[1] == 0 ? Sensor::kLow : Sensor::kHigh,
                              Eigen::Vector2d(v[2], v[3])});
  }
  return l;
}

void read_map_json(const std::filesystem::path& file, SlamMapFolder* out) {
  json j;
  try {
    j = json::parse(read_text_file(file));
  } catch (const json::parse_error& e) {
    throw InputError(file.string(), 0, "", std::string("not JSON: ") + e.what());
  }
  std::string at;
  try {
    if (member(j, "format", "", file) != "omni3d slam map") {
      throw InputError(file.string(), 0, "format", "is not \"omni3d slam map\"");
    }
    check_version(member(j, "version", "", file).get<int>(), file);
    out->features = member(j, "features", "", file).get<std::string>();
    const json& keyframes = member(j, "keyframes", "", file);
    for (std::size_t k = 0; k < keyframes.size(); ++k) {
      at = "keyframes[" + std::to_string(k) + "]";
      out->map.map.keyframes.push_back(read_keyframe(keyframes[k], at, file));
    }
    const json& landmarks = member(j, "landmarks", "", file);
    for (std::size_t l = 0; l < landmarks.size(); ++l) {
      at = "landmarks[" + std::to_string(l) + "]";
      out->map.map.landmarks.push_back(read_landmark(landmarks[l], at, file));
    }
  } catch (const json::exception& e) {
    throw InputError(file.string(), 0, at, std::string("wrong type: ") + e.what());
  }
}

cv::FileNode node(const cv::FileNode& parent, const std::string& key, const std::string& at,
                  const std::filesystem::path& file) {
  const cv::FileNode n = parent[key];
  if (n.empty() && !n.isSeq() && !n.isMap() && n.type() == cv::FileNode::NONE) {
    throw InputError(file.string(), 0, at + key, "required key is missing");
  }
  return n;
}

SensorFeatures read_sensor(const cv::FileNode& n, const std::string& at,
                           const std::filesystem::path& file, std::vector<int>* landmarks) {
  SensorFeatures f;
  cv::Mat keypoints, bearings;
  cv::read(node(n, "keypoints", at, file), keypoints);
  cv::read(node(n, "bearings", at, file), bearings);
  cv::read(node(n, "descriptors", at, file), f.descriptors);
  cv::read(node(n, "landmarks", at, file), *landmarks);
  if (!keypoints.empty() && (keypoints.cols != 7 || keypoints.type() != CV_64F)) {
    throw InputError(file.string(), 0, at + "keypoints", "needs rows of 7 numbers");
  }
  if (bearings.rows != keypoints.rows || (bearings.rows > 0 && bearings.cols != 3) ||
      (!bearings.empty() && bearings.type() != CV_64F)) {
    throw InputError(file.string(), 0, at + "bearings", "needs one row of 3 per keypoint");
  }
  for (int i = 0; i < keypoints.rows; ++i) {
    const double* k = keypoints.ptr<double>(i);
    f.keypoints.emplace_back(static_cast<float>(k[0]), static_cast<float>(k[1]),
                             static_cast<float>(k[2]), static_cast<float>(k[3]),
                             static_cast<float>(k[4]), static_cast<int>(k[5]),
                             static_cast<int>(k[6]));
  }
  for (int i = 0; i < bearings.rows; ++i) {
    f.bearings.emplace_back(bearings.at<double>(i, 0), bearings.at<double>(i, 1),
                            bearings.at<double>(i, 2));
  }
  return f;
}

void read_features_yml(const std::filesystem::path& file, SlamMapFolder* out) {
  const std::string text = read_text_file(file);
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    const cv::FileNode root = fs.root();
    check_version(static_cast<int>(node(root, "version", "", file)), file);
    const cv::FileNode keyframes = node(root, "keyframes", "", file);
    int k = 0;
    for (const cv::FileNode& kf : keyframes) {
      const std::string at = "keyframes[" + std::to_string(k++) + "].";
      SlamKeyframeFeatures f;
      f.features.low =
          read_sensor(node(kf, "low", at, file), at + "low.", file, &f.landmark_of_low);
      f.features.high =
          read_sensor(node(kf, "high", at, file), at + "high.", file, &f.landmark_of_high);
      out->map.keyframes.push_back(std::move(f));
    }
  } catch (const cv::Exception& e) {
    throw InputError(file.string(), 0, "", "cannot be read: " + e.msg);
  }
}

bool near(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() <= 1e-6 * std::max(1.0, b.cwiseAbs().maxCoeff());
}

// MAP/stereo_calib.yaml, or MAP/rig.yaml of a map saved before issue 28 (with a warning).
std::filesystem::path stereo_calib_in(const std::filesystem::path& folder) {
  const std::filesystem::path file = renamed_file_in(folder, "stereo_calib.yaml", "rig.yaml");
  return file.empty() ? folder / "stereo_calib.yaml" : file;
}

}  // namespace

void write_slam_map(const std::filesystem::path& folder, const SlamMapFolder& map,
                    const std::string& flag) {
  StagingDir out(folder, flag);
  write_file_atomic(out.path() / "map.json", map_json(map).dump(1) + "\n");
  write_file_atomic(out.path() / "features.yml", features_yml(map.map));
  write_stereo_calib(out.path() / "stereo_calib.yaml", map.rig);
  out.commit();
}

SlamMapFolder read_slam_map(const std::filesystem::path& folder, const StereoRig& rig,
                            const std::string& features) {
  SlamMapFolder out;
  if (!std::filesystem::is_directory(folder)) {
    throw InputError(folder.string(), 0, "--map", "is not a map folder (omni3d slam --save-map)");
  }
  read_map_json(folder / "map.json", &out);
  if (out.features != features) {
    throw InputError(
        (folder / "map.json").string(), 0, "features",
        "is '" + out.features + "', --features is '" + features + "' (descriptors of one kind)");
  }
  out.rig = read_stereo_calib(stereo_calib_in(folder));
  check_same_rig(folder, out.rig, rig);
  read_features_yml(folder / "features.yml", &out);
  if (const std::string why = out.map.invalid_reason(); !why.empty()) {
    throw InputError((folder / "features.yml").string(), 0, "keyframes",
                     "does not agree with map.json: " + why);
  }
  return out;
}

void check_same_rig(const std::filesystem::path& folder, const StereoRig& map_rig,
                    const StereoRig& rig) {
  const std::string file = stereo_calib_in(folder).string();
  const std::string why =
      "differs from the run's stereo calibration (--stereo-calib, --calib-low, --calib-high): a "
      "map is used with the calibration it was made with";
  if (!near(map_rig.low.params(), rig.low.params())) throw InputError(file, 0, "low", why);
  if (!near(map_rig.high.params(), rig.high.params())) throw InputError(file, 0, "high", why);
  const Rigid3d d = map_rig.high_from_low.inverse() * rig.high_from_low;
  if (d.translation.norm() > 1e-6 || Eigen::AngleAxisd(d.rotation).angle() > 1e-6) {
    throw InputError(file, 0, "high_from_low", why);
  }
}

}  // namespace omni3d::pipelines
