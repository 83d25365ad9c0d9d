#include "omni3d/stereo/board_pairs.h"

#include <functional>
#include <string_view>
#include <tuple>

#include "omni3d/board/board_detect.h"
#include "omni3d/calib/view_checks.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

std::size_t pixel_hash(const cv::Mat& image) {
  const cv::Mat continuous = image.isContinuous() ? image : image.clone();
  return std::hash<std::string_view>()(std::string_view(
      reinterpret_cast<const char*>(continuous.data), continuous.total() * continuous.elemSize()));
}

// A stereo pair is two sensors' images: the same image (or an identical copy) on both sides
// would give a baseline of zero, silently.
void check_not_on_the_other_side(const std::string& file, std::size_t hash,
                                 const std::vector<std::string>& other_files,
                                 const std::vector<std::size_t>& other_hashes, bool file_is_high) {
  for (size_t i = 0; i < other_files.size(); ++i) {
    if (other_hashes[i] != hash) continue;
    const std::string& high = file_is_high ? file : other_files[i];
    const std::string& low = file_is_high ? other_files[i] : file;
    throw InputError(high, 0, "--high",
                     "has the same pixels as the --low image " + low +
                         ": a stereo pair needs one image from each sensor");
  }
}

BoardDetectionOptions with_camera(BoardDetectionOptions options,
                                  const std::optional<UnifiedCamera<double>>& camera) {
  options.camera = camera;
  return options;
}

}  // namespace

BoardPairDetector::BoardPairDetector(const BoardSpec& board,
                                     const std::optional<UnifiedCamera<double>>& low_camera,
                                     const std::optional<UnifiedCamera<double>>& high_camera,
                                     const BoardDetectionOptions& detection)
    : board_(board),
      low_(BoardDetector(board, with_camera(detection, low_camera))),
      high_(BoardDetector(board, with_camera(detection, high_camera))) {}

void BoardPairDetector::add(const std::string& low_file, const std::string& high_file,
                            const cv::Mat& low_image, const cv::Mat& high_image,
                            const std::string& view_name) {
  check_view_count(low_.files.size() + 1, "--low");
  for (auto [side, file, image] :
       {std::tuple{&low_, &low_file, &low_image}, std::tuple{&high_, &high_file, &high_image}}) {
    side->files.push_back(*file);
    side->sizes.push_back(image->size());
    check_same_image_size(*file, side->sizes.back(), side->files.front(), side->sizes.front());
    check_board_fits(board_, image->size(), *file);
    side->hashes.push_back(pixel_hash(*image));
  }
  check_not_on_the_other_side(low_file, low_.hashes.back(), high_.files, high_.hashes, false);
  check_not_on_the_other_side(high_file, high_.hashes.back(), low_.files, low_.hashes, true);
  detect(low_, low_image);
  detect(high_, high_image);
  if (low_.corners.back() && high_.corners.back()) {
    views_.push_back({view_name, board_.points(), *low_.corners.back(), *high_.corners.back(),
                      low_.ambiguous.back() || high_.ambiguous.back()});
  }
}

void BoardPairDetector::detect(Side& side, const cv::Mat& image) {
  if (side.first.empty()) side.first = image;
  const BoardDetection d = side.detector.detect(image);
  side.ambiguous.push_back(d.found && !d.order_unambiguous);
  if (!d.found) {
    side.skipped.push_back(side.files.back() + ": no board: " + d.reason);
    side.corners.emplace_back();
  } else {
    side.corners.emplace_back(d.corners_px);
  }
}

BoardPairs BoardPairDetector::pairs() const {
  BoardPairs pairs;
  pairs.views = views_;
  pairs.low = low_.corners;
  pairs.high = high_.corners;
  pairs.skipped = low_.skipped;
  pairs.skipped.insert(pairs.skipped.end(), high_.skipped.begin(), high_.skipped.end());
  pairs.first_low = low_.first;
  pairs.first_high = high_.first;
  return pairs;
}

}  // namespace omni3d
