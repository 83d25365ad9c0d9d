#pragma once
// Board corners in pairs of images (low, high) for stereo calibration: the board is detected in
// each image (omni3d_board's BoardDetector); a pair becomes a StereoView when both detections
// succeed (with order_ambiguous set when the board's 180-degree order is not fixed by its
// colours: calibrate_stereo resolves it, board_order.h). Pairs left out are listed with the
// reason.
//
//   BoardPairs pairs = detect_board_pairs(low_files, high_files, board, low_cam, high_cam);
//   calibrate_stereo(low, high, pairs.views, {});   // pairs.skipped: "file: reason"
//
// Pairs that come one at a time (a replay, a live rig) go through BoardPairDetector, which
// detect_board_pairs is a loop over: the same checks, the same views.
#include <filesystem>
#include <functional>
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
  void add(const std::filesystem::path& low_file, const std::filesystem::path& high_file);
  // The pairs so far; skipped lists the low images' reasons, then the high images'.
  BoardPairs pairs() const;

 private:
  struct Side {
    explicit Side(BoardDetector d) : detector(std::move(d)) {}
    BoardDetector detector;
    std::vector<std::filesystem::path> files;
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

// Images are read with read_image (InputError when unreadable). The cameras, when given, guide
// the detector (else it uses its approximate model from the mirror circle). `detection`: the
// detector's other options (its camera is replaced by low_camera / high_camera). `on_pair`, when
// given, is called after each pair (a progress line).
BoardPairs detect_board_pairs(const std::vector<std::filesystem::path>& low_files,
                              const std::vector<std::filesystem::path>& high_files,
                              const BoardSpec& board,
                              const std::optional<UnifiedCamera<double>>& low_camera,
                              const std::optional<UnifiedCamera<double>>& high_camera,
                              const BoardDetectionOptions& detection = {},
                              const std::function<void()>& on_pair = nullptr);

}  // namespace omni3d
