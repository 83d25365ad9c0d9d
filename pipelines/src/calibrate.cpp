#include "omni3d/pipelines/calibrate.h"

#include <algorithm>

#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"

namespace omni3d::pipelines {

std::vector<std::filesystem::path> expand_images(const std::vector<std::string>& args) {
  std::vector<std::filesystem::path> images;
  for (const std::string& arg : args) {
    if (!std::filesystem::is_directory(arg)) {
      images.emplace_back(arg);
      continue;
    }
    std::vector<std::filesystem::path> in_folder;
    for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(arg)) {
      if (is_image_file_name(entry.path())) in_folder.push_back(entry.path());
    }
    if (in_folder.empty()) throw InputError(arg, 0, "--images", "the folder holds no images");
    std::sort(in_folder.begin(), in_folder.end());
    images.insert(images.end(), in_folder.begin(), in_folder.end());
  }
  return images;
}

CalibrationReport calibrate_corners(const CornersFile& corners, const BoardSpec& board,
                                    CalibrationOptions options,
                                    const std::optional<Eigen::Vector2d>& principal_point) {
  options.init.principal_point =
      principal_point ? *principal_point
      : corners.principal_point
          ? *corners.principal_point
          : Eigen::Vector2d((corners.image_width - 1) / 2.0, (corners.image_height - 1) / 2.0);
  CalibrationReport report = calibrate(corners.views, board, options);
  report.rejected.insert(report.rejected.begin(), corners.rejected.begin(), corners.rejected.end());
  return report;
}

}  // namespace omni3d::pipelines
