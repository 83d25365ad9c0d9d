#include "rendered_sequence.h"

#include "omni3d/calib/view_checks.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/sequence.h"

namespace omni3d::stages {

std::vector<std::filesystem::path> frame_files(const std::filesystem::path& folder,
                                               const std::string& sensor, const ConfigNode& key) {
  if (sensor != "low" && sensor != "high") {
    throw key.error("a sequence's sensors are 'low' (cam0) and 'high' (cam1), not '" + sensor +
                    "'");
  }
  const std::vector<std::filesystem::path> files =
      sequence_images(read_sequence(folder), sensor == "low" ? 0 : 1);
  if (files.empty()) {
    throw key.error("no " + sensor + " images in the sequence " + folder.string());
  }
  return files;
}

std::vector<ExpectedBoard> read_expected_boards(const ConfigNode& list) {
  std::vector<ExpectedBoard> boards;
  for (const ConfigNode& b : list.items()) {
    boards.push_back({b.at("name").as_string(),
                      BoardSpec{b.at("cols").as_int(3, 100), b.at("rows").as_int(3, 100),
                                b.at("square").as_double(1e-3, 10.0)}});
  }
  if (boards.empty()) throw list.error("no board listed");
  return boards;
}

std::vector<MultiBoardDetection> detect_boards(const std::vector<std::filesystem::path>& images,
                                               const std::vector<ExpectedBoard>& boards,
                                               const UnifiedCamera<double>& camera, int threads) {
  MultiBoardOptions options;
  options.views.camera = camera;
  const MultiBoardDetector detector(boards, options);
  std::vector<MultiBoardDetection> found(images.size());
  for_each_image_in_parallel(images.size(), threads,
                             [&](size_t i) { found[i] = detector.detect(read_image(images[i])); });
  return found;
}

nlohmann::json read_truth(const std::filesystem::path& folder) {
  return nlohmann::json::parse(read_text_file(folder / "truth.json"));
}

Rigid3d pose_from_json(const nlohmann::json& pose) {
  const nlohmann::json& q = pose.at("rotation");
  const nlohmann::json& t = pose.at("translation");
  return Rigid3d(
      Eigen::Quaterniond(q.at("w").get<double>(), q.at("x").get<double>(), q.at("y").get<double>(),
                         q.at("z").get<double>()),
      Eigen::Vector3d(t.at(0).get<double>(), t.at(1).get<double>(), t.at(2).get<double>()));
}

CornerAccuracy corner_accuracy(const nlohmann::json& truth, const std::string& sensor,
                               const std::vector<ExpectedBoard>& boards,
                               const std::vector<MultiBoardDetection>& found) {
  CornerAccuracy out;
  double sum = 0;
  size_t image = 0;
  for (const nlohmann::json& frame : truth.at("frames")) {
    for (const nlohmann::json& s : frame.at("sensors")) {
      if (s.at("sensor") != sensor || image >= found.size()) continue;
      for (const nlohmann::json& sight : s.at("boards")) {
        for (size_t b = 0; b < boards.size(); ++b) {
          const BoardDetection& d = found[image].boards[b];
          if (sight.at("board") != boards[b].name || !d.found) continue;
          const nlohmann::json& corners = sight.at("corners");
          for (size_t k = 0; k < d.corners_px.size() && k < corners.size(); ++k) {
            const nlohmann::json& px = corners[k].at("pixel");
            if (px.is_null()) continue;
            const double e =
                (d.corners_px[k] - Eigen::Vector2d(px[0].get<double>(), px[1].get<double>()))
                    .norm();
            sum += e;
            out.max_px = std::max(out.max_px, e);
            ++out.corners;
          }
        }
      }
      ++image;
    }
  }
  out.mean_px = out.corners ? sum / out.corners : 0.0;
  return out;
}

}  // namespace omni3d::stages
