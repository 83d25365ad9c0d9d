#include "omni3d/pipelines/detect_images.h"

#include <algorithm>

#include "omni3d/calib/view_checks.h"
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
  std::vector<cv::Size> sizes(images.size());
  for_each_image_in_parallel(images.size(), threads, [&](size_t i) {
    const cv::Mat image = read_image(images[i]);
    sizes[i] = image.size();
    check_board_fits(board, image.size(), images[i]);
    detections[i] = detector.detect(image);
    if (on_image) on_image();
  });

  for (size_t i = 1; i < images.size(); ++i) {
    check_same_image_size(images[i], sizes[i], images[0], sizes[0]);
  }
  CornersFile corners;
  corners.board = board;
  corners.image_width = sizes[0].width;
  corners.image_height = sizes[0].height;
  std::vector<double> centre_u, centre_v;
  for (size_t i = 0; i < images.size(); ++i) {
    const BoardDetection& d = detections[i];
    if (d.circle) {
      centre_u.push_back(d.circle->centre.x());
      centre_v.push_back(d.circle->centre.y());
    }
    if (d.found) {
      corners.views.push_back({images[i].string(), d.corners_px});
    } else {
      corners.rejected.push_back({images[i].string(), "no board: " + d.reason});
    }
  }
  if (!centre_u.empty()) {
    const size_t mid = centre_u.size() / 2;
    std::nth_element(centre_u.begin(), centre_u.begin() + mid, centre_u.end());
    std::nth_element(centre_v.begin(), centre_v.begin() + mid, centre_v.end());
    corners.principal_point = Eigen::Vector2d(centre_u[mid], centre_v[mid]);
  } else {
    corners.principal_point =
        Eigen::Vector2d((corners.image_width - 1) / 2.0, (corners.image_height - 1) / 2.0);
  }
  return corners;
}

}  // namespace omni3d::pipelines
