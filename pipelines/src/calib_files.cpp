#include "omni3d/pipelines/calib_files.h"

#include <cmath>
#include <cstdio>

#include "omni3d/camera_files/files.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/config.h"
#include "omni3d/io/limits.h"

namespace omni3d::pipelines {
namespace {

using Unified = UnifiedCamera<double>;

std::string number(double x) {
  if (std::isnan(x)) return ".nan";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", x);
  return buffer;
}

// A YAML double-quoted string.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string fit_yaml(const ModelFit& fit) {
  return "{rms_px: " + number(fit.rms_px) + ", residuals: " + std::to_string(fit.residuals) +
         ", parameters: " + std::to_string(fit.parameters) + ", bic: " + number(fit.bic) +
         ", aic: " + number(fit.aic) + "}";
}

}  // namespace

std::string calibration_yaml(const CalibrationReport& report, int image_width, int image_height) {
  std::string out = "# omni3d calibration (unified model, paper eqs 2-4)\n";
  out += unified_camera_yaml(report.camera);
  out += "image_width: " + std::to_string(image_width) + "\n";
  out += "image_height: " + std::to_string(image_height) + "\n";
  out += "rms_px: " + number(report.rms_px) + "\n";
  const auto& s = report.std_dev;
  out += "std:  # standard deviations from the inverse normal matrix (0: held fixed)\n";
  out += "  xi: " + number(s[Unified::kXi]) + "\n";
  out += "  gamma_u: " + number(s[Unified::kGammaU]) + "\n";
  out += "  gamma_v: " + number(s[Unified::kGammaV]) + "\n";
  out += "  u0: " + number(s[Unified::kU0]) + "\n";
  out += "  v0: " + number(s[Unified::kV0]) + "\n";
  out += "  skew: " + number(s[Unified::kAlpha]) + "\n";
  out += "  k: [" + number(s[Unified::kK1]) + ", " + number(s[Unified::kK2]) + ", " +
         number(s[Unified::kK3]) + ", " + number(s[Unified::kK4]) + ", " + number(s[Unified::kK5]) +
         "]\n";
  if (!report.covariance_ok) out += "std_note: " + quoted(report.covariance_message) + "\n";
  if (report.radial_choice >= 0) {
    out += "radial_terms:  # chosen by the Bayesian information criterion (the others held at 0)\n";
    out += "  chosen: " +
           quoted(report.radial_models[static_cast<size_t>(report.radial_choice)].terms) + "\n";
    out += "  compared:\n";
    for (const RadialModel& model : report.radial_models) {
      out += "    - {terms: " + quoted(model.terms) + ", rms_px: " + number(model.rms_px) +
             ", bic: " + number(model.bic) + "}\n";
    }
  }
  out += "images_used:\n";
  for (const ViewResult& view : report.views) {
    out += "  - {image: " + quoted(view.name) + ", rms_px: " + number(view.rms_px) + "}\n";
  }
  out += report.rejected.empty() ? "images_rejected: []\n" : "images_rejected:\n";
  for (const RejectedView& r : report.rejected) {
    out += "  - {image: " + quoted(r.name) + ", reason: " + quoted(r.reason) + "}\n";
  }
  return out;
}

std::string physical_calibration_yaml(const PhysicalCalibrationReport& report, int image_width,
                                      int image_height) {
  std::string out =
      "# omni3d calibration (physical model: mirror, camera pose, pinhole; "
      "estimator/model/include/omni3d/model/physical_camera.h)\n";
  out += "model: physical\n";
  out += "rim_radius: " + number(report.camera.rim_radius()) + "\n";
  for (int i = 0; i < physical::kParams; ++i) {
    out += std::string(physical::names()[i]) + ": " + number(report.camera.params()[i]) + "\n";
  }
  out += "image_width: " + std::to_string(image_width) + "\n";
  out += "image_height: " + std::to_string(image_height) + "\n";
  out += "rms_px: " + number(report.rms_px) + "\n";
  out += "std:  # standard deviations from the inverse normal matrix (0: held fixed)\n";
  for (int i = 0; i < physical::kParams; ++i) {
    out += "  " + std::string(physical::names()[i]) + ": " + number(report.std_dev[i]) + "\n";
  }
  if (!report.covariance_ok) out += "std_note: " + quoted(report.covariance_message) + "\n";
  if (report.scale_held) {
    out +=
        "scale_note: \"a held at its nominal value: without the rim circle the corners do not "
        "tell the mirror's scale\"\n";
  }
  out += "comparison:  # the same corners, n residuals, p free parameters (6 per view)\n";
  out += "  unified: " + fit_yaml(report.unified) + "\n";
  out += "  physical: " + fit_yaml(report.physical) + "\n";
  out += "  verdict: " + quoted(report.verdict) + "\n";
  out += "images_used:\n";
  for (const ViewResult& view : report.views) {
    out += "  - {image: " + quoted(view.name) + ", rms_px: " + number(view.rms_px) + "}\n";
  }
  return out;
}

void write_calibration_yaml(const std::filesystem::path& file, const CalibrationReport& report,
                            int image_width, int image_height) {
  write_file_atomic(file, calibration_yaml(report, image_width, image_height));
}

CornersFile read_corners_file(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::load(file);
  CornersFile corners;
  corners.image_width = root.at("image_width").as_int(1, limits::kMaxImageSide);
  corners.image_height = root.at("image_height").as_int(1, limits::kMaxImageSide);
  check_image_size(corners.image_width, corners.image_height, root.file(), root.line(),
                   "image_width x image_height");
  if (const auto pp = root.find("principal_point")) {
    const std::vector<double> v = pp->as_doubles(2);
    corners.principal_point = Eigen::Vector2d(v[0], v[1]);
  }
  if (const auto board = root.find("board")) {
    BoardSpec b;
    b.cols = board->at("cols").as_int(2, limits::kMaxBoardCornersPerSide);
    b.rows = board->at("rows").as_int(2, limits::kMaxBoardCornersPerSide);
    b.square_m = board->at("square_m").as_double(1e-9, 1e3);
    corners.board = b;
  }
  const ConfigNode views = root.at("views");
  check_limit(static_cast<std::int64_t>(views.size()), limits::kMaxViews, root.file(), views.line(),
              "views (count)");
  for (const ConfigNode& item : views.items()) {
    CalibrationView view;
    view.name = item.at("image").as_string();
    for (const ConfigNode& corner : item.at("corners").items()) {
      const std::vector<double> uv = corner.as_doubles(2);
      view.corners_px.emplace_back(uv[0], uv[1]);
    }
    corners.views.push_back(view);
  }
  if (const auto rejected = root.find("rejected")) {
    for (const ConfigNode& item : rejected->items()) {
      corners.rejected.push_back({item.at("image").as_string(), item.at("reason").as_string()});
    }
  }
  root.check_all_used();
  return corners;
}

void write_corners_file(const std::filesystem::path& file, const CornersFile& corners) {
  std::string out = "# omni3d board corners (BoardSpec order: k = row * cols + col)\n";
  out += "image_width: " + std::to_string(corners.image_width) + "\n";
  out += "image_height: " + std::to_string(corners.image_height) + "\n";
  if (corners.principal_point) {
    out += "principal_point: [" + number(corners.principal_point->x()) + ", " +
           number(corners.principal_point->y()) + "]\n";
  }
  if (corners.board) {
    out += "board: {cols: " + std::to_string(corners.board->cols) +
           ", rows: " + std::to_string(corners.board->rows) +
           ", square_m: " + number(corners.board->square_m) + "}\n";
  }
  out += corners.views.empty() ? "views: []\n" : "views:\n";
  for (const CalibrationView& view : corners.views) {
    out += "  - image: " + quoted(view.name) + "\n    corners: [";
    for (size_t k = 0; k < view.corners_px.size(); ++k) {
      out += (k ? ", [" : "[") + number(view.corners_px[k].x()) + ", " +
             number(view.corners_px[k].y()) + "]";
    }
    out += "]\n";
  }
  if (!corners.rejected.empty()) out += "rejected:\n";
  for (const RejectedView& r : corners.rejected) {
    out += "  - {image: " + quoted(r.name) + ", reason: " + quoted(r.reason) + "}\n";
  }
  write_file_atomic(file, out);
}

}  // namespace omni3d::pipelines
