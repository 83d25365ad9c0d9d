#pragma once
// Calibration of the physical (non-central) sensor (issue 25): the real mirror's a and b, the
// camera's pose relative to the mirror and its pinhole intrinsics with radial distortion
// (model/physical_camera.h), refined with every board pose by Levenberg-Marquardt in Ceres from
// a unified calibration of the same views (calibration.h), the parameters' standard deviations
// from the inverse normal matrix (the poses eliminated) scaled by the residual variance.
//
// Start: a and b are the mirror's nominal dimensions (its drawing), the camera at F' looking
// along the axis, fx and fy from the unified gamma_u, gamma_v through the mirror's p and d
// (hyperbolic_mirror.h), the principal point the unified one, k1 = k2 = 0, the board poses the
// unified calibration's.
//
// Which model the data support: the Bayesian information criterion n ln(RSS / n) + p ln n of both
// fits over the same corners (n residuals, p free parameters with 6 per view) and Akaike's
// n ln(RSS / n) + 2p; a BIC lower by more than 10 is strong evidence (Kass and Raftery 1995).
//
//   PhysicalCalibrationOptions options;  options.mirror = {0.0281, 0.0234, 0.03};
//   PhysicalCalibrationReport physical = calibrate_physical(unified_report, views, board, options);
//   std::cout << physical.full();   // parameters with std, both criteria, the verdict in words
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "omni3d/board/board.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/model/physical_camera.h"

namespace omni3d {

// Held by default: skew (a modern sensor has none) and tilt_z (the rotation about the mirror's
// axis is a gauge of the sensor frame: physical_camera.h).
inline std::array<bool, physical::kParams> default_fixed_physical() {
  std::array<bool, physical::kParams> fixed{};
  fixed[physical::kSkew] = true;
  fixed[physical::kTiltZ] = true;
  return fixed;
}

// The rim's image (the border circle, image/mirror_circle.h): its centre and radius in pixels
// and their standard deviation. Board views alone hardly tell the mirror's scale (a, b and the
// camera's distance scaled together about F leave a central sensor's image unchanged, and a
// displaced camera's changes only by the parallax of a few centimetres at the boards' distance)
// nor the camera's offset across the axis from its tilt; the rim, of known radius and seen
// directly, fixes the camera's distance to it and its centre's image.
struct RimObservation {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius_px = 0.0;
  double sigma_px = 0.1;
};

struct PhysicalCalibrationOptions {
  HyperbolicMirror mirror;  // the nominal a, b (the start) and the rim radius (held)
  // The border circle, weighted against the corners by their noise (the unified fit's rms per
  // axis) over sigma_px. Without it the fit rests on the corners alone.
  std::optional<RimObservation> rim;
  std::array<bool, physical::kParams> fixed = default_fixed_physical();
  int max_iterations = 200;
  int threads = 1;  // Ceres threads: bit-identical results only on 1 (calibration.h)

  // Holds the named parameter (physical::names()) fixed; std::invalid_argument for an unknown
  // name (its reader checks it first).
  void fix(const std::string& name);
  std::string invalid_reason() const;
};

// One model's fit over the corners for the information criteria.
struct ModelFit {
  std::string model;  // "unified", "physical"
  double rms_px = 0.0;
  int residuals = 0;   // 2 per corner
  int parameters = 0;  // free intrinsics + 6 per view
  double bic = 0.0;
  double aic = 0.0;
};

struct PhysicalCalibrationReport {
  PhysicalCamera<double> camera;
  std::array<bool, physical::kParams> fixed{};
  // True when a was held because no rim observation fixes the mirror's scale and both a and b
  // were asked free (calibrate_physical).
  bool scale_held = false;
  // Standard deviation of each parameter (0 for fixed ones); NaN when the covariance is
  // rank-deficient (then covariance_message says why).
  std::array<double, physical::kParams> std_dev{};
  bool covariance_ok = false;
  std::string covariance_message;
  std::vector<ViewResult> views;  // the unified calibration's views, in its order
  double rms_px = 0.0;
  double initial_rms_px = 0.0;
  int iterations = 0;
  std::string termination;
  ModelFit unified, physical;  // the two fits compared
  std::string verdict;         // which model the data support, in words

  std::string brief() const;  // one line
  std::string full() const;   // every parameter with its std, both fits, the verdict
};

// The start described above.
PhysicalCamera<double> initial_physical_camera(const UnifiedCamera<double>& unified,
                                               const HyperbolicMirror& mirror);

// The physical model refined from the unified calibration `unified` of `views` (the views it
// used, matched by name). Without options.rim, a free a and b are not both fitted: a is held at
// its nominal value (the corners do not tell the mirror's scale) and report.scale_held says so.
// Throws EstimationError when the solve fails or a corner of a view does not project through
// the fitted model, std::invalid_argument for options that fail invalid_reason().
PhysicalCalibrationReport calibrate_physical(const CalibrationReport& unified,
                                             const std::vector<CalibrationView>& views,
                                             const BoardSpec& board,
                                             const PhysicalCalibrationOptions& options);

}  // namespace omni3d
