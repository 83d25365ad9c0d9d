#pragma once
// The real sets of tests/data/realdata (board sizes from its README): three catadioptric ones,
// shared by the benchmarks that run on them (realdata_detect, corner_compare), two fisheye ones
// (no mirror, realdata_detect), and OpenCV's corners put in our board order.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "omni3d/board/board.h"
#include "omni3d/board/board_detect.h"

namespace omni3d {

struct RealSet {
  std::string prefix;  // the set's images are PREFIX*.jpg
  BoardSpec board;
  std::string folder = "ocamcalib";  // under tests/data/realdata
  bool mirror = true;                // seen through a mirror (false: calibrate --no-mirror)
};

inline const std::vector<RealSet> kRealSets = {
    {"MiniOmni", {11, 7, 0.03}}, {"KaidanOmni", {11, 7, 0.03}}, {"VMRImage", {7, 6, 0.03}}};
inline const std::vector<RealSet> kFisheyeSets = {
    {"Fisheye1_", {8, 6, 0.03}, "fisheye/Fisheye1", false},
    {"Fisheye190deg", {7, 6, 0.03}, "fisheye/Fisheye190deg", false}};

// The set's images in `dir`, sorted by name.
inline std::vector<std::filesystem::path> real_set_images(const std::filesystem::path& dir,
                                                          const std::string& prefix) {
  std::vector<std::filesystem::path> images;
  for (const std::filesystem::directory_entry& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && e.path().extension() == ".jpg") images.push_back(e.path());
  }
  std::sort(images.begin(), images.end());
  return images;
}

// OpenCV's corners (findChessboardCorners, findChessboardCornersSB) in BoardSpec order
// (order_board_corners; `mirrored`: the raw image is seen through a mirror).
inline std::vector<Eigen::Vector2d> in_board_order(const cv::Mat& gray, const BoardSpec& board,
                                                   const std::vector<cv::Point2f>& found,
                                                   bool mirrored = true) {
  std::vector<Eigen::Vector2d> corners;
  for (const cv::Point2f& p : found) corners.emplace_back(p.x, p.y);
  order_board_corners(gray, board, mirrored, &corners);
  return corners;
}

}  // namespace omni3d
