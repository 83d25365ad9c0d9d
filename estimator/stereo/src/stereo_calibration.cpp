#include "omni3d/stereo/stereo_calibration.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "omni3d/board/board_pose.h"
#include "omni3d/costs/reprojection_cost.h"
#include "omni3d/costs/solver_options.h"
#include "omni3d/io/error.h"
#include "omni3d/stereo/absolute_orientation.h"
#include "omni3d/stereo/board_order.h"
#include "omni3d/stereo/stereo_reprojection_cost.h"

namespace omni3d {
namespace {

using Intrinsics = Eigen::Matrix<double, 11, 1>;

// Steps 1-2: board poses in each sensor, then absolute orientation over all corners.
void closed_form(const UnifiedCamera<double>& low, const UnifiedCamera<double>& high,
                 const std::vector<StereoView>& views, StereoCalibrationReport* report) {
  std::vector<Eigen::Vector3d> in_low, in_high;
  for (const StereoView& v : views) {
    Rigid3d low_from_board, high_from_board;
    try {
      low_from_board = estimate_board_pose(low, v.corners_low, v.board_points);
      high_from_board = estimate_board_pose(high, v.corners_high, v.board_points);
    } catch (const EstimationError& e) {
      throw EstimationError("stereo calibration: view '" + v.name + "': " + e.what());
    }
    report->low_from_board.push_back(low_from_board);
    for (const Eigen::Vector3d& p : v.board_points) {
      in_low.push_back(low_from_board * p);
      in_high.push_back(high_from_board * p);
    }
  }
  const AbsoluteOrientation fit = absolute_orientation(in_low, in_high);  // eqs 8-9
  report->closed_form_high_from_low = fit.b_from_a;
  report->closed_form_rms_m = fit.rms_m;
}

void set_rms(const std::vector<StereoView>& views, StereoCalibrationReport* r) {
  double sum_low = 0.0, sum_high = 0.0;
  int n = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    const Rigid3d high_from_board = r->rig.high_from_low * r->low_from_board[i];
    const double low_rms = board_reprojection_rms(r->rig.low, r->low_from_board[i],
                                                  views[i].corners_low, views[i].board_points);
    const double high_rms = board_reprojection_rms(r->rig.high, high_from_board,
                                                   views[i].corners_high, views[i].board_points);
    const int k = static_cast<int>(views[i].board_points.size());
    sum_low += low_rms * low_rms * k;
    sum_high += high_rms * high_rms * k;
    n += k;
  }
  r->num_corners = n;
  r->rms_px_low = std::sqrt(sum_low / n);
  r->rms_px_high = std::sqrt(sum_high / n);
  r->rms_px = std::sqrt(0.5 * (sum_low + sum_high) / n);
}

// The intrinsics held in step 3 for one sensor: all without refine_intrinsics; else
// options.fixed_intrinsics and what the sensor's calibration held (`held`, or its radial terms
// at exactly 0).
std::array<bool, 11> held_intrinsics(const StereoCalibrationOptions& o,
                                     const std::optional<std::array<bool, 11>>& held,
                                     const UnifiedCamera<double>& camera) {
  std::array<bool, 11> fixed;
  fixed.fill(true);
  if (!o.refine_intrinsics) return fixed;
  using C = UnifiedCamera<double>;
  for (int i = 0; i < 11; ++i) {
    const bool radial = i == C::kK1 || i == C::kK2 || i == C::kK5;
    fixed[i] = o.fixed_intrinsics[i] || (held ? (*held)[i] : radial && camera.params()[i] == 0.0);
  }
  return fixed;
}

void hold_intrinsics(ceres::Problem* problem, double* block, const std::array<bool, 11>& held) {
  std::vector<int> fixed;
  for (int i = 0; i < 11; ++i) {
    if (held[i]) fixed.push_back(i);
  }
  if (fixed.size() == 11) {
    problem->SetParameterBlockConstant(block);
  } else if (!fixed.empty()) {
    problem->SetManifold(block, new ceres::SubsetManifold(11, fixed));
  }
}

// Standard deviations from the covariance of the solution, scaled by the residual variance.
void set_covariance(ceres::Problem* problem, double residual_variance, double* rig_q, double* rig_t,
                    double* low_intr, double* high_intr, const StereoCalibrationOptions& options,
                    StereoCalibrationReport* r) {
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  cov_options.null_space_rank = -1;  // rank-deficient: report via min_reciprocal_condition
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{rig_q, rig_q}, {rig_t, rig_t}};
  if (options.refine_intrinsics) {
    blocks.push_back({low_intr, low_intr});
    blocks.push_back({high_intr, high_intr});
  }
  if (!covariance.Compute(blocks, problem)) {
    r->covariance_message = "ceres::Covariance failed (rank-deficient Jacobian)";
    return;
  }
  Eigen::Matrix3d rot, trans;
  covariance.GetCovarianceMatrixInTangentSpace({rig_q}, rot.data());
  covariance.GetCovarianceMatrix({rig_t}, trans.data());
  rot *= residual_variance;
  trans *= residual_variance;
  // EigenQuaternionManifold: Plus(q, d) = [cos|d|, sin|d| d/|d|] * q turns by 2|d|.
  r->rotation_std_rad = 2.0 * rot.diagonal().cwiseSqrt();
  r->translation_std_m = trans.diagonal().cwiseSqrt();
  const Eigen::Vector3d direction = r->rig.high_from_low.translation.normalized();
  r->baseline_std_m = std::sqrt(direction.dot(trans * direction));
  if (options.refine_intrinsics) {
    Eigen::Matrix<double, 11, 11, Eigen::RowMajor> c;
    covariance.GetCovarianceMatrix({low_intr}, c.data());
    for (int i = 0; i < 11; ++i) r->low_intrinsics_std[i] = std::sqrt(c(i, i) * residual_variance);
    covariance.GetCovarianceMatrix({high_intr}, c.data());
    for (int i = 0; i < 11; ++i) r->high_intrinsics_std[i] = std::sqrt(c(i, i) * residual_variance);
  }
  r->covariance_ok = true;
}

// The board poses of the single-sensor views under the sensors' starts (they join the joint
// refinement only when it refines the intrinsics).
std::vector<PoseBlock> single_view_poses(const std::vector<SingleSensorView>& single,
                                         const StereoCalibrationOptions& options,
                                         const StereoRig& rig) {
  std::vector<PoseBlock> poses;
  if (!options.refine_intrinsics) return poses;
  for (const SingleSensorView& v : single) {
    try {
      const Rigid3d p = estimate_board_pose(v.high ? rig.high : rig.low, v.corners, v.board_points);
      poses.push_back({p.rotation, p.translation});
    } catch (const EstimationError& e) {
      throw EstimationError("stereo calibration: view '" + v.name + "': " + e.what());
    }
  }
  return poses;
}

// The single-sensor views' residuals, each through its own pose (`poses`: one buffer).
void add_single_views(const std::vector<SingleSensorView>& single, std::vector<PoseBlock>* poses,
                      double* low_intr, double* high_intr, ceres::Problem* problem,
                      const std::function<ceres::LossFunction*()>& loss) {
  for (size_t i = 0; i < poses->size(); ++i) {
    const SingleSensorView& v = single[i];
    PoseBlock& pose = (*poses)[i];
    for (size_t k = 0; k < v.board_points.size(); ++k) {
      problem->AddResidualBlock(BoardReprojectionError::Create(v.corners[k], v.board_points[k]),
                                loss(), v.high ? high_intr : low_intr,
                                pose.rotation.coeffs().data(), pose.translation.data());
    }
    problem->SetManifold(pose.rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
  }
}

// Step 3.
void refine(const std::vector<StereoView>& views, const std::vector<SingleSensorView>& single,
            const StereoCalibrationOptions& options, StereoCalibrationReport* r) {
  Intrinsics low_intr = r->rig.low.params(), high_intr = r->rig.high.params();
  Eigen::Quaterniond rig_q = r->rig.high_from_low.rotation;
  Eigen::Vector3d rig_t = r->rig.high_from_low.translation;
  std::vector<PoseBlock> boards;  // one buffer: see PoseBlock
  for (const Rigid3d& p : r->low_from_board) boards.push_back({p.rotation, p.translation});
  std::vector<PoseBlock> single_poses = single_view_poses(single, options, r->rig);
  ceres::Problem problem;
  const std::function<ceres::LossFunction*()> loss = [&]() -> ceres::LossFunction* {
    return options.huber_px > 0 ? new ceres::HuberLoss(options.huber_px) : nullptr;
  };
  for (size_t i = 0; i < views.size(); ++i) {
    for (size_t k = 0; k < views[i].board_points.size(); ++k) {
      const Eigen::Vector3d& p = views[i].board_points[k];
      problem.AddResidualBlock(BoardReprojectionError::Create(views[i].corners_low[k], p), loss(),
                               low_intr.data(), boards[i].rotation.coeffs().data(),
                               boards[i].translation.data());
      problem.AddResidualBlock(StereoBoardReprojectionError::Create(views[i].corners_high[k], p),
                               loss(), high_intr.data(), boards[i].rotation.coeffs().data(),
                               boards[i].translation.data(), rig_q.coeffs().data(), rig_t.data());
    }
    problem.SetManifold(boards[i].rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
  }
  add_single_views(single, &single_poses, low_intr.data(), high_intr.data(), &problem, loss);
  r->single_views = static_cast<int>(single_poses.size());
  problem.SetManifold(rig_q.coeffs().data(), new ceres::EigenQuaternionManifold);
  r->low_fixed = held_intrinsics(options, options.low_held, r->rig.low);
  r->high_fixed = held_intrinsics(options, options.high_held, r->rig.high);
  hold_intrinsics(&problem, low_intr.data(), r->low_fixed);
  hold_intrinsics(&problem, high_intr.data(), r->high_fixed);

  ceres::Solver::Summary summary;
  ceres::Solve(solver_options({.linear_solver = ceres::DENSE_SCHUR,
                               .max_iterations = options.max_iterations,
                               .function_tolerance = 1e-15,
                               .gradient_tolerance = 1e-15,
                               .parameter_tolerance = 1e-15}),
               &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    throw EstimationError("stereo calibration: refinement failed: " + summary.message);
  }
  r->iterations = static_cast<int>(summary.iterations.size()) - 1;
  const double n = summary.num_residuals_reduced;
  r->bic = n * std::log(2.0 * summary.final_cost / n) +
           summary.num_effective_parameters_reduced * std::log(n);
  r->rig.low = UnifiedCamera<double>(low_intr);
  r->rig.high = UnifiedCamera<double>(high_intr);
  r->rig.high_from_low = Rigid3d(rig_q, rig_t);
  for (size_t i = 0; i < views.size(); ++i)
    r->low_from_board[i] = Rigid3d(boards[i].rotation, boards[i].translation);
  if (options.compute_covariance) {
    const int dof = summary.num_residuals_reduced - summary.num_effective_parameters_reduced;
    const double variance = dof > 0 ? 2.0 * summary.final_cost / dof : NAN;
    set_covariance(&problem, variance, rig_q.coeffs().data(), rig_t.data(), low_intr.data(),
                   high_intr.data(), options, r);
  }
}

// `held` with the skew and the tangential terms held too, at 0 (`camera`'s are zeroed); false
// when the sensor held its tangential terms already (a calibration file's sensor held whole).
bool hold_skew_and_tangential(std::optional<std::array<bool, 11>>* held,
                              UnifiedCamera<double>* camera,
                              const std::array<bool, 11>& fixed_now) {
  using C = UnifiedCamera<double>;
  if (fixed_now[C::kK3] && fixed_now[C::kK4]) return false;
  std::array<bool, 11> h = fixed_now;
  h[C::kK3] = h[C::kK4] = h[C::kAlpha] = true;
  *held = h;
  Intrinsics p = camera->params();
  p[C::kK3] = p[C::kK4] = p[C::kAlpha] = 0.0;
  *camera = C(p);
  return true;
}

// Step 3 with the selection of the skew and tangential terms
// (StereoCalibrationOptions::select_tangential).
void refine_selecting(const std::vector<StereoView>& views,
                      const std::vector<SingleSensorView>& single,
                      const StereoCalibrationOptions& options, StereoCalibrationReport* r) {
  const StereoCalibrationReport start = *r;
  refine(views, single, options, r);
  if (!options.refine_intrinsics || !options.select_tangential) return;
  StereoCalibrationOptions held = options;
  StereoCalibrationReport other = start;
  const bool low = hold_skew_and_tangential(&held.low_held, &other.rig.low, r->low_fixed);
  const bool high = hold_skew_and_tangential(&held.high_held, &other.rig.high, r->high_fixed);
  if (!low && !high) return;
  refine(views, single, held, &other);
  std::ostringstream s;
  s << "skew and tangential terms (k3, k4) "
    << (other.bic <= r->bic ? "held at 0" : "as the sensors' calibrations")
    << " by the information criterion (BIC " << r->bic << " as calibrated, " << other.bic
    << " at 0)";
  if (other.bic <= r->bic) *r = std::move(other);
  r->model_note = s.str();
}

}  // namespace

void check_stereo_views(const std::vector<StereoView>& views, const std::string& what) {
  if (views.empty()) throw EstimationError(what + ": no view of a board");
  for (const StereoView& v : views) {
    if (v.corners_low.size() != v.board_points.size() ||
        v.corners_high.size() != v.board_points.size()) {
      throw EstimationError(what + ": view '" + v.name +
                            "': corner counts differ from the board's");
    }
  }
}

std::string StereoCalibrationOptions::invalid_reason() const {
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (!(huber_px >= 0)) return "huber_px must be >= 0";
  return "";
}

std::string StereoCalibrationReport::brief() const {
  std::ostringstream s;
  s << "stereo calibration: baseline " << rig.baseline_m() * 1e3 << " mm";
  if (std::isfinite(baseline_std_m)) s << " +- " << baseline_std_m * 1e3;
  s << ", rms " << rms_px << " px (low " << rms_px_low << ", high " << rms_px_high << ") over "
    << num_corners << " corners, closed form eq 9 rms " << closed_form_rms_m * 1e3 << " mm, "
    << iterations << " iterations";
  if (single_views > 0) s << "; " << single_views << " boards seen by one sensor only";
  if (!model_note.empty()) s << "; " << model_note;
  if (!order_note.empty()) s << "; " << order_note;
  return s.str();
}

std::string implausible_stereo_calibration(const StereoCalibrationReport& report) {
  std::ostringstream s;
  if (!(report.rms_px <= kMaxPlausibleStereoRmsPx)) {
    s << "the rig leaves an rms reprojection error of " << report.rms_px << " px (low "
      << report.rms_px_low << ", high " << report.rms_px_high << "), above the "
      << kMaxPlausibleStereoRmsPx
      << " px that any real rig stays under: are the two images of each view a pair (the same "
         "order on both sides), and the calibrations those of these sensors?";
  } else if (const double baseline = report.rig.baseline_m();
             std::isfinite(report.baseline_std_m) &&
             report.baseline_std_m > kMaxPlausibleBaselineRelativeStd * baseline) {
    s << "the pairs do not determine the rig: baseline " << baseline * 1e3 << " mm +- "
      << report.baseline_std_m * 1e3 << " mm, a standard deviation above "
      << kMaxPlausibleBaselineRelativeStd * 100 << " % of the baseline";
  }
  return s.str();
}

std::string swapped_sensors_reason(const StereoRig& rig) {
  const Eigen::Vector3d& t = rig.high_from_low.translation;
  if (!(t.z() < -kSwappedSensorsUpFraction * t.norm())) return "";
  std::ostringstream s;
  s << "the low sensor's centre is " << -t.z() * 1e3
    << " mm above the high sensor (high_from_low translation " << t.x() * 1e3 << ", " << t.y() * 1e3
    << ", " << t.z() * 1e3
    << " mm; z points down in the high sensor's frame): are --low and --high swapped?";
  return s.str();
}

StereoCalibrationReport calibrate_stereo(const UnifiedCamera<double>& low,
                                         const UnifiedCamera<double>& high,
                                         const std::vector<StereoView>& given_views,
                                         const StereoCalibrationOptions& options,
                                         const std::vector<SingleSensorView>& single) {
  if (const std::string why = options.invalid_reason(); !why.empty()) {
    throw std::invalid_argument("stereo calibration options: " + why);
  }
  for (const UnifiedCamera<double>* c : {&low, &high}) {
    if (const std::string why = c->invalid_reason(); !why.empty()) {
      throw std::invalid_argument(std::string("stereo calibration: ") +
                                  (c == &low ? "low" : "high") + " camera: " + why);
    }
  }
  check_stereo_views(given_views, "stereo calibration");
  std::vector<StereoView> views = given_views;
  const BoardOrderReport order = resolve_board_orders(low, high, options.order_prior, &views);
  StereoCalibrationReport report;
  report.high_order_reversed = order.reversed;
  report.order_note = order.note;
  report.rig.low = low;
  report.rig.high = high;
  report.low_fixed.fill(true);
  report.high_fixed.fill(true);
  closed_form(low, high, views, &report);
  report.rig.high_from_low = report.closed_form_high_from_low;
  for (const SingleSensorView& v : single) {
    if (v.corners.size() != v.board_points.size()) {
      throw EstimationError("stereo calibration: view '" + v.name +
                            "': corner count differs from the board's");
    }
  }
  if (options.refine) refine_selecting(views, single, options, &report);
  set_rms(views, &report);
  return report;
}

}  // namespace omni3d
