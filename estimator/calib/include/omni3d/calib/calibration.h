#pragma once
// Calibration of one omnidirectional sensor from views of a planar board (paper section 3.2):
// all 11 unified-model intrinsics and every board pose minimise the reprojection error of eq 7,
//   sum_views sum_corners | observed - P(V, sensor_from_board_view * point_in_board) |^2,
// by Levenberg-Marquardt in Ceres, the rotations on ceres::EigenQuaternionManifold, any subset of
// the intrinsics held fixed (ceres::SubsetManifold), optionally under a Huber loss; the
// parameters' standard deviations come from the inverse normal matrix (the poses eliminated)
// scaled by the residual variance.
//
//   std::vector<CalibrationView> views = ...;           // named corner lists, BoardSpec order
//   CalibrationOptions options;  options.fix("skew");
//   CalibrationReport report = calibrate(views, board, options);   // initialise + refine
//   std::cout << report.brief();   // rms, views used/rejected
//   report.camera, report.std_dev[UnifiedCamera<double>::kXi], report.views[i].rms_px ...
//
// Views that cannot be used are listed in report.rejected with the reason, never dropped
// silently. Throws EstimationError when no calibration is possible (fewer than 2 usable views,
// every board in the same pose, a failed solve) and InputError-free: inputs are data, not files.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "omni3d/board/board.h"
#include "omni3d/model/rigid3.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d {

// The corners of one board in one image, in BoardSpec order.
struct CalibrationView {
  std::string name;                         // image file or label, used in messages
  std::vector<Eigen::Vector2d> corners_px;  // board.corner_count() pixels
};

struct RejectedView {
  std::string name;
  std::string reason;
};

struct InitialisationOptions {
  // Principal point guess (pixels), e.g. the centre of the mirror's border circle (paper Fig 3)
  // or the image centre. Required.
  Eigen::Vector2d principal_point = Eigen::Vector2d::Constant(-1);
  // The image is seen through one mirror: gamma_v starts with the opposite sign of gamma_u so
  // that poses are proper rigid motions (docs/ARCHITECTURE.md, "Conventions"). false for a dioptric
  // (fisheye) camera.
  bool mirror_reflection = true;
  // Range of gamma (pixels) searched; 0 = derived from the principal point (0.05 to 3 times the
  // larger principal-point coordinate).
  double gamma_min = 0.0, gamma_max = 0.0;
  // Values of xi tried jointly with gamma (the refinement then frees xi).
  std::vector<double> xi_candidates = {0.6, 0.8, 1.0, 1.2};
  // A view whose linear pose under the best model reprojects worse than this factor times the
  // views' median is not initialised (a limit relative to the fit's own scale, not in pixels:
  // an undistorted start fits a wide-angle lens at several pixels, a mirror at a fraction of one).
  double max_view_rms_factor = 5.0;
  // ... and never under this fraction of the larger principal-point coordinate (about half the
  // image's side: 10 px for a 1024-pixel image), however well the other views fit.
  double min_view_rms_limit = 0.02;
  std::string invalid_reason() const;
};

// The intrinsics held at their start unless freed: k5, the sixth-order radial term. With k5 free,
// xi, gamma, k1, k2 and k5 trade along a valley that views of a board hardly see: on Table 1's
// renders and calib_bench's views their correlations exceed 0.99, the errors of xi and gamma are
// several times larger, and Levenberg-Marquardt creeps along the valley (140 iterations instead
// of 31 at 10 views). k1 and k2 already bend the model as much as a mirror's lens needs, and
// cv::omnidir's model has no k5 either (docs/calibration_parameters.md).
inline std::array<bool, 11> default_fixed_intrinsics() {
  std::array<bool, 11> fixed{};
  fixed[UnifiedCamera<double>::kK5] = true;
  return fixed;
}

// "" when `name` names an intrinsic (CalibrationOptions::fix and unfix), else why not, with the
// known names.
std::string unknown_intrinsic_reason(const std::string& name);

struct CalibrationOptions {
  InitialisationOptions init;  // used by calibrate(); refine_calibration() ignores it
  // true: hold that intrinsic (UnifiedCamera index) at its start.
  std::array<bool, 11> fixed = default_fixed_intrinsics();
  double huber_px = 0.0;               // > 0: Huber loss with this scale (pixels); 0: least squares
  int max_iterations = 200;            // Levenberg-Marquardt iterations
  double function_tolerance = 1e-15;   // Ceres' relative cost-change stopping tolerance
  double parameter_tolerance = 1e-14;  // Ceres' relative step stopping tolerance
  bool compute_covariance = true;      // standard deviations and correlations
  // After refinement, a view whose rms exceeds max(outlier_factor * median view rms,
  // outlier_floor_px) is set aside and the rest refined again; the view is then refined again
  // alone (its pose under the new intrinsics) and taken back if it fits within the new limit, else
  // rejected with both figures. 0: never. Issue 26: one view of 12 whose corners were 0.1 px off
  // (rms 5 x the median's) moved the parameters by a standard deviation and stayed in under the
  // former limit max(5 x median, 1 px); the floor is far below any real corner noise (0.2-0.5 px)
  // and far above the solver's residual on exact corners.
  double outlier_factor = 3.0;
  double outlier_floor_px = 0.02;
  // Ceres threads. Ceres sums in thread order: the result is bit-identical only on 1 (omni3d's
  // commands and stages keep 1; CliStereo.CalibrateGivesTheSameBytesOnAnyThreadCount).
  int threads = 1;
  // How many of the free radial terms (k1, k2, then k5 when freed) are estimated. true: the
  // Bayesian information criterion chooses among none, k1, k1 + k2, ... (each model refined from
  // the one before; the terms left out stay at their start, 0 after the initialisation). Where
  // the views cannot tell xi and gamma from the radial terms (Table 1's renders, whose true
  // distortion is 0: docs/calibration_parameters.md) the terms lower the cost by less than their
  // penalty and are held, which determines xi and gamma; a lens's distortion lowers the cost by
  // far more and keeps them. false: every term not in `fixed` is estimated.
  bool select_radial_terms = true;

  // Holds the named intrinsic ("xi", "k1".."k5", "skew", "gamma_u", "gamma_v", "u0", "v0") fixed;
  // an unknown name is std::invalid_argument (its reader checks it with unknown_intrinsic_reason,
  // naming the flag or the file, line and key).
  void fix(const std::string& name);
  // Lets the named intrinsic vary (e.g. "k5", held by default); std::invalid_argument as fix().
  void unfix(const std::string& name);
  std::string invalid_reason() const;
};

inline constexpr double kCorrelationWarning = 0.99;

struct ViewResult {
  std::string name;
  Rigid3d sensor_from_board;
  double rms_px = 0.0;  // sqrt of the mean squared 2-D reprojection distance of its corners
};

// One model of the radial-term selection (CalibrationOptions::select_radial_terms).
struct RadialModel {
  std::string terms;  // the radial terms estimated: "none", "k1", "k1 k2", ...
  double rms_px = 0.0;
  // n ln(RSS / n) + p ln n over n residuals (2 per corner) and p free parameters (intrinsics and
  // 6 per view): the smallest is chosen.
  double bic = 0.0;
  int iterations = 0;
};

struct CalibrationReport {
  UnifiedCamera<double> camera;
  std::array<bool, 11> fixed{};  // the intrinsics held at their start in this solution
  // The radial models compared, in order, and the index of the chosen one (empty and -1 when
  // no selection ran).
  std::vector<RadialModel> radial_models;
  int radial_choice = -1;
  std::vector<ViewResult> views;       // the views used, in input order
  std::vector<RejectedView> rejected;  // the views not used, with the reason
  double rms_px = 0.0;                 // over every corner of every used view
  double initial_rms_px = 0.0;         // at the start of the refinement
  // Standard deviation of each intrinsic (0 for fixed ones); NaN when the covariance is
  // rank-deficient (then covariance_message says why).
  std::array<double, 11> std_dev{};
  // Correlation of the intrinsics (NaN for fixed ones or without covariance), and one warning
  // per pair correlated above kCorrelationWarning in absolute value ("xi and gamma_u correlate
  // 0.9953 ..."): such parameters are not separately determined by the views.
  Eigen::Matrix<double, 11, 11> correlation = Eigen::Matrix<double, 11, 11>::Constant(NAN);
  std::vector<std::string> correlation_warnings;
  bool covariance_ok = false;
  std::string covariance_message;
  // Levenberg-Marquardt iterations and solve time, summed over the radial models compared.
  int iterations = 0;
  double solve_seconds = 0.0;
  std::string termination;  // Ceres' message (of the chosen model)

  std::string brief() const;  // one line
  std::string full() const;   // parameters with std, per-view rms, rejected views
};

// Initial intrinsics (no distortion, no skew, the given principal point, xi and gamma from a
// search with a linear pose per view) and initial poses. Views that do not fit are returned in
// *rejected with the reason; poses[i] is empty for them.
UnifiedCamera<double> initialise_calibration(const std::vector<CalibrationView>& views,
                                             const BoardSpec& board,
                                             const InitialisationOptions& options,
                                             std::vector<std::optional<Rigid3d>>* poses,
                                             std::vector<RejectedView>* rejected);

// A linear pose per view under `camera` (initialise_calibration's last step); a view whose pose
// reprojects worse than max(max_fit_factor times the views' median, min_limit_px) gets no pose
// and is returned in *rejected with the reason.
void pose_views(const UnifiedCamera<double>& camera, const std::vector<CalibrationView>& views,
                const std::vector<Eigen::Vector3d>& points, double max_fit_factor,
                double min_limit_px, std::vector<std::optional<Rigid3d>>* poses,
                std::vector<RejectedView>* rejected);

// Eq 7 from a given start: every view must have a pose.
CalibrationReport refine_calibration(const UnifiedCamera<double>& initial,
                                     const std::vector<Rigid3d>& initial_poses,
                                     const std::vector<CalibrationView>& views,
                                     const BoardSpec& board, const CalibrationOptions& options);

// Checks the views, initialises, refines, rejects outlier views and refines again.
CalibrationReport calibrate(const std::vector<CalibrationView>& views, const BoardSpec& board,
                            const CalibrationOptions& options);

}  // namespace omni3d
