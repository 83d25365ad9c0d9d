#include "omni3d/pipelines/detect_images.h"

#include <algorithm>

#include "omni3d/calib/view_checks.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"

namespace omni3d::pipelines {

CornersFile detect_boards_in_images(const std::vector<std::filesystem::path>& images,
                                    const BoardSpec& board, const BoardDetectionOptions& options,
                                    int threads, const std::function<void()>& on_image) {
  if (images.empty()) throw FlagError("--images", "no images given");
  check_view_count(images.size(), "--images");
  const BoardDetector detector(board, options);
  std::vector<BoardDetection> detections(images.size());
  std::vector<std::optional<MirrorCircle>> circles(images.size());
  std::vector<cv::Size> sizes(images.size());
  for_each_image_in_parallel(images.size(), threads, [&](size_t i) {
    const cv::Mat image = read_image(images[i]);
    sizes[i] = image.size();
    check_board_fits(board, image.size(), images[i]);
    detections[i] = detector.detect(image);
    circles[i] = image_circle(detections[i].circle, image, i, options);
    if (on_image) on_image();
  });

  for (size_t i = 1; i < images.size(); ++i) {
    check_same_image_size(images[i], sizes[i], images[0], sizes[0]);
  }
  CornersFile corners;
  corners.board = board;
  corners.image_width = sizes[0].width;
  corners.image_height = sizes[0].height;
  for (size_t i = 0; i < images.size(); ++i) {
    const BoardDetection& d = detections[i];
    if (d.found) {
      corners.views.push_back({images[i].string(), d.corners_px});
    } else {
      corners.rejected.push_back({images[i].string(), "no board: " + d.reason});
    }
  }
  const std::optional<MirrorCircle> circle = set_mirror_circle(circles);
  corners.principal_point =
      circle ? circle->centre
             : Eigen::Vector2d((corners.image_width - 1) / 2.0, (corners.image_height - 1) / 2.0);
  return corners;
}

std::optional<MirrorCircle> image_circle(const std::optional<MirrorCircle>& detected,
                                         const cv::Mat& image, size_t index,
                                         const BoardDetectionOptions& options) {
  if (detected || index >= kCircleImages || options.camera) return detected;
  return find_mirror_circle(to_gray_float(image));
}

std::optional<MirrorCircle> set_mirror_circle(
    const std::vector<std::optional<MirrorCircle>>& circles) {
  std::vector<double> u, v, radius;
  for (const std::optional<MirrorCircle>& c : circles) {
    if (!c) continue;
    u.push_back(c->centre.x());
    v.push_back(c->centre.y());
    radius.push_back(c->radius_px);
  }
  if (u.empty()) return std::nullopt;
  const auto median = [](std::vector<double>& values) {
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
  };
  return MirrorCircle{Eigen::Vector2d(median(u), median(v)), median(radius), 0.0};
}

}  // namespace omni3d::pipelines
