#include "views.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "omni3d/board/opencv_sb.h"

namespace omni3d::board_views {

cv::Mat to_8bit(const cv::Mat& gray_float) {
  cv::Mat out;
  gray_float.convertTo(out, CV_8U, 255.0);
  return out;
}

PerspectiveView make_view(const Eigen::Vector3d& ahead, double fov_deg, int size) {
  const double zs = ahead.z();
  // "Down" on screen is the sensor's +z (toward the camera, down in the world), so boards upright
  // in the world look upright; x = y cross z keeps the view a proper (non-mirrored) camera.
  const Eigen::Vector3d down = (Eigen::Vector3d::UnitZ() - zs * ahead).normalized();
  PerspectiveView view;
  view.sensor_from_view << down.cross(ahead), down, ahead;
  view.size = size;
  view.centre = (view.size - 1) / 2.0;
  view.focal = 0.5 * view.size / std::tan(0.5 * fov_deg * M_PI / 180);
  return view;
}

Eigen::Vector3d direction(double azimuth, double zs) {
  const double r = std::sqrt(std::max(0.0, 1 - zs * zs));
  return Eigen::Vector3d(r * std::cos(azimuth), r * std::sin(azimuth), zs);
}

cv::Mat render_view(const cv::Mat& gray, const Camera& camera, const PerspectiveView& view) {
  cv::Mat map_x(view.size, view.size, CV_32F), map_y(view.size, view.size, CV_32F);
  for (int y = 0; y < view.size; ++y) {
    for (int x = 0; x < view.size; ++x) {
      Eigen::Vector2d px(-1, -1);
      if (!camera.project(view.ray(x, y), &px)) px = Eigen::Vector2d(-1, -1);
      map_x.at<float>(y, x) = static_cast<float>(px.x());
      map_y.at<float>(y, x) = static_cast<float>(px.y());
    }
  }
  cv::Mat out;
  cv::remap(gray, out, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

cv::Size find_grid(const cv::Mat& gray8, const BoardSpec& board, GridMode mode,
                   std::vector<cv::Point2f>* found) {
  // The quick search has no CALIB_CB_ACCURACY: it upsamples the view to refine the corners, which
  // the detector refines again in the raw image (cornerSubPix, gnomonic patches), and without it
  // a search takes half the time (detect_bench, issue 12). The exhaustive search keeps it: on
  // small boards the upsampled image is what finds the grid (tests/data/realdata MiniOmni12).
  // The wide search (CALIB_CB_EXHAUSTIVE alone) costs the quick one's where both find the grid
  // and finds more: on tests/data/realdata KaidanOmni's raw images all 16 boards in 30-60 ms,
  // where the quick search misses 9 after 60-90 ms and the exhaustive one takes 250 ms.
  return find_grid(gray8, board,
                   cv::CALIB_CB_NORMALIZE_IMAGE |
                       (mode != GridMode::quick ? cv::CALIB_CB_EXHAUSTIVE : 0) |
                       (mode == GridMode::exhaustive ? cv::CALIB_CB_ACCURACY : 0),
                   found);
}

cv::Size find_grid(const cv::Mat& gray8, const BoardSpec& board, int flags,
                   std::vector<cv::Point2f>* found) {
  flags |= cv::CALIB_CB_LARGER;
  cv::Mat meta;
  if (!find_chessboard_corners_sb(gray8, cv::Size(board.cols, board.rows), found, flags, &meta) ||
      meta.empty()) {
    return {0, 0};
  }
  const cv::Size size(meta.cols, meta.rows);
  if (size.area() != static_cast<int>(found->size())) return {0, 0};
  return in_board_rows(board, size, found);
}

cv::Size in_board_rows(const BoardSpec& board, cv::Size size, std::vector<cv::Point2f>* grid) {
  if (size == cv::Size(board.rows, board.cols) && board.rows != board.cols) {
    // The board's rows along the grid's columns: transpose to board.cols per row
    // (order_board_corners then fixes the handedness).
    std::vector<cv::Point2f> transposed;
    for (int r = 0; r < board.rows; ++r) {
      for (int c = 0; c < board.cols; ++c) transposed.push_back((*grid)[c * board.rows + r]);
    }
    *grid = transposed;
    return {board.cols, board.rows};
  }
  return size;
}

// Directions (sensor frame) where checkerboard-like saddle points cluster, strongest first: the
// determinant of the Hessian of the blurred image is strongly negative at checker corners.
// Responses are binned by azimuth (the boards' natural spread in these images); each peak gives
// the mean bearing of its responses.
std::vector<Eigen::Vector3d> candidate_directions(const cv::Mat& gray, const Camera& camera,
                                                  int max_candidates) {
  cv::Mat smooth, ixx, iyy, ixy;
  cv::GaussianBlur(gray, smooth, cv::Size(0, 0), 1.0);
  cv::Sobel(smooth, ixx, CV_32F, 2, 0, 3);
  cv::Sobel(smooth, iyy, CV_32F, 0, 2, 3);
  cv::Sobel(smooth, ixy, CV_32F, 1, 1, 3);
  cv::Mat saddle = ixy.mul(ixy) - ixx.mul(iyy);  // > 0 at saddles
  double strongest = 0;
  cv::minMaxLoc(saddle, nullptr, &strongest);
  if (!(strongest > 0)) return {};
  constexpr int kBins = 36;
  std::vector<double> weight(kBins, 0.0);
  std::vector<Eigen::Vector3d> sum(kBins, Eigen::Vector3d::Zero());
  for (int v = 0; v < gray.rows; ++v) {
    const float* row = saddle.ptr<float>(v);
    for (int u = 0; u < gray.cols; ++u) {
      if (row[u] < 0.1 * strongest) continue;
      Eigen::Vector3d ray;
      if (!camera.lift(Eigen::Vector2d(u, v), &ray)) continue;
      const double azimuth = std::atan2(ray.y(), ray.x()) + M_PI;
      const int bin = std::min(kBins - 1, static_cast<int>(azimuth / (2 * M_PI) * kBins));
      weight[bin] += row[u];
      sum[bin] += row[u] * ray;
    }
  }
  std::vector<Eigen::Vector3d> directions;
  for (int c = 0; c < max_candidates; ++c) {
    // The strongest window of three bins; then clear it (and its neighbours) for the next peak.
    int best = -1;
    double best_weight = 0;
    for (int b = 0; b < kBins; ++b) {
      const double w = weight[(b + kBins - 1) % kBins] + weight[b] + weight[(b + 1) % kBins];
      if (w > best_weight) std::tie(best, best_weight) = std::make_pair(b, w);
    }
    if (best < 0) break;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    for (int d = -2; d <= 2; ++d) {
      const int b = (best + d + kBins) % kBins;
      if (std::abs(d) <= 1) direction += sum[b];
      weight[b] = 0;
    }
    if (direction.norm() > 0) directions.push_back(direction.normalized());
  }
  return directions;
}

bool inside(const cv::Mat& image, const Eigen::Vector2d& px, double margin) {
  return px.x() >= margin && px.y() >= margin && px.x() <= image.cols - 1 - margin &&
         px.y() <= image.rows - 1 - margin;
}

Camera detection_camera(const cv::Mat& gray, const BoardDetectionOptions& options,
                        std::optional<MirrorCircle>* circle, std::string* note) {
  if (options.camera) return *options.camera;
  std::string why;
  *circle = find_mirror_circle(gray, &why);
  if (*circle) return approximate_camera(**circle, options.rim_zs, options.mirror_reflection);
  *note = " (no mirror circle: " + why + "; image centre used)";
  return guessed_camera(gray.size(), options);
}

Camera guessed_camera(cv::Size image, const BoardDetectionOptions& options) {
  if (options.camera) return *options.camera;
  const MirrorCircle inscribed{Eigen::Vector2d((image.width - 1) / 2.0, (image.height - 1) / 2.0),
                               0.5 * std::min(image.width, image.height), 0.0};
  return approximate_camera(inscribed, options.rim_zs, options.mirror_reflection);
}

cv::Mat grid_homography(int cols, int rows, const std::vector<cv::Point2f>& corners) {
  std::vector<cv::Point2f> units;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) units.emplace_back(static_cast<float>(c), r);
  }
  return cv::findHomography(units, corners, 0);
}

cv::Point2f apply(const cv::Mat& h, double x, double y) {
  const double w = h.at<double>(2, 0) * x + h.at<double>(2, 1) * y + h.at<double>(2, 2);
  return cv::Point2f(
      static_cast<float>((h.at<double>(0, 0) * x + h.at<double>(0, 1) * y + h.at<double>(0, 2)) /
                         w),
      static_cast<float>((h.at<double>(1, 0) * x + h.at<double>(1, 1) * y + h.at<double>(1, 2)) /
                         w));
}

double sample(const cv::Mat& gray, const cv::Point2f& at) {
  cv::Mat patch;
  cv::getRectSubPix(gray, cv::Size(1, 1), at, patch, CV_32F);
  return patch.at<float>(0, 0);
}

std::vector<cv::Point2d> ring(int cols, int rows, double out, int per_square) {
  std::vector<cv::Point2d> points;
  const double x0 = -out, y0 = -out, x1 = cols - 1 + out, y1 = rows - 1 + out;
  const auto side = [&](double ax, double ay, double bx, double by) {
    const int n =
        std::max(1, static_cast<int>(std::ceil(std::hypot(bx - ax, by - ay))) * per_square);
    for (int i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / n;
      points.emplace_back(ax + t * (bx - ax), ay + t * (by - ay));
    }
  };
  side(x0, y0, x1, y0);
  side(x1, y0, x1, y1);
  side(x1, y1, x0, y1);
  side(x0, y1, x0, y0);
  return points;
}

std::string margin_problem(const cv::Mat& view, int cols, int rows, const cv::Mat& h, double out) {
  double light = 0, dark = 0;
  int n_light = 0, n_dark = 0;
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < cols; ++c) {
      const double v = sample(view, apply(h, c + 0.5, r + 0.5));
      if ((r + c) % 2 == 0) {
        light += v, ++n_light;
      } else {
        dark += v, ++n_dark;
      }
    }
  }
  if (n_light == 0 || n_dark == 0) return "too small to check its margin";
  light /= n_light, dark /= n_dark;
  if (light < dark) std::swap(light, dark);
  const double threshold = 0.5 * (light + dark);
  for (const cv::Point2d& p : ring(cols, rows, out, 2)) {
    const cv::Point2f at = apply(h, p.x, p.y);
    if (!(at.x >= 0 && at.y >= 0 && at.x <= view.cols - 1 && at.y <= view.rows - 1)) {
      return kMarginLeavesView;
    }
    if (sample(view, at) < threshold) return kNoLightMargin;
  }
  return "";
}

namespace {

// Mean of the pixels within `half` of `at` (a 3 x 3 pattern of bilinear samples).
double spot(const cv::Mat& gray, const Eigen::Vector2d& at, double half) {
  double sum = 0;
  for (int k = 0; k < 9; ++k) {
    sum += sample(gray, cv::Point2f(static_cast<float>(at.x() + (k % 3 - 1) * half),
                                    static_cast<float>(at.y() + (k / 3 - 1) * half)));
  }
  return sum / 9;
}

}  // namespace

namespace {

// What the squares beyond each side of a grid show (grid_continues, grid_ends_on_every_side):
// per side, how many pairs of neighbouring squares two rows out could be compared with those
// inside (both inside the image), and how many of them alternate as those inside do, in the same
// phase and with at least half their contrast (a light margin or a background does not alternate
// so; a larger board does), or at least a quarter of it (weakly: a larger board blurred there).
struct SideCount {
  int compared = 0, alternating = 0, weakly_alternating = 0;
  // Squares two rows out that lie in the image, and how many of them are lighter than the middle
  // of the light and dark levels of the squares inside along that side.
  int beyond = 0, light_beyond = 0;
};

std::vector<SideCount> beyond_sides(const cv::Mat& gray, const BoardSpec& board,
                                    const std::vector<Eigen::Vector2d>& corners) {
  const auto at = [&](int r, int c) { return corners[board.index(r, c)]; };
  // Each side: its first corner, the step inward, the step along it, and its squares.
  struct Side {
    int r0, c0, dr_in, dc_in, dr_along, dc_along, squares;
  };
  const int last_r = board.rows - 1, last_c = board.cols - 1;
  const Side sides[] = {{0, 0, 1, 0, 0, 1, last_c},
                        {last_r, 0, -1, 0, 0, 1, last_c},
                        {0, 0, 0, 1, 1, 0, last_r},
                        {0, last_c, 0, -1, 1, 0, last_r}};
  std::vector<SideCount> counts;
  for (const Side& s : sides) {
    // The squares along the edge inside the grid, and those two rows out: beyond the board's
    // border squares (which lie outside its inner corners), corners extrapolated.
    std::vector<double> in(s.squares, -1), out(s.squares, -1);
    for (int k = 0; k < s.squares; ++k) {
      const int ra = s.r0 + k * s.dr_along, ca = s.c0 + k * s.dc_along;
      const Eigen::Vector2d a = at(ra, ca), b = at(ra + s.dr_along, ca + s.dc_along);
      const Eigen::Vector2d a_in = at(ra + s.dr_in, ca + s.dc_in);
      const Eigen::Vector2d b_in = at(ra + s.dr_along + s.dr_in, ca + s.dc_along + s.dc_in);
      const Eigen::Vector2d inner = 0.25 * (a + b + a_in + b_in);
      const Eigen::Vector2d outer = 0.25 * (5 * a + 5 * b - 3 * a_in - 3 * b_in);
      const double half = 0.15 * (b - a).norm();
      if (!inside(gray, outer, 2 * half + 1)) continue;
      in[k] = spot(gray, inner, half);
      out[k] = spot(gray, outer, half);
    }
    SideCount count;
    double darkest = 1e30, lightest = -1e30;
    for (int k = 0; k < s.squares; ++k) {
      if (out[k] < 0) continue;
      darkest = std::min(darkest, in[k]);
      lightest = std::max(lightest, in[k]);
    }
    for (int k = 0; k < s.squares; ++k) {
      if (out[k] < 0) continue;
      ++count.beyond;
      if (out[k] > 0.5 * (darkest + lightest)) ++count.light_beyond;
    }
    for (int k = 0; k + 1 < s.squares; ++k) {
      if (out[k] < 0 || out[k + 1] < 0) continue;
      const double d_in = in[k + 1] - in[k], d_out = out[k + 1] - out[k];
      ++count.compared;
      if (d_in * d_out <= 0) continue;
      if (std::abs(d_out) > 0.5 * std::abs(d_in)) ++count.alternating;
      if (std::abs(d_out) > 0.25 * std::abs(d_in)) ++count.weakly_alternating;
    }
    counts.push_back(count);
  }
  return counts;
}

}  // namespace

bool grid_continues(const cv::Mat& gray, const BoardSpec& board,
                    const std::vector<Eigen::Vector2d>& corners) {
  for (const SideCount& side : beyond_sides(gray, board, corners)) {
    if (side.compared >= 2 && 2 * side.alternating > side.compared) return true;
  }
  return false;
}

std::array<bool, 4> sides_ending(const cv::Mat& gray, const BoardSpec& board,
                                 const std::vector<Eigen::Vector2d>& corners) {
  const std::vector<SideCount> counts = beyond_sides(gray, board, corners);
  std::array<bool, 4> ends{};
  for (size_t k = 0; k < ends.size(); ++k) {
    ends[k] = counts[k].compared >= 2 && counts[k].weakly_alternating == 0;
  }
  return ends;
}

std::array<bool, 4> sides_light_beyond(const cv::Mat& gray, const BoardSpec& board,
                                       const std::vector<Eigen::Vector2d>& corners) {
  const std::vector<SideCount> counts = beyond_sides(gray, board, corners);
  std::array<bool, 4> light{};
  for (size_t k = 0; k < light.size(); ++k) {
    light[k] = counts[k].beyond >= 2 && counts[k].light_beyond == counts[k].beyond;
  }
  return light;
}

bool grid_ends_on_every_side(const cv::Mat& gray, const BoardSpec& board,
                             const std::vector<Eigen::Vector2d>& corners) {
  const std::array<bool, 4> ends = sides_ending(gray, board, corners);
  return std::all_of(ends.begin(), ends.end(), [](bool e) { return e; });
}

}  // namespace omni3d::board_views
