#include "omni3d/board/multi_board.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "omni3d/board/opencv_sb.h"
#include "omni3d/io/error.h"
#include "views.h"

namespace omni3d {
namespace {

using board_views::apply;
using board_views::Camera;
using board_views::PerspectiveView;
using board_views::ring;

std::string size_text(int cols, int rows) {
  return std::to_string(cols) + "x" + std::to_string(rows);
}

// A grid of any size (>= min_side x min_side) in a view; its corners row-major, cols x rows.
struct ViewGrid {
  int cols = 0, rows = 0;
  std::vector<cv::Point2f> corners;
};

bool find_any_grid(const cv::Mat& gray8, int min_side, ViewGrid* grid) {
  const int flags = cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY |
                    cv::CALIB_CB_LARGER;
  cv::Mat meta;
  grid->corners.clear();
  if (!find_chessboard_corners_sb(gray8, cv::Size(min_side, min_side), &grid->corners, flags,
                                  &meta)) {
    return false;
  }
  grid->cols = meta.cols;
  grid->rows = meta.rows;
  return grid->cols * grid->rows == static_cast<int>(grid->corners.size()) && grid->cols > 0;
}

// Fills a polygon of `image` with the mean of the pixels in a band around it.
void blank_polygon(const std::vector<cv::Point>& polygon, cv::Mat* image) {
  cv::Mat mask(image->size(), CV_8U, cv::Scalar(0));
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255));
  cv::Mat band;
  cv::dilate(mask, band, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
  band -= mask;
  const double fill = cv::countNonZero(band) > 0 ? cv::mean(*image, band)[0] : 0.0;
  image->setTo(cv::Scalar(fill), mask);
}

std::vector<cv::Point> to_int(const std::vector<cv::Point2f>& points) {
  std::vector<cv::Point> out;
  out.reserve(points.size());
  for (const cv::Point2f& p : points) out.emplace_back(cvRound(p.x), cvRound(p.y));
  return out;
}

}  // namespace

std::string MultiBoardOptions::invalid_reason() const {
  if (const std::string why = views.invalid_reason(); !why.empty()) return "views: " + why;
  if (saddle_views < 0) return "saddle_views must be >= 0";
  if (rounds < 0) return "rounds must be >= 0";
  if (max_grids_per_view < 1) return "max_grids_per_view must be >= 1";
  if (!(margin_check_squares > 1.0 && margin_check_squares < 3.0)) {
    return "margin_check_squares must be in (1, 3)";
  }
  if (!(blank_squares >= margin_check_squares && blank_squares < 4.0)) {
    return "blank_squares must be in [margin_check_squares, 4)";
  }
  return "";
}

int MultiBoardDetection::found_count() const {
  return static_cast<int>(
      std::count_if(boards.begin(), boards.end(), [](const BoardDetection& b) { return b.found; }));
}

MultiBoardDetector::MultiBoardDetector(std::vector<ExpectedBoard> boards, MultiBoardOptions options)
    : boards_(std::move(boards)), options_(std::move(options)) {
  if (boards_.empty()) throw EstimationError("multi-board detection: no board expected");
  for (size_t i = 0; i < boards_.size(); ++i) {
    const BoardSpec& a = boards_[i].spec;
    if (const std::string why = undetectable_board_reason(a); !why.empty()) {
      throw EstimationError("multi-board detection: board '" + boards_[i].name + "': " + why);
    }
    for (size_t j = 0; j < i; ++j) {
      const BoardSpec& b = boards_[j].spec;
      if (std::minmax(a.cols, a.rows) == std::minmax(b.cols, b.rows)) {
        throw EstimationError("multi-board detection: boards '" + boards_[j].name + "' and '" +
                              boards_[i].name + "' have the same inner size " +
                              size_text(a.cols, a.rows) +
                              ": boards are identified by their size, make them distinct");
      }
    }
  }
  if (const std::string why = options_.invalid_reason(); !why.empty()) {
    throw std::invalid_argument("multi-board detection options: " + why);
  }
}

MultiBoardDetection MultiBoardDetector::detect(const cv::Mat& image) const {
  const BoardDetectionOptions& vo = options_.views;
  MultiBoardDetection result;
  result.boards.resize(boards_.size());
  const cv::Mat gray = to_gray_float(image);
  cv::Scalar mean, stddev;
  cv::meanStdDev(gray, mean, stddev);
  if (stddev[0] < 0.01) {
    for (BoardDetection& b : result.boards) b.reason = "the image has no contrast";
    return result;
  }
  std::optional<MirrorCircle> circle;
  std::string circle_note;
  const Camera camera = board_views::detection_camera(gray, vo, &circle, &circle_note);
  for (BoardDetection& b : result.boards) b.circle = circle;
  const bool mirrored = camera.gamma_u() * camera.gamma_v() < 0;
  int min_side = 1000;
  for (const ExpectedBoard& b : boards_) min_side = std::min({min_side, b.spec.cols, b.spec.rows});

  cv::Mat searched = gray.clone();      // found boards blanked
  std::map<std::string, int> rejected;  // reason -> count, reported in a fixed order
  int outside = 0;

  // Accepts a grid of a view when it names a missing board and passes the margin check.
  const auto accept = [&](const PerspectiveView& view, const cv::Mat& view_gray,
                          const ViewGrid& grid, const std::string& where) -> bool {
    int which = -1;
    bool transposed = false;
    for (size_t i = 0; i < boards_.size(); ++i) {
      const BoardSpec& s = boards_[i].spec;
      if (s.cols == grid.cols && s.rows == grid.rows) which = static_cast<int>(i);
      if (s.cols == grid.rows && s.rows == grid.cols) {
        which = static_cast<int>(i);
        transposed = true;
      }
    }
    const std::string name = size_text(grid.cols, grid.rows) + " grid";
    if (which < 0) {
      ++rejected[name + ": no expected board has this size"];
      return false;
    }
    if (result.boards[which].found) {
      ++rejected[name + ": '" + boards_[which].name + "' was already found"];
      return false;
    }
    const cv::Mat h = board_views::grid_homography(grid.cols, grid.rows, grid.corners);
    if (h.empty()) return false;
    if (const std::string why = board_views::margin_problem(view_gray, grid.cols, grid.rows, h,
                                                            options_.margin_check_squares);
        !why.empty()) {
      ++rejected[name + ": " + why];
      return false;
    }
    const BoardSpec& spec = boards_[which].spec;
    std::vector<Eigen::Vector2d> corners(grid.corners.size());
    for (int r = 0; r < grid.rows; ++r) {
      for (int c = 0; c < grid.cols; ++c) {
        const cv::Point2f& p = grid.corners[r * grid.cols + c];
        Eigen::Vector2d px;
        if (!camera.project(view.ray(p.x, p.y), &px) || !board_views::inside(gray, px, 1)) {
          ++outside;
          return false;
        }
        // Row-major cols x rows of the spec: a transposed grid's (r, c) is the spec's (c, r).
        corners[transposed ? spec.index(c, r) : spec.index(r, c)] = px;
      }
    }
    BoardDetection& d = result.boards[which];
    d.order_unambiguous = order_board_corners(gray, spec, mirrored, &corners);
    refine_detected_corners(gray, spec, vo, camera, &corners);  // as BoardDetector
    d.found = true;
    d.corners_px = std::move(corners);
    d.method = where;
    // Blank the board and its margin in the raw image searched next.
    std::vector<cv::Point2f> outline;
    for (const cv::Point2d& q : ring(grid.cols, grid.rows, options_.blank_squares, 3)) {
      Eigen::Vector2d px;
      const cv::Point2f at = apply(h, q.x, q.y);
      if (camera.project(view.ray(at.x, at.y), &px)) {
        outline.emplace_back(static_cast<float>(px.x()), static_cast<float>(px.y()));
      }
    }
    if (outline.size() >= 3) blank_polygon(to_int(outline), &searched);
    return true;
  };

  // Searches one view until it yields no grid; returns the number of boards accepted.
  const auto search_view = [&](const PerspectiveView& view, const std::string& where) {
    ++result.views_searched;
    cv::Mat view_gray = board_views::render_view(searched, camera, view);
    int accepted = 0;
    for (int k = 0; k < options_.max_grids_per_view; ++k) {
      ViewGrid grid;
      if (!find_any_grid(board_views::to_8bit(view_gray), min_side, &grid)) break;
      if (accept(view, view_gray, grid, where)) ++accepted;
      // Blank the grid in the view (accepted or not) to look for another one.
      const cv::Mat h = board_views::grid_homography(grid.cols, grid.rows, grid.corners);
      if (h.empty()) break;
      std::vector<cv::Point2f> outline;
      for (const cv::Point2d& q : ring(grid.cols, grid.rows, options_.blank_squares, 3)) {
        outline.push_back(apply(h, q.x, q.y));
      }
      blank_polygon(to_int(outline), &view_gray);
    }
    return accepted;
  };
  const auto all_found = [&] { return result.found_count() == static_cast<int>(boards_.size()); };

  const double gamma = std::abs(camera.gamma_u());
  for (int round = 0; round < options_.rounds && !all_found(); ++round) {
    const int missing = static_cast<int>(boards_.size()) - result.found_count();
    int accepted = 0;
    for (const Eigen::Vector3d& ahead :
         board_views::candidate_directions(searched, camera, options_.saddle_views + missing)) {
      const double fov = vo.candidate_fov_deg;
      const int size =
          static_cast<int>(2 * vo.candidate_zoom * gamma * std::tan(0.5 * fov * M_PI / 180));
      std::ostringstream where;
      where << "view at a saddle cluster (azimuth "
            << std::lround(std::atan2(ahead.y(), ahead.x()) * 180 / M_PI) << " deg, Zs "
            << std::setprecision(2) << ahead.z() << ", round " << round + 1 << ")";
      accepted +=
          search_view(board_views::make_view(ahead, fov, std::clamp(size, 64, 2048)), where.str());
      if (all_found()) break;
    }
    if (accepted == 0) break;
  }
  for (double zs : vo.view_zs) {
    for (int i = 0; i < vo.view_count && !all_found(); ++i) {
      const double azimuth = 2 * M_PI * i / vo.view_count;
      std::ostringstream where;
      where << "perspective view (azimuth " << std::lround(azimuth * 180 / M_PI) << " deg, Zs "
            << zs << ")";
      search_view(board_views::make_view(board_views::direction(azimuth, zs), vo.view_fov_deg,
                                         vo.view_size_px),
                  where.str());
    }
  }

  for (const auto& [why, count] : rejected) {
    result.rejected.push_back(why + (count > 1 ? " (x" + std::to_string(count) + ")" : ""));
  }
  std::ostringstream seen;
  for (const std::string& r : result.rejected) seen << "; " << r;
  if (outside > 0) seen << "; " << outside << " grid(s) mapped outside the image";
  for (size_t i = 0; i < boards_.size(); ++i) {
    BoardDetection& d = result.boards[i];
    if (d.found) continue;
    d.reason = "no " + size_text(boards_[i].spec.cols, boards_[i].spec.rows) +
               " board with a light margin found in " + std::to_string(result.views_searched) +
               " views" + circle_note + seen.str() +
               "; check that the whole board and its margin are visible and not too small";
  }
  return result;
}

}  // namespace omni3d
