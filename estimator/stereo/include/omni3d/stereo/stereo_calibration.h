#pragma once
// Relative pose of two calibrated sensors from boards seen by both (paper section 3.3):
//   1. each board's pose in each sensor (calib's estimate_board_pose: spherical DLT + Ceres);
//   2. closed form: absolute orientation (eqs 8-9) over every corner of every view, the corners
//      expressed in both sensor frames through the two board poses;
//   3. joint Ceres refinement of the pixel reprojection error in both images: every board pose
//      (low_from_board) and high_from_low, optionally both sensors' intrinsics, rotations on
//      ceres::EigenQuaternionManifold; standard deviations from ceres::Covariance scaled by the
//      residual variance.
// The same function measures any displacement between two sensor placements that see the same
// boards (Table 4's rail: "low" = the first position, "high" = a later one).
//
//   std::vector<StereoView> views = ...;  // corners of one board in both images, board order
//   StereoCalibrationReport r = calibrate_stereo(low_camera, high_camera, views, {});
//   r.rig.high_from_low, r.rig.baseline_m(), r.rms_px, r.translation_std_m ...
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "omni3d/model/rigid3.h"
#include "omni3d/model/stereo_rig.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d {

// One board seen in both images. corners_low[k] and corners_high[k] are the images of
// board_points[k] (board frame, z = 0).
struct StereoView {
  std::string name;  // for messages
  std::vector<Eigen::Vector3d> board_points;
  std::vector<Eigen::Vector2d> corners_low;
  std::vector<Eigen::Vector2d> corners_high;
  // The board's corners may be numbered from opposite ends in the two images (cols + rows even;
  // board_order.h): calibrate_stereo resolves it before anything else.
  bool order_ambiguous = false;
};

// A board seen by one sensor only (the other image of its pair had none). With
// refine_intrinsics its corners join that sensor's intrinsics in the joint refinement through a
// board pose of its own (they say nothing about the rig): every board view of both sensors
// counts, as in their own calibrations.
struct SingleSensorView {
  std::string name;
  bool high = false;  // seen by the high sensor (else the low one)
  std::vector<Eigen::Vector3d> board_points;
  std::vector<Eigen::Vector2d> corners;
};

struct StereoCalibrationOptions {
  bool refine = true;                           // run step 3; false: closed form only
  bool refine_intrinsics = false;               // step 3 also frees both sensors' intrinsics
  std::array<bool, 11> fixed_intrinsics = [] {  // held when refine_intrinsics (UnifiedCamera index)
    std::array<bool, 11> f{};
    f[6] = true;  // skew
    return f;
  }();
  // Also held when refine_intrinsics, per sensor: what that sensor's own calibration held
  // (CalibrationReport::fixed), so that the joint refinement frees no term the mono calibration
  // chose to hold (k5 by default, k1 / k2 when the information criterion left them out:
  // docs/calibration_parameters.md). Unset: the radial terms k1, k2, k5 that are exactly 0 in the
  // sensor's start are held (a calibration file keeps only the values; a term that was
  // estimated is never exactly 0).
  std::optional<std::array<bool, 11>> low_held, high_held;
  // When refine_intrinsics: the joint refinement is run twice, with the skew and tangential terms
  // (kAlpha, k3, k4) of the sensors as above (held or free) and with them held at 0, and the one
  // with the smaller Bayesian information criterion n ln(RSS / n) + p ln n is kept (as calib's
  // radial-term selection; a sensor that holds its tangential terms is left as it is). Issue 26:
  // on 6 pairs of an unseen mirror, the skews (held at their estimates) and tangential terms of
  // two 6-view calibrations traded with the principal points and left 0.197 % baseline error;
  // held at 0, 0.015 % (docs/calibration_parameters.md).
  bool select_tangential = true;
  double huber_px = 0.0;           // > 0: Huber loss with this scale (pixels)
  int max_iterations = 100;        // Levenberg-Marquardt iterations
  bool compute_covariance = true;  // standard deviations from ceres::Covariance
  // A known high_from_low (e.g. a rig file) that decides the order of ambiguous views
  // (board_order.h); without it the views' agreement decides.
  std::optional<Rigid3d> order_prior;
  std::string invalid_reason() const;
};

struct StereoCalibrationReport {
  StereoRig rig;                        // refined (or closed-form) cameras and high_from_low
  Rigid3d closed_form_high_from_low;    // step 2
  double closed_form_rms_m = 0.0;       // eq 9's residual (metres) in step 2
  std::vector<Rigid3d> low_from_board;  // per view
  double rms_px_low = 0.0, rms_px_high = 0.0, rms_px = 0.0;  // per-corner 2-D reprojection rms
  int num_corners = 0;                                       // corners per image, summed over views
  int iterations = 0;
  // Standard deviations (1 sigma). Rotation: of the rotation vector of a left perturbation,
  // radians. NaN when the covariance is unavailable (covariance_message says why).
  bool covariance_ok = false;
  std::string covariance_message;
  Eigen::Vector3d translation_std_m = Eigen::Vector3d::Constant(NAN);
  Eigen::Vector3d rotation_std_rad = Eigen::Vector3d::Constant(NAN);
  double baseline_std_m = NAN;
  std::array<bool, 11> low_fixed{}, high_fixed{};  // held in step 3 (all when !refine_intrinsics)
  std::array<double, 11> low_intrinsics_std{};     // 0 when not refined / fixed
  std::array<double, 11> high_intrinsics_std{};
  std::vector<bool> high_order_reversed;  // per view: the 180-degree ambiguity resolved by reversal
  std::string order_note;                 // how ambiguous orders were decided (board_order.h)
  // The joint refinement's information criterion (NaN when not refined) and, with
  // select_tangential, which model was kept and both criteria.
  double bic = NAN;
  std::string model_note;
  int single_views = 0;  // SingleSensorViews in the joint refinement (refine_intrinsics only)

  std::string brief() const;
};

// The sanity gate of a stereo calibration (stereo-calibrate refuses what it names, exit 3): why
// no real rig gives this result, "" when one could.
//   - rms_px above kMaxPlausibleStereoRmsPx: board corners are found to a fraction of a pixel
//     (the paper's 0.24 px), so a rig that leaves several pixels is fitting pairs that do not
//     belong together (given in the wrong order), a calibration of other sensors, or a board that
//     moved between the two exposures;
//   - a baseline standard deviation above kMaxPlausibleBaselineRelativeStd of the baseline: the
//     pairs do not determine the rig (its baseline is not known to within a fifth of itself).
inline constexpr double kMaxPlausibleStereoRmsPx = 3.0;
inline constexpr double kMaxPlausibleBaselineRelativeStd = 0.2;
std::string implausible_stereo_calibration(const StereoCalibrationReport& report);

// Why the rig's sensors look swapped (--low and --high exchanged), "" when they do not: in a
// stacked rig the high sensor is above the low one, so in the high sensor's frame (z toward its
// camera, down) the low sensor's centre high_from_low.translation points down; a translation whose
// z is below -kSwappedSensorsUpFraction of the baseline points up. A side-by-side rig (z ~ 0) is
// never named.
inline constexpr double kSwappedSensorsUpFraction = 0.5;
std::string swapped_sensors_reason(const StereoRig& rig);

// EstimationError, its message opening with `what` ("stereo calibration"), for no views or a view
// whose corner counts differ from its board's (the message names the view).
void check_stereo_views(const std::vector<StereoView>& views, const std::string& what);

// Throws EstimationError for no views, mismatched sizes, a board pose that cannot be estimated
// or a failed refinement (the message names the view).
StereoCalibrationReport calibrate_stereo(const UnifiedCamera<double>& low,
                                         const UnifiedCamera<double>& high,
                                         const std::vector<StereoView>& views,
                                         const StereoCalibrationOptions& options,
                                         const std::vector<SingleSensorView>& single = {});

}  // namespace omni3d
