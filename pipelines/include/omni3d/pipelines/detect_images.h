#pragma once
// Board detection over a set of image files, for calibration: every image is read (an unreadable
// image is an InputError naming it), all must have the same size, the board is detected in each
// (images without one are listed with the reason), and the principal point guess is the centre
// of the set's mirror circle (set_mirror_circle; the image centre when no circle is found). The
// checks are calib/view_checks.h's.
//
//   CornersFile corners = detect_boards_in_images(paths, board, {}, /*threads=*/2);
//   write_corners_file("corners.yaml", corners);   // calib_files.h
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "omni3d/board/board_detect.h"
#include "omni3d/pipelines/calib_files.h"

namespace omni3d::pipelines {

// Results do not depend on `threads` (each image is independent, results kept in input order).
// `on_image`, when given, is called once per image searched (from the worker threads: it must be
// thread-safe, as omni3d::ProgressLine::step is).
CornersFile detect_boards_in_images(const std::vector<std::filesystem::path>& images,
                                    const BoardSpec& board, const BoardDetectionOptions& options,
                                    int threads = 1,
                                    const std::function<void()>& on_image = nullptr);

// The first images of a set, in which image_circle looks for the mirror circle itself.
inline constexpr size_t kCircleImages = 3;

// Image `index` of a set's mirror circle, for the set's (set_mirror_circle): the detection's own
// (`detected`: BoardDetection::circle), else, in the set's first kCircleImages images and where the
// detector looks for one at all (no options.camera), find_mirror_circle's in `image`. BoardDetector
// does not look for it where the classic detector finds the board (BoardDetection::circle), so a
// set the classic detector finds whole gets its circle from its first images, at most kCircleImages
// find_mirror_circle calls (1.4-1.7 ms each on tests/data/realdata's images) rather than one per
// image.
std::optional<MirrorCircle> image_circle(const std::optional<MirrorCircle>& detected,
                                         const cv::Mat& image, size_t index,
                                         const BoardDetectionOptions& options);

// A set's mirror circle from its images' (image_circle, empty where none): the median of each of
// centre.x, centre.y and radius_px (the upper one of an even count), inlier_fraction 0; empty
// when no image has one. The circle is the optics', the same in every image of a set: the
// median of a few is a start as good as that of all (docs/realdata.md, circlelazy).
std::optional<MirrorCircle> set_mirror_circle(
    const std::vector<std::optional<MirrorCircle>>& circles);

}  // namespace omni3d::pipelines
