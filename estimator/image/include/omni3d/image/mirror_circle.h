#pragma once
// The mirror's border circle in a raw catadioptric image (paper Fig 3): its centre is the
// principal point guess of the calibration and its radius scales the approximate model used to
// unwarp the image for board detection.
//
// Method: rays from the image centre; on each, the strongest bright-to-dark step outward (the
// disc of the mirror is bright, the housing beyond its rim dark); a RANSAC circle (fixed seed)
// through those edge points, refined by least squares on the inliers. On the image at half
// resolution: a coarse scan of each whole ray and its circle, then a fine scan (sub-sample steps)
// within 2 px of that circle, whose RANSAC circle it returns.
//
//   std::string why;
//   if (auto circle = find_mirror_circle(gray, &why)) { circle->centre, circle->radius_px }
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace omni3d {

struct MirrorCircle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // pixels
  double radius_px = 0.0;
  double inlier_fraction = 0.0;  // of the rays, whose edge lies on the circle (within 1.5 px)
};

struct MirrorCircleOptions {
  int rays = 360;                    // rays from the image centre
  double min_inlier_fraction = 0.5;  // fewer inliers: no circle
  double min_radius_fraction = 0.2;  // radius >= this * half the smaller image side
};

// gray: one channel, any depth. nullopt (and *why_not) when no circle is clear.
std::optional<MirrorCircle> find_mirror_circle(const cv::Mat& gray, std::string* why_not = nullptr,
                                               const MirrorCircleOptions& options = {});

// The algebraic (Kasa) least-squares circle x^2 + y^2 + D x + E y + F = 0 through points (the
// RANSAC's of find_mirror_circle); false with fewer than 3 points or a degenerate fit.
bool fit_circle(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d* centre,
                double* radius);

// One channel, 32-bit float, values scaled to [0, 1] by the image's 99.5th percentile (so linear
// renders and 16-bit images look alike). Accepts 8U/16U/32F, 1 or 3 channels. gray8: unless null,
// its 8 bits as convertTo(CV_8U, 255) makes them (board_views::to_8bit of the result), the same
// bits, made in the same pass as the scaling.
cv::Mat to_gray_float(const cv::Mat& image, cv::Mat* gray8 = nullptr);

}  // namespace omni3d
