#pragma once
// Board corners in pairs of images (low, high) for stereo calibration: the board is detected in
// each image (omni3d_board's BoardDetector); a pair becomes a StereoView when both detections
// succeed (with order_ambiguous set when the board's 180-degree order is not fixed by its
// colours: calibrate_stereo resolves it, board_order.h). Pairs left out are listed with the
// reason.
//
//   BoardPairDetector detector(board, low_cam, high_cam);
//   detector.add("a_low.png", "a_high.png", low_image, high_image, "a");   // ... for every pair
//   calibrate_stereo(low, high, detector.pairs().views, {});   // pairs.skipped: "file: reason"
//
// No file is read here: the names only name the images in messages. Pairs of image files
// (pipelines::detect_board_pairs) and pairs that come one at a time (a replay, a live rig) are
// loops over BoardPairDetector in pipelines/stereo_calibrate.h: the same checks, the same views.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "omni3d/board/board.h"
#include "omni3d/board/board_detect.h"
#include "omni3d/model/unified_camera.h"
#include "omni3d/stereo/stereo_calibration.h"

namespace omni3d {

using Corners = std::vector<Eigen::Vector2d>;

struct BoardPairs {
  std::vector<StereoView> views;                  // pairs seen in both images
  std::vector<std::optional<Corners>> low, high;  // per image, nullopt when not usable
  std::vector<std::string> skipped;               // "file: reason" per unusable image
  cv::Mat first_low, first_high;                  // first image of each sensor (principal point)
};

// Detects the board in pairs added one at a time, with two detectors made once. Every pair gets
// the checks of the whole set so far before its board is searched for: at most
// limits::kMaxViews pairs, every image of a sensor the size of that sensor's first, no image's
// pixels on both sides (a baseline of zero); each an InputError naming the file.
class BoardPairDetector {
 public:
  BoardPairDetector(const BoardSpec& board, const std::optional<UnifiedCamera<double>>& low_camera,
                    const std::optional<UnifiedCamera<double>>& high_camera,
                    const BoardDetectionOptions& detection = {});
  // The pair of images named low_file and high_file (the names of the messages); its StereoView,
  // when the board is found in both, is named view_name.
  void add(const std::string& low_file, const std::string& high_file, const cv::Mat& low_image,
           const cv::Mat& high_image, const std::string& view_name);
  // The pairs so far; skipped lists the low images' reasons, then the high images'.
  BoardPairs pairs() const;

 private:
  struct Side {
    explicit Side(BoardDetector d) : detector(std::move(d)) {}
    BoardDetector detector;
    std::vector<std::string> files;
    std::vector<cv::Size> sizes;
    std::vector<std::size_t> hashes;
    std::vector<std::optional<Corners>> corners;
    std::vector<bool> ambiguous;
    std::vector<std::string> skipped;
    cv::Mat first;
  };
  static void detect(Side& side, const cv::Mat& image);

  BoardSpec board_;
  Side low_, high_;
  std::vector<StereoView> views_;
};

}  // namespace omni3d
