#pragma once
// Conversions between our UnifiedCamera (paper eqs 2-4) and the two peers' parameterisations of
// the same (Mei) model. They map the same 3D point to the same pixel, with the same frames.
//
//   OpenCV cv::omnidir:  K = [fx s cx; 0 fy cy; 0 0 1], D = (k1, k2, p1, p2), xi
//     xd = x (1 + k1 r^2 + k2 r^4) + 2 p1 x y + p2 (r^2 + 2 x^2)
//     yd = y (1 + k1 r^2 + k2 r^4) + p1 (r^2 + 2 y^2) + 2 p2 x y
//     u = fx xd + s yd + cx,  v = fy yd + cy
//   Paper eq 3 writes the tangential terms as 2 k3 x y + k4 (rho^2 + 2 x^2) in x and
//   2 k4 x y + k3 (rho^2 + 2 y^2) in y, so  k3 = p1  and  k4 = p2;  eq 4 gives s = gamma_u alpha.
//   OpenCV has no third radial term: k5 != 0 cannot be converted.
//   Kalibr omni-radtan: intrinsics [xi, fu, fv, pu, pv], distortion_coeffs [k1, k2, r1, r2] (the
//   same order as OpenCV's D), no skew: alpha != 0 or k5 != 0 cannot be converted.
//
// What cannot be converted is an error (std::invalid_argument naming the parameter), never
// dropped silently.
//
//   OmnidirParams cv_params = to_omnidir(camera);
//   cv::omnidir::projectPoints(points, pixels, rvec, tvec, cv_params.K, cv_params.xi,
//                              cv_params.D);
#include <array>

#include <opencv2/core.hpp>

#include "omni3d/model/unified_camera.h"

namespace omni3d {

struct OmnidirParams {
  cv::Matx33d K = cv::Matx33d::eye();  // [fx s cx; 0 fy cy; 0 0 1]
  cv::Vec4d D;                         // (k1, k2, p1, p2)
  double xi = 0.0;
};

struct KalibrOmniRadtan {
  std::array<double, 5> intrinsics{};  // xi, fu, fv, pu, pv
  std::array<double, 4> distortion{};  // k1, k2, r1, r2
};

OmnidirParams to_omnidir(const UnifiedCamera<double>& camera);
UnifiedCamera<double> from_omnidir(const OmnidirParams& params);

KalibrOmniRadtan to_kalibr(const UnifiedCamera<double>& camera);
UnifiedCamera<double> from_kalibr(const KalibrOmniRadtan& params);

}  // namespace omni3d
