#include "omni3d/stereo/board_pairs.h"

#include <functional>
#include <string_view>

#include "omni3d/board/board_detect.h"
#include "omni3d/board/detect_images.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {

std::size_t pixel_hash(const cv::Mat& image) {
  const cv::Mat continuous = image.isContinuous() ? image : image.clone();
  return std::hash<std::string_view>()(std::string_view(
      reinterpret_cast<const char*>(continuous.data), continuous.total() * continuous.elemSize()));
}

// A stereo pair is two sensors' images: the same image (or an identical copy) on both sides
// would give a baseline of zero, silently.
void check_no_image_on_both_sides(const std::vector<std::filesystem::path>& low_files,
                                  const std::vector<std::filesystem::path>& high_files,
                                  const std::vector<std::size_t>& low_hashes,
                                  const std::vector<std::size_t>& high_hashes) {
  for (size_t i = 0; i < low_files.size(); ++i) {
    for (size_t j = 0; j < high_files.size(); ++j) {
      if (low_hashes[i] == high_hashes[j]) {
        throw InputError(high_files[j].string(), 0, "--high",
                         "has the same pixels as the --low image " + low_files[i].string() +
                             ": a stereo pair needs one image from each sensor");
      }
    }
  }
}

// Per file: the detected corners (nullopt when not found); *ambiguous[i]: their 180-degree order
// is not fixed by the board's colours (cols + rows even).
std::vector<std::optional<Corners>> detect_all(const std::vector<std::filesystem::path>& files,
                                               const BoardSpec& board,
                                               const std::optional<UnifiedCamera<double>>& camera,
                                               const BoardDetectionOptions& detection,
                                               std::vector<std::string>* skipped, cv::Mat* first,
                                               std::vector<std::size_t>* image_hashes,
                                               std::vector<bool>* ambiguous) {
  BoardDetectionOptions options = detection;
  options.camera = camera;
  const BoardDetector detector(board, options);
  std::vector<std::optional<Corners>> out;
  std::vector<cv::Size> sizes;
  for (const std::filesystem::path& file : files) {
    const cv::Mat image = read_image(file);
    if (first->empty()) *first = image;
    sizes.push_back(image.size());
    if (sizes.back() != sizes.front()) check_same_image_size(files, sizes);  // before detecting
    check_board_fits(board, image.size(), file);
    image_hashes->push_back(pixel_hash(image));
    const BoardDetection d = detector.detect(image);
    ambiguous->push_back(d.found && !d.order_unambiguous);
    if (!d.found) {
      skipped->push_back(file.string() + ": no board: " + d.reason);
      out.emplace_back();
    } else {
      out.emplace_back(d.corners_px);
    }
  }
  return out;
}

}  // namespace

BoardPairs detect_board_pairs(const std::vector<std::filesystem::path>& low_files,
                              const std::vector<std::filesystem::path>& high_files,
                              const BoardSpec& board,
                              const std::optional<UnifiedCamera<double>>& low_camera,
                              const std::optional<UnifiedCamera<double>>& high_camera,
                              const BoardDetectionOptions& detection) {
  if (low_files.size() != high_files.size()) {
    throw EstimationError("board pairs: " + std::to_string(low_files.size()) + " low images but " +
                          std::to_string(high_files.size()) + " high images");
  }
  check_view_count(low_files.size(), "--low");
  BoardPairs pairs;
  std::vector<std::size_t> low_hashes, high_hashes;
  std::vector<bool> low_ambiguous, high_ambiguous;
  pairs.low = detect_all(low_files, board, low_camera, detection, &pairs.skipped, &pairs.first_low,
                         &low_hashes, &low_ambiguous);
  pairs.high = detect_all(high_files, board, high_camera, detection, &pairs.skipped,
                          &pairs.first_high, &high_hashes, &high_ambiguous);
  check_no_image_on_both_sides(low_files, high_files, low_hashes, high_hashes);
  for (size_t i = 0; i < low_files.size(); ++i) {
    if (pairs.low[i] && pairs.high[i]) {
      pairs.views.push_back(
          {low_files[i].filename().string() + " + " + high_files[i].filename().string(),
           board.points(), *pairs.low[i], *pairs.high[i], low_ambiguous[i] || high_ambiguous[i]});
    }
  }
  return pairs;
}

}  // namespace omni3d
