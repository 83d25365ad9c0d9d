#include "omni3d/calib/detect_images.h"

#include <algorithm>

#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/parallel.h"

namespace omni3d {

void for_each_image_in_parallel(size_t count, int threads,
                                const std::function<void(size_t)>& work) {
  for_each_index_in_parallel(count, threads, work);
}

void check_view_count(size_t count, const std::string& flag) {
  check_limit(static_cast<std::int64_t>(count), limits::kMaxViews, "command line", 0,
              flag + " (images)");
}

void check_same_image_size(const std::vector<std::filesystem::path>& files,
                           const std::vector<cv::Size>& sizes) {
  for (size_t i = 1; i < sizes.size(); ++i) {
    if (sizes[i] != sizes[0]) {
      throw InputError(files[i].string(), 0, "",
                       "image size " + std::to_string(sizes[i].width) + "x" +
                           std::to_string(sizes[i].height) + " differs from " + files[0].string() +
                           "'s " + std::to_string(sizes[0].width) + "x" +
                           std::to_string(sizes[0].height));
    }
  }
}

void check_board_fits(const BoardSpec& board, const cv::Size& image_size,
                      const std::filesystem::path& file) {
  check_limit(static_cast<std::int64_t>(image_size.area()), limits::kMaxBoardSearchPixels,
              file.string(), 0, "image size (pixels searched for a board)");
  const int squares = std::max(board.cols, board.rows) + 1;
  const int side = std::max(image_size.width, image_size.height);
  if (squares * limits::kMinPixelsPerSquare > side) {
    throw InputError(file.string(), 0, "",
                     "a board of " + std::to_string(board.cols) + "x" + std::to_string(board.rows) +
                         " inner corners cannot be seen in a " + std::to_string(image_size.width) +
                         "x" + std::to_string(image_size.height) + " image (" +
                         std::to_string(squares) + " squares of at least " +
                         std::to_string(limits::kMinPixelsPerSquare) + " pixels)");
  }
}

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

  check_same_image_size(images, sizes);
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

}  // namespace omni3d
