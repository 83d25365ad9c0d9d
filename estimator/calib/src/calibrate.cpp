// calibrate(): checks the views, initialises, refines (eq 7), rejects outlier views, refines again.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "omni3d/board/board_pose.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;

// Boards in the same place in every image give no information on the intrinsics.
constexpr double kSamePoseMeanShiftPx = 2.0;

double mean_corner_shift(const CalibrationView& a, const CalibrationView& b) {
  double sum = 0.0;
  for (size_t k = 0; k < a.corners_px.size(); ++k)
    sum += (a.corners_px[k] - b.corners_px[k]).norm();
  return sum / static_cast<double>(a.corners_px.size());
}

std::string list_rejected(const std::vector<RejectedView>& rejected) {
  std::string out;
  for (const RejectedView& r : rejected) out += "\n  " + r.name + ": " + r.reason;
  return out;
}

// Views with the board's corner count; the others are rejected with the reason.
std::vector<CalibrationView> usable_views(const std::vector<CalibrationView>& views,
                                          const BoardSpec& board,
                                          std::vector<RejectedView>* rejected) {
  std::vector<CalibrationView> usable;
  for (const CalibrationView& view : views) {
    if (static_cast<int>(view.corners_px.size()) != board.corner_count()) {
      rejected->push_back({view.name, "has " + std::to_string(view.corners_px.size()) +
                                          " corners, the board " + std::to_string(board.cols) +
                                          "x" + std::to_string(board.rows) + " has " +
                                          std::to_string(board.corner_count())});
      continue;
    }
    usable.push_back(view);
  }
  return usable;
}

// The UnifiedCamera index of a parameter's name, -1 for none.
int intrinsic_index(const std::string& name) {
  for (int i = 0; i < Camera::N; ++i) {
    if (name == Camera::names()[i]) return i;
  }
  return -1;
}

// A name that is no intrinsic's is a broken contract here: its reader checks it first.
int checked_intrinsic_index(const std::string& name, const std::string& who) {
  if (const std::string why = unknown_intrinsic_reason(name); !why.empty()) {
    throw std::invalid_argument(who + ": " + why);
  }
  return intrinsic_index(name);
}

constexpr double kComparisonTolerance = 1e-10;

// Bayesian information criterion of a refined model whose residuals are Gaussian of unknown
// variance: n ln(RSS / n) + p ln n. The rms is floored far below any corner noise so that
// noise-free data (RSS ~ 0) compare by the penalty.
double information_criterion(const CalibrationReport& report, size_t corners) {
  const double n = 2.0 * static_cast<double>(corners * report.views.size());
  int free_parameters = 6 * static_cast<int>(report.views.size());
  for (bool held : report.fixed) free_parameters += held ? 0 : 1;
  const double rms = std::max(report.rms_px, 1e-12);
  return n * std::log(rms * rms / 2.0) + free_parameters * std::log(n);
}

std::string radial_terms_name(const std::vector<int>& terms) {
  std::string name;
  for (int i : terms) name += std::string(name.empty() ? "" : " ") + Camera::names()[i];
  return name.empty() ? "none" : name;
}

std::vector<Rigid3d> solved_poses(const CalibrationReport& report) {
  std::vector<Rigid3d> poses;
  for (const ViewResult& view : report.views) poses.push_back(view.sensor_from_board);
  return poses;
}

// Eq 7 with none, then k1, k1 + k2, ... of the free radial terms (CalibrationOptions::
// select_radial_terms), each model refined from the one before; the smallest criterion wins.
// Without the selection, one refinement.
CalibrationReport refine_selecting_radial_terms(const Camera& start,
                                                const std::vector<Rigid3d>& start_poses,
                                                const std::vector<CalibrationView>& views,
                                                const BoardSpec& board,
                                                const CalibrationOptions& options) {
  std::vector<int> radial;
  for (int i : {Camera::kK1, Camera::kK2, Camera::kK5}) {
    if (!options.fixed[i]) radial.push_back(i);
  }
  if (!options.select_radial_terms || radial.empty()) {
    return refine_calibration(start, start_poses, views, board, options);
  }
  // The comparison needs each model's cost to a few digits (a criterion difference of 0.01 is
  // a relative cost change of 0.01 / residuals), not the last digits of its parameters: the
  // models stop at looser tolerances and the chosen one is refined on to the options' own.
  CalibrationOptions trial = options;
  trial.compute_covariance = false;
  trial.function_tolerance = std::max(options.function_tolerance, kComparisonTolerance);
  trial.parameter_tolerance = std::max(options.parameter_tolerance, kComparisonTolerance);
  for (int i : radial) trial.fixed[i] = true;
  std::vector<RadialModel> models;
  std::optional<CalibrationReport> best;
  Camera camera = start;
  std::vector<Rigid3d> poses = start_poses;
  int iterations = 0;
  double seconds = 0.0, initial_rms_px = 0.0;
  for (size_t terms = 0; terms <= radial.size(); ++terms) {
    if (terms > 0) trial.fixed[radial[terms - 1]] = false;
    CalibrationReport model = refine_calibration(camera, poses, views, board, trial);
    iterations += model.iterations;
    seconds += model.solve_seconds;
    if (terms == 0) initial_rms_px = model.initial_rms_px;
    const RadialModel row{
        radial_terms_name({radial.begin(), radial.begin() + static_cast<long>(terms)}),
        model.rms_px, information_criterion(model, board.points().size()), model.iterations};
    if (!best || row.bic < models[static_cast<size_t>(best->radial_choice)].bic) {
      best = model;
      best->radial_choice = static_cast<int>(models.size());
    }
    models.push_back(row);
    camera = model.camera;
    poses = solved_poses(model);
  }
  CalibrationOptions chosen = options;
  chosen.fixed = best->fixed;
  CalibrationReport report =
      refine_calibration(best->camera, solved_poses(*best), views, board, chosen);
  report.radial_models = models;
  report.radial_choice = best->radial_choice;
  report.iterations += iterations;  // of every model compared
  report.solve_seconds += seconds;
  report.initial_rms_px = initial_rms_px;
  return report;
}

double median_view_rms(const CalibrationReport& report) {
  std::vector<double> rms;
  for (const ViewResult& view : report.views) rms.push_back(view.rms_px);
  std::nth_element(rms.begin(), rms.begin() + static_cast<long>(rms.size() / 2), rms.end());
  return rms[rms.size() / 2];
}

double outlier_limit(const CalibrationReport& report, const CalibrationOptions& options) {
  return std::max(options.outlier_factor * median_view_rms(report), options.outlier_floor_px);
}

// The chosen radial terms, refined on `views` from `report`'s camera.
CalibrationReport refine_chosen(const CalibrationReport& report,
                                const std::vector<CalibrationView>& views,
                                const std::vector<Rigid3d>& poses, const BoardSpec& board,
                                const CalibrationOptions& options) {
  CalibrationOptions chosen = options;
  chosen.fixed = report.fixed;
  chosen.select_radial_terms = false;
  CalibrationReport refined = refine_calibration(report.camera, poses, views, board, chosen);
  refined.radial_models = report.radial_models;
  refined.radial_choice = report.radial_choice;
  return refined;
}

// A view outside the others' fit: its rms after the refinement with it, and refined again alone
// (its pose under the intrinsics refined without it).
struct Suspect {
  size_t index;
  double rms_with, rms_without;
};

// Rejects the views whose rms exceeds outlier_limit; the rest are refined again, and each
// rejected view is refined again alone (its pose under the intrinsics of the others). A view that
// then fits within the new limit is taken back (and everything refined once more); the others stay
// out, in *rejected with both figures.
CalibrationReport reject_outlier_views(const CalibrationReport& report,
                                       const std::vector<CalibrationView>& views,
                                       const BoardSpec& board, const CalibrationOptions& options,
                                       std::vector<RejectedView>* rejected) {
  const double limit = outlier_limit(report, options);
  std::vector<CalibrationView> kept;
  std::vector<Rigid3d> poses;
  std::vector<Suspect> suspects;
  for (size_t v = 0; v < report.views.size(); ++v) {
    const ViewResult& view = report.views[v];
    if (view.rms_px <= limit) {
      kept.push_back(views[v]);
      poses.push_back(view.sensor_from_board);
    } else {
      suspects.push_back({v, view.rms_px, 0.0});
    }
  }
  if (suspects.empty()) return report;
  if (kept.size() < 2) {
    throw EstimationError("calibration: fewer than 2 views are left after outlier rejection" +
                          list_rejected(*rejected));
  }
  CalibrationReport without = refine_chosen(report, kept, poses, board, options);
  const double new_limit = outlier_limit(without, options);
  const std::vector<Eigen::Vector3d> points = board.points();
  bool taken_back = false;
  for (Suspect& s : suspects) {
    const CalibrationView& view = views[s.index];
    const Rigid3d pose = estimate_board_pose(without.camera, view.corners_px, points);
    s.rms_without = board_reprojection_rms(without.camera, pose, view.corners_px, points);
    if (s.rms_without <= new_limit) {
      kept.push_back(view);
      poses.push_back(pose);
      taken_back = true;
      continue;
    }
    std::ostringstream reason;
    reason << "outlier: rms " << s.rms_with << " px after refinement, "
           << s.rms_with / median_view_rms(report) << " x the median view's (limit " << limit
           << " px = max(" << options.outlier_factor << " x median, " << options.outlier_floor_px
           << " px)); refined again alone under the intrinsics of the other views: rms "
           << s.rms_without << " px (limit " << new_limit << " px)";
    rejected->push_back({view.name, reason.str()});
  }
  return taken_back ? refine_chosen(without, kept, poses, board, options) : without;
}

}  // namespace

std::string unknown_intrinsic_reason(const std::string& name) {
  if (intrinsic_index(name) >= 0) return "";
  std::string known;
  for (const char* n : Camera::names()) known += std::string(known.empty() ? "" : ", ") + n;
  return "unknown parameter '" + name + "' (known: " + known + ")";
}

void CalibrationOptions::fix(const std::string& name) {
  fixed[checked_intrinsic_index(name, "CalibrationOptions::fix")] = true;
}

void CalibrationOptions::unfix(const std::string& name) {
  fixed[checked_intrinsic_index(name, "CalibrationOptions::unfix")] = false;
}

std::string CalibrationOptions::invalid_reason() const {
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (!(huber_px >= 0)) return "huber_px must be >= 0";
  if (!(function_tolerance > 0) || !(parameter_tolerance > 0)) return "tolerances must be > 0";
  if (!(outlier_factor >= 0) || !(outlier_floor_px >= 0)) return "outlier limits must be >= 0";
  if (threads < 1) return "threads must be >= 1";
  return "";
}

std::string CalibrationReport::brief() const {
  std::ostringstream out;
  out << "calibration: rms " << rms_px << " px over " << views.size() << " views ("
      << rejected.size() << " rejected), " << iterations << " iterations, " << solve_seconds
      << " s";
  return out.str();
}

std::string CalibrationReport::full() const {
  std::ostringstream out;
  out << brief() << "\n" << std::setprecision(10);
  for (int i = 0; i < Camera::N; ++i) {
    out << "  " << std::setw(8) << Camera::names()[i] << " = " << camera.params()[i] << "  +- "
        << std_dev[i] << "\n";
  }
  if (!covariance_ok) out << "  (no standard deviations: " << covariance_message << ")\n";
  for (size_t m = 0; m < radial_models.size(); ++m) {
    out << "  radial terms " << radial_models[m].terms << ": rms " << radial_models[m].rms_px
        << " px, BIC " << radial_models[m].bic
        << (static_cast<int>(m) == radial_choice ? "  (chosen)" : "") << "\n";
  }
  for (const std::string& w : correlation_warnings) out << "  warning: " << w << "\n";
  for (const ViewResult& view : views)
    out << "  view " << view.name << ": rms " << view.rms_px << " px\n";
  for (const RejectedView& r : rejected) out << "  rejected " << r.name << ": " << r.reason << "\n";
  out << "  ceres: " << termination << "\n";
  return out.str();
}

CalibrationReport calibrate(const std::vector<CalibrationView>& views, const BoardSpec& board,
                            const CalibrationOptions& options) {
  if (const std::string reason = board.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("calibration: board: " + reason);
  }
  std::vector<RejectedView> rejected;
  const std::vector<CalibrationView> usable = usable_views(views, board, &rejected);
  if (usable.size() < 2) {
    throw EstimationError("calibration needs boards in at least 2 images, got " +
                          std::to_string(usable.size()) + list_rejected(rejected));
  }
  double largest_shift = 0.0;
  for (const CalibrationView& view : usable) {
    largest_shift = std::max(largest_shift, mean_corner_shift(usable.front(), view));
  }
  if (largest_shift < kSamePoseMeanShiftPx) {
    throw EstimationError("calibration: every board is in the same pose (corners move by < " +
                          std::to_string(kSamePoseMeanShiftPx) +
                          " px between images): move the board between images");
  }

  std::vector<std::optional<Rigid3d>> start_poses;
  const Camera start = initialise_calibration(usable, board, options.init, &start_poses, &rejected);
  std::vector<CalibrationView> initialised;
  std::vector<Rigid3d> poses;
  for (size_t v = 0; v < usable.size(); ++v) {
    if (!start_poses[v]) continue;
    initialised.push_back(usable[v]);
    poses.push_back(*start_poses[v]);
  }
  if (initialised.size() < 2) {
    throw EstimationError("calibration: fewer than 2 views could be initialised" +
                          list_rejected(rejected));
  }
  CalibrationReport report =
      refine_selecting_radial_terms(start, poses, initialised, board, options);

  if (options.outlier_factor > 0) {
    report = reject_outlier_views(report, initialised, board, options, &rejected);
  }
  report.rejected = rejected;
  return report;
}

}  // namespace omni3d
