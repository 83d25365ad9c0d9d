#include "omni3d/camera_files/conversions.h"

#include <sstream>
#include <stdexcept>

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;

void require_zero(const Camera& camera, int index, const std::string& format) {
  const double value = camera.params()[index];
  if (value != 0.0) {
    std::ostringstream msg;
    msg.precision(17);
    msg << Camera::names()[index] << " = " << value << " cannot be converted to " << format
        << " (it has no such parameter)";
    throw std::invalid_argument(msg.str());
  }
}

void require_valid(const Camera& camera, const std::string& what) {
  const std::string reason = camera.invalid_reason();
  if (!reason.empty()) throw std::invalid_argument(what + ": " + reason);
}

}  // namespace

OmnidirParams to_omnidir(const Camera& camera) {
  require_valid(camera, "camera for OpenCV omnidir");
  require_zero(camera, Camera::kK5, "OpenCV omnidir");
  const auto& p = camera.params();
  OmnidirParams out;
  out.xi = p[Camera::kXi];
  out.K = cv::Matx33d(p[Camera::kGammaU], p[Camera::kGammaU] * p[Camera::kAlpha], p[Camera::kU0],
                      0.0, p[Camera::kGammaV], p[Camera::kV0],  //
                      0.0, 0.0, 1.0);
  out.D = cv::Vec4d(p[Camera::kK1], p[Camera::kK2], p[Camera::kK3], p[Camera::kK4]);
  return out;
}

Camera from_omnidir(const OmnidirParams& in) {
  const cv::Matx33d& K = in.K;
  if (K(1, 0) != 0.0 || K(2, 0) != 0.0 || K(2, 1) != 0.0 || K(2, 2) != 1.0) {
    throw std::invalid_argument("OpenCV omnidir K must be [fx s cx; 0 fy cy; 0 0 1]");
  }
  Camera::VecN p = Camera::VecN::Zero();
  p[Camera::kXi] = in.xi;
  p[Camera::kK1] = in.D[0];
  p[Camera::kK2] = in.D[1];
  p[Camera::kK3] = in.D[2];  // p1
  p[Camera::kK4] = in.D[3];  // p2
  p[Camera::kGammaU] = K(0, 0);
  p[Camera::kAlpha] = K(0, 0) != 0.0 ? K(0, 1) / K(0, 0) : 0.0;
  p[Camera::kGammaV] = K(1, 1);
  p[Camera::kU0] = K(0, 2);
  p[Camera::kV0] = K(1, 2);
  Camera camera(p);
  require_valid(camera, "OpenCV omnidir parameters");
  return camera;
}

KalibrOmniRadtan to_kalibr(const Camera& camera) {
  require_valid(camera, "camera for Kalibr");
  require_zero(camera, Camera::kK5, "Kalibr omni-radtan");
  require_zero(camera, Camera::kAlpha, "Kalibr omni-radtan");
  const auto& p = camera.params();
  KalibrOmniRadtan out;
  out.intrinsics = {p[Camera::kXi], p[Camera::kGammaU], p[Camera::kGammaV], p[Camera::kU0],
                    p[Camera::kV0]};
  out.distortion = {p[Camera::kK1], p[Camera::kK2], p[Camera::kK3], p[Camera::kK4]};
  return out;
}

Camera from_kalibr(const KalibrOmniRadtan& in) {
  Camera::VecN p = Camera::VecN::Zero();
  p[Camera::kXi] = in.intrinsics[0];
  p[Camera::kGammaU] = in.intrinsics[1];
  p[Camera::kGammaV] = in.intrinsics[2];
  p[Camera::kU0] = in.intrinsics[3];
  p[Camera::kV0] = in.intrinsics[4];
  p[Camera::kK1] = in.distortion[0];
  p[Camera::kK2] = in.distortion[1];
  p[Camera::kK3] = in.distortion[2];  // r1 = OpenCV's p1
  p[Camera::kK4] = in.distortion[3];  // r2 = OpenCV's p2
  Camera camera(p);
  require_valid(camera, "Kalibr omni-radtan parameters");
  return camera;
}

}  // namespace omni3d
