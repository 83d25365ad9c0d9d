#include "omni3d/board/corner_refine.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "omni3d/io/error.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;

// The plane tangent to the viewing sphere at bearing d: a point t = (t1, t2) is the ray
// d + t1 e1 + t2 e2 (the gnomonic projection, which maps great circles to lines).
struct TangentPatch {
  Eigen::Vector3d d, e1, e2;
  Eigen::Matrix2d raw_from_tangent;  // J = d pixel / d t at t = 0
  Eigen::Vector2d centre_px;         // the pixel of d
  double oversampling = 1;
  double centre = 0;  // patch pixel of d (both axes)
  int size = 0;

  // Patch pixel -> tangent-plane point: the patch looks like the raw image near d, magnified.
  Eigen::Vector2d tangent(double x, double y) const {
    return raw_from_tangent.inverse() * (Eigen::Vector2d(x - centre, y - centre) / oversampling);
  }
  bool raw(const Eigen::Vector2d& t, const Camera& camera, Eigen::Vector2d* px) const {
    return camera.project(d + t.x() * e1 + t.y() * e2, px);
  }
};

bool make_patch(const Camera& camera, const Eigen::Vector2d& corner, double oversampling,
                int half_size, TangentPatch* patch) {
  if (!camera.lift(corner, &patch->d)) return false;
  const Eigen::Vector3d& d = patch->d;
  const Eigen::Vector3d helper =
      std::abs(d.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  patch->e1 = helper.cross(d).normalized();
  patch->e2 = d.cross(patch->e1);
  Eigen::Vector2d px;
  Eigen::Matrix<double, 2, 3> d_px_d_point;
  if (!camera.project(d, &px, &d_px_d_point)) return false;
  patch->raw_from_tangent << d_px_d_point * patch->e1, d_px_d_point * patch->e2;
  if (!(std::abs(patch->raw_from_tangent.determinant()) > 1e-9)) return false;
  patch->centre_px = px;
  patch->oversampling = oversampling;
  patch->size = 2 * half_size + 1;
  patch->centre = half_size;
  return true;
}

// The patch resampled from the raw image; false when a sample falls off the image or off the
// model's domain.
bool sample_patch(const cv::Mat& gray, const Camera& camera, const TangentPatch& patch,
                  const CornerRefineOptions& options, double blur_sigma_px, cv::Mat* out) {
  cv::Mat map_x(patch.size, patch.size, CV_32F), map_y(patch.size, patch.size, CV_32F);
  for (int y = 0; y < patch.size; ++y) {
    for (int x = 0; x < patch.size; ++x) {
      Eigen::Vector2d px;
      if (!patch.raw(patch.tangent(x, y), camera, &px)) return false;
      if (px.x() < 1 || px.y() < 1 || px.x() > gray.cols - 2 || px.y() > gray.rows - 2)
        return false;
      map_x.at<float>(y, x) = static_cast<float>(px.x());
      map_y.at<float>(y, x) = static_cast<float>(px.y());
    }
  }
  cv::remap(gray, *out, map_x, map_y, options.interpolation, cv::BORDER_REPLICATE);
  if (blur_sigma_px > 0) {
    cv::GaussianBlur(*out, *out, cv::Size(0, 0), blur_sigma_px * options.oversampling);
  }
  return true;
}

// Half-size of the window at corner (r, c): a fraction of the distance to its nearest neighbour.
int window_at(const BoardSpec& board, const std::vector<Eigen::Vector2d>& corners, int r, int c,
              const CornerRefineOptions& options) {
  double nearest = 1e30;
  for (const auto& [dr, dc] : {std::pair{0, 1}, {0, -1}, {1, 0}, {-1, 0}}) {
    if (r + dr < 0 || r + dr >= board.rows || c + dc < 0 || c + dc >= board.cols) continue;
    nearest = std::min(nearest,
                       (corners[board.index(r + dr, c + dc)] - corners[board.index(r, c)]).norm());
  }
  return std::clamp(static_cast<int>(options.window_factor * nearest), 2, options.max_window);
}

// One corner: `iterations` patches, each centred on the previous estimate. False when a patch
// cannot be built or the corner runs away (more than half a window from its start).
bool refine_one(const cv::Mat& gray, const Camera& camera, int window,
                const CornerRefineOptions& options, Eigen::Vector2d* corner) {
  const int window_patch = static_cast<int>(std::lround(window * options.oversampling));
  // The blur stays well inside the window, away from the neighbouring corners.
  const double blur_sigma_px = std::min(options.blur_sigma_px, options.max_blur_fraction * window);
  const int half_size = window_patch + 2 +
                        static_cast<int>(std::ceil(options.oversampling * (1 + 3 * blur_sigma_px)));
  Eigen::Vector2d estimate = *corner;
  for (int it = 0; it < options.iterations; ++it) {
    TangentPatch patch;
    cv::Mat image;
    if (!make_patch(camera, estimate, options.oversampling, half_size, &patch) ||
        !sample_patch(gray, camera, patch, options, blur_sigma_px, &image)) {
      return false;
    }
    // Start at the current estimate's place in the patch (its centre up to the lift's error).
    const Eigen::Vector2d offset =
        patch.oversampling * (estimate - patch.centre_px) + Eigen::Vector2d::Constant(patch.centre);
    std::vector<cv::Point2f> point = {
        cv::Point2f(static_cast<float>(offset.x()), static_cast<float>(offset.y()))};
    cv::cornerSubPix(image, point, cv::Size(window_patch, window_patch), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
    Eigen::Vector2d refined;
    if (!patch.raw(patch.tangent(point[0].x, point[0].y), camera, &refined)) return false;
    estimate = refined;
  }
  if (!((estimate - *corner).norm() < 0.5 * window)) return false;
  *corner = estimate;
  return true;
}

}  // namespace

std::string CornerRefineOptions::invalid_reason() const {
  if (max_window < 2) return "max_window must be >= 2";
  if (min_window < 2) return "min_window must be >= 2";
  if (!(window_factor > 0 && window_factor <= 0.5)) return "window_factor must be in (0, 0.5]";
  if (!(oversampling >= 1 && oversampling <= 8)) return "oversampling must be in [1, 8]";
  if (iterations < 1) return "iterations must be >= 1";
  if (!(blur_sigma_px >= 0 && blur_sigma_px <= 3)) return "blur_sigma_px must be in [0, 3]";
  if (!(max_blur_fraction >= 0 && max_blur_fraction <= 1))
    return "max_blur_fraction must be in [0, 1]";
  if (interpolation != cv::INTER_LINEAR && interpolation != cv::INTER_CUBIC &&
      interpolation != cv::INTER_LANCZOS4) {
    return "interpolation must be 1 (bilinear), 2 (bicubic) or 4 (Lanczos)";
  }
  return "";
}

CornerRefineSummary refine_corners_gnomonic(const cv::Mat& gray, const BoardSpec& board,
                                            const Camera& camera,
                                            const CornerRefineOptions& options,
                                            std::vector<Eigen::Vector2d>* corners) {
  if (const std::string reason = options.invalid_reason(); !reason.empty()) {
    throw EstimationError("corner refinement options: " + reason);
  }
  if (gray.type() != CV_32F) throw EstimationError("corner refinement: gray must be CV_32F");
  if (static_cast<int>(corners->size()) != board.corner_count()) {
    throw EstimationError("corner refinement: " + std::to_string(corners->size()) +
                          " corners for a board of " + std::to_string(board.corner_count()));
  }
  // Windows from the input positions, so that every corner sees the same start.
  const std::vector<Eigen::Vector2d> start = *corners;
  CornerRefineSummary summary;
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      const int window = window_at(board, start, r, c, options);
      if (window < options.min_window) {
        ++summary.small;
      } else if (refine_one(gray, camera, window, options, &(*corners)[board.index(r, c)])) {
        ++summary.refined;
      } else {
        ++summary.kept;
      }
    }
  }
  return summary;
}

}  // namespace omni3d
