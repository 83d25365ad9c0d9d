#pragma once
// The calibration of one sensor from images, a sequence's images or a corners file, as
// `omni3d calibrate` and the scenario's calibration stage run it: the images (a folder stands for
// its image files in name order), the boards detected in them (detect_boards_in_images,
// pipelines/detect_images.h), then calibrate() from the principal point guess.
//
//   const CornersFile corners = detect_boards_in_images(expand_images(args), board, {}, threads);
//   const CalibrationReport report = calibrate_corners(corners, board, options, std::nullopt);
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "omni3d/calib/calibration.h"
#include "omni3d/pipelines/calib_files.h"

namespace omni3d::pipelines {

// The --images arguments with each folder replaced by its image files (is_image_file_name) in
// name order; InputError naming a folder that holds none.
std::vector<std::filesystem::path> expand_images(const std::vector<std::string>& args);

// calibrate() on the corners' views from `principal_point`, else the corners' own guess (the
// mirror's border circle), else the image centre; the views the detection rejected are listed
// first in the report's rejected ones.
CalibrationReport calibrate_corners(const CornersFile& corners, const BoardSpec& board,
                                    CalibrationOptions options,
                                    const std::optional<Eigen::Vector2d>& principal_point);

}  // namespace omni3d::pipelines
