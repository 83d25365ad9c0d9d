#pragma once
// The epipolar curve of a pixel (paper Fig 14): the image, in the other sensor, of the ray of
// that pixel. On the other sensor's sphere the ray sweeps the arc of the epipolar great circle
// (normal N2 = E X_S1) from the direction of the first sensor's centre (depth 0) to the ray's
// direction (depth infinity); that arc is sampled and projected with the unified model.
//
//   std::vector<Polyline> curves = epipolar_curve(rig.low, rig.high, rig.high_from_low, px, {});
//   for (const Polyline& p : curves) draw(p);   // split where the projection leaves the model
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "omni3d/model/physical_camera.h"
#include "omni3d/model/rigid3.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d {

using Polyline = std::vector<Eigen::Vector2d>;

struct EpipolarCurveOptions {
  int samples = 720;          // points along the arc
  double max_step_px = 50.0;  // a longer jump between samples splits the polyline
};

// Pixel of sensor a -> curves in sensor b's image. Empty when the pixel does not lift or the
// baseline is zero (then throws EstimationError). b_from_a maps a to b.
std::vector<Polyline> epipolar_curve(const UnifiedCamera<double>& camera_a,
                                     const UnifiedCamera<double>& camera_b, const Rigid3d& b_from_a,
                                     const Eigen::Vector2d& pixel_in_a,
                                     const EpipolarCurveOptions& options = {});

// The distance of a pixel from the nearest of the polylines' segments (+inf when there are none):
// how far a match lies from its epipolar curve.
double distance_to_polylines(const std::vector<Polyline>& polylines, const Eigen::Vector2d& pixel);

// The same for a non-central pair (the physical model, issue 25): the pixels of sensor b whose
// rays meet the ray of `pixel_in_a` (origin on a's mirror; the generalised epipolar constraint),
// i.e. b's images of the points of that ray from its origin (depth 0) to infinity, sampled evenly
// in the angle under which b's focus F sees them. Empty when the pixel does not lift.
std::vector<Polyline> epipolar_curve_noncentral(const PhysicalCamera<double>& camera_a,
                                                const PhysicalCamera<double>& camera_b,
                                                const Rigid3d& b_from_a,
                                                const Eigen::Vector2d& pixel_in_a,
                                                const EpipolarCurveOptions& options = {});

}  // namespace omni3d
