#include "omni3d/pipelines/stereo_calib_file.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "omni3d/camera_files/files.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"

namespace omni3d::pipelines {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

std::string vector_text(const double* v, int n) {
  std::string out = "[";
  for (int i = 0; i < n; ++i) out += (i ? ", " : "") + number(v[i]);
  return out + "]";
}

std::string intrinsics_std_text(const std::array<double, 11>& std_dev) {
  std::string out = "{";
  for (int i = 0; i < 11; ++i) {
    out +=
        std::string(i ? ", " : "") + UnifiedCamera<double>::names()[i] + ": " + number(std_dev[i]);
  }
  return out + "}";
}

}  // namespace

void write_stereo_calib(const std::filesystem::path& file, const StereoRig& rig,
                        const StereoCalibrationReport* report) {
  const Eigen::Quaterniond q = rig.high_from_low.rotation.normalized();
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const Eigen::Vector3d t = rig.high_from_low.translation;
  std::ostringstream s;
  s << "# omni3d stereo calibration: x_in_high = high_from_low * x_in_low (metres, radians, "
       "pixels)\n";
  s << "low:\n" << unified_camera_yaml(rig.low, 2);
  s << "high:\n" << unified_camera_yaml(rig.high, 2);
  s << "high_from_low:\n";
  s << "  rotation: {w: " << number(q.w()) << ", x: " << number(q.x()) << ", y: " << number(q.y())
    << ", z: " << number(q.z()) << "}\n";
  s << "  rotation_matrix:\n";
  for (int i = 0; i < 3; ++i) {
    const Eigen::RowVector3d row = r.row(i);
    s << "    - " << vector_text(row.data(), 3) << "\n";
  }
  s << "  translation_m: " << vector_text(t.data(), 3) << "\n";
  s << "baseline_m: " << number(t.norm()) << "\n";
  if (report) {
    s << "quality: {rms_px: " << number(report->rms_px)
      << ", rms_px_low: " << number(report->rms_px_low)
      << ", rms_px_high: " << number(report->rms_px_high)
      << ", corners_per_image: " << report->num_corners
      << ", views: " << report->low_from_board.size()
      << ", closed_form_rms_m: " << number(report->closed_form_rms_m) << "}\n";
    s << "std_dev:\n";
    s << "  available: " << (report->covariance_ok ? "true" : "false") << "\n";
    s << "  translation_m: " << vector_text(report->translation_std_m.data(), 3) << "\n";
    s << "  rotation_rad: " << vector_text(report->rotation_std_rad.data(), 3) << "\n";
    s << "  baseline_m: " << number(report->baseline_std_m) << "\n";
    s << "  low: " << intrinsics_std_text(report->low_intrinsics_std) << "\n";
    s << "  high: " << intrinsics_std_text(report->high_intrinsics_std) << "\n";
  }
  write_file_atomic(file, s.str());
}

StereoRig read_stereo_calib(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::load(file);
  StereoRig rig;
  rig.low = read_unified_camera(root.at("low"));
  rig.high = read_unified_camera(root.at("high"));
  const ConfigNode pose = root.at("high_from_low");
  const ConfigNode rotation = pose.at("rotation");
  const Eigen::Quaterniond q(rotation.at("w").as_double(), rotation.at("x").as_double(),
                             rotation.at("y").as_double(), rotation.at("z").as_double());
  if (std::abs(q.norm() - 1.0) > 1e-6) throw rotation.error("the quaternion is not unit");
  const std::vector<double> t = pose.at("translation_m")
                                    .as_doubles(3, -limits::kMaxRigTranslationM,
                                                limits::kMaxRigTranslationM);  // docs/LIMITS.md
  rig.high_from_low = Rigid3d(q, Eigen::Vector3d(t[0], t[1], t[2]));
  if (const auto matrix = pose.find("rotation_matrix")) {
    const std::vector<ConfigNode> rows = matrix->items();
    if (rows.size() != 3) throw matrix->error("needs 3 rows");
    const Eigen::Matrix3d r = rig.high_from_low.rotation.toRotationMatrix();
    for (int i = 0; i < 3; ++i) {
      const std::vector<double> row = rows[i].as_doubles(3);
      for (int j = 0; j < 3; ++j) {
        if (std::abs(row[j] - r(i, j)) > 1e-6) {
          throw rows[i].error("disagrees with the quaternion 'rotation'");
        }
      }
    }
  }
  if (const auto baseline = root.find("baseline_m")) {
    if (std::abs(baseline->as_double() - rig.baseline_m()) > 1e-9) {
      throw baseline->error("disagrees with |translation_m| = " + number(rig.baseline_m()));
    }
  }
  if (const auto quality = root.find("quality")) quality->mark_all_used();  // informative only
  if (const auto std_dev = root.find("std_dev")) std_dev->mark_all_used();
  root.check_all_used();
  return rig;
}

}  // namespace omni3d::pipelines
