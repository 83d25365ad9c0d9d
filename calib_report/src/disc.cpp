#include <algorithm>

#include "omni3d/calib_report/calib_report.h"
#include "omni3d/image/mirror_circle.h"

namespace omni3d::calib_report {

Disc image_disc(const cv::Mat& image, const std::string& name, const UnifiedCamera<double>& camera,
                int width, int height) {
  std::string why = "no image";
  if (!image.empty()) {
    if (const auto circle = find_mirror_circle(to_gray_float(image), &why)) {
      return {circle->centre, circle->radius_px, "the mirror's border circle in " + name};
    }
  }
  const Eigen::Vector2d c(camera.u0(), camera.v0());
  const double radius =
      std::max(1.0, std::min({c.x(), c.y(), width - 1 - c.x(), height - 1 - c.y()}));
  return {c, radius,
          "about the principal point to the nearest image border: no mirror border circle (" + why +
              ")"};
}

}  // namespace omni3d::calib_report
