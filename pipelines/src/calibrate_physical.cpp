#include "omni3d/pipelines/calibrate_physical.h"

#include <filesystem>
#include <iostream>
#include <optional>

#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/image_io.h"

namespace omni3d::pipelines {
namespace {

// The border circle found in the first image used (when it is a file: not from a corners file).
std::optional<RimObservation> rim_in_first_image(const CalibrationReport& unified,
                                                 double sigma_px) {
  const std::string& first = unified.views.front().name;
  std::string why = "no image file (corners given)";
  if (std::filesystem::is_regular_file(first)) {
    if (const auto circle = find_mirror_circle(to_gray_float(read_image(first)), &why)) {
      return RimObservation{circle->centre, circle->radius_px, sigma_px};
    }
  }
  std::cerr << "note: no rim circle (" << why
            << "): the physical fit rests on the corners alone (give --rim-circle U,V,R)\n";
  return std::nullopt;
}

}  // namespace

void calibrate_physical_views(const CalibrationReport& unified, const CornersFile& corners,
                              const BoardSpec& board, PhysicalCalibrateOptions options,
                              const std::string& out, bool verbose) {
  if (!options.fit.rim) options.fit.rim = rim_in_first_image(unified, options.rim_sigma_px);
  const PhysicalCalibrationReport report =
      calibrate_physical(unified, corners.views, board, options.fit);
  write_file_atomic(out,
                    physical_calibration_yaml(report, corners.image_width, corners.image_height));
  std::cout << (verbose ? report.full() : report.brief() + "\n");
  if (!report.covariance_ok) std::cerr << "warning: " << report.covariance_message << "\n";
  if (report.scale_held) {
    std::cerr << "note: a held at its nominal value: without the rim circle the corners do not "
                 "tell the mirror's scale, so only its shape (b / a) was fitted\n";
  }
  std::cout << "wrote " << out << "\n";
}

}  // namespace omni3d::pipelines
