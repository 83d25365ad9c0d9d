// Stage "mirror_fidelity": how well the unified model describes the real mirror-and-camera
// sensor, at the single-viewpoint placement and with the camera moved off F'.
//
// 1. Nominal: the exact reflection map (CatadioptricSensor::project_exact) against the unified
//    model with the mirror's exact xi and gamma (HyperbolicMirror), over a dense grid of bearings
//    that covers the mirror from `inner_radius_fraction` of the rim out to the rim.
// 2. For each displacement of the camera centre (along the axis, across it) and each tilt of the
//    camera about the sensor's x axis: the exact map of the same points (those still seen through
//    the mirror and inside the image), and the best unified model with distortion (all 11
//    parameters, from the nominal model, by Ceres) fitted to it. The rms and max residual of that
//    fit is what breaking the single viewpoint costs; the points lie at each of `distances_m`, so
//    a non-central map cannot be absorbed by a central model.
//
//   params:
//     mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}     # metres
//     camera: {width: 1024, height: 1024, rim_fill: 0.95}   # or focal_px instead of rim_fill
//     grid: {radial: 40, azimuthal: 90, inner_radius_fraction: 0.1}
//     distances_m: [1.0, 10.0]
//     displacements_mm: [0.1, 0.5, 1, 2, 5]
//     tilts_deg: [0.1, 0.5, 1]
#include <ceres/ceres.h>

#include <cmath>
#include <cstdio>

#include "mirror_grid.h"
#include "omni3d/costs/solver_options.h"
#include "omni3d/io/error.h"
#include "omni3d/model/hyperbolic_mirror.h"
#include "omni3d/reports/paper_values.h"
#include "stages.h"

namespace omni3d {
namespace {

using stages::Correspondences;
using stages::exact_map;
using stages::label_number;
using stages::mirror_grid_points;
using stages::read_camera;
using stages::read_list;
using stages::read_mirror;

using Camera = UnifiedCamera<double>;
using nlohmann::json;

// Residual of one point for a fit of all 11 parameters [xi, k1..k5, alpha, gamma_u, gamma_v, u0,
// v0] (one block), with UnifiedCamera's analytic Jacobian.
class UnifiedReprojection : public ceres::SizedCostFunction<2, Camera::N> {
 public:
  UnifiedReprojection(Eigen::Vector3d point, Eigen::Vector2d observed)
      : point_(std::move(point)), observed_(std::move(observed)) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Camera camera{Eigen::Map<const Camera::VecN>(parameters[0])};
    Eigen::Vector2d pixel;
    Camera::Mat2N d_pixel_d_params;
    const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    if (!camera.project(point_, &pixel, nullptr, want_jacobian ? &d_pixel_d_params : nullptr)) {
      return false;  // outside the model's domain: Ceres rejects the step
    }
    Eigen::Map<Eigen::Vector2d> residual(residuals);
    residual = pixel - observed_;
    if (want_jacobian) {
      Eigen::Map<Eigen::Matrix<double, 2, Camera::N, Eigen::RowMajor>> jacobian(jacobians[0]);
      jacobian = d_pixel_d_params;
    }
    return true;
  }

 private:
  Eigen::Vector3d point_;
  Eigen::Vector2d observed_;
};

struct Residuals {
  double rms_px = 0.0;
  double max_px = 0.0;
};

Residuals residuals_of(const Camera& camera, const Correspondences& data) {
  Residuals out;
  double sum2 = 0.0;
  for (size_t i = 0; i < data.points.size(); ++i) {
    Eigen::Vector2d px;
    const double error = camera.project(data.points[i], &px)
                             ? (px - data.pixels[i]).norm()
                             : std::numeric_limits<double>::infinity();
    sum2 += error * error;
    out.max_px = std::max(out.max_px, error);
  }
  out.rms_px = data.points.empty() ? 0.0 : std::sqrt(sum2 / data.points.size());
  return out;
}

struct Fit {
  Camera camera;
  Residuals residuals;
  int iterations = 0;
  bool converged = false;
};

Fit fit_unified(const Camera& start, const Correspondences& data) {
  Camera::VecN params = start.params();
  ceres::Problem problem;
  for (size_t i = 0; i < data.points.size(); ++i) {
    problem.AddResidualBlock(new UnifiedReprojection(data.points[i], data.pixels[i]), nullptr,
                             params.data());
  }
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options({.linear_solver = ceres::DENSE_NORMAL_CHOLESKY,
                               .max_iterations = 2000,
                               .function_tolerance = 1e-12,
                               .gradient_tolerance = 1e-16,
                               .parameter_tolerance = 1e-16}),
               &problem, &summary);
  Fit fit{Camera(params),
          {},
          static_cast<int>(summary.iterations.size()),
          summary.termination_type == ceres::CONVERGENCE};
  fit.residuals = residuals_of(fit.camera, data);
  return fit;
}

// "0.5" -> "0p5": metric keys are joined by dots, so numbers in keys use 'p'.
std::string key_number(double value) {
  std::string out = label_number(value);
  for (char& c : out) c = c == '.' ? 'p' : c;
  return out;
}

struct Placement {
  std::string key;    // metric key
  std::string label;  // table row
  Rigid3d sensor_from_camera;
};

std::vector<Placement> placements(const HyperbolicMirror& mirror,
                                  const std::vector<double>& displacements_mm,
                                  const std::vector<double>& tilts_deg) {
  const Rigid3d nominal = CatadioptricSensor::nominal_placement(mirror);
  std::vector<Placement> out{{"nominal", "at F' (nominal)", nominal}};
  for (double mm : displacements_mm) {
    Rigid3d along = nominal, across = nominal;
    along.translation.z() += mm * 1e-3;
    across.translation.x() += mm * 1e-3;
    out.push_back({"along_" + key_number(mm) + "mm",
                   "moved " + label_number(mm) + " mm along the axis", along});
    out.push_back({"across_" + key_number(mm) + "mm",
                   "moved " + label_number(mm) + " mm across the axis", across});
  }
  for (double deg : tilts_deg) {
    Rigid3d tilted = nominal;
    tilted.rotation =
        Eigen::AngleAxisd(deg * M_PI / 180.0, Eigen::Vector3d::UnitX()) * nominal.rotation;
    out.push_back(
        {"tilt_" + key_number(deg) + "deg", "tilted " + label_number(deg) + " deg", tilted});
  }
  return out;
}

}  // namespace

json run_mirror_fidelity_stage(const ConfigNode& params, StageContext& ctx) {
  const HyperbolicMirror mirror = read_mirror(params.at("mirror"));
  if (const std::string reason = mirror.invalid_reason(); !reason.empty()) {
    throw params.at("mirror").error(reason);
  }
  const PinholeCamera pinhole = read_camera(params.at("camera"), mirror);
  const ConfigNode grid = params.at("grid");
  const int radial = grid.at("radial").as_int(2, 2000);
  const int azimuthal = grid.at("azimuthal").as_int(3, 4000);
  const double inner = grid.get_or<double>("inner_radius_fraction", 0.1);
  if (!(inner > 0.0 && inner < 1.0))
    throw grid.at("inner_radius_fraction").error("must be in (0, 1)");
  const std::vector<double> distances = read_list(params, "distances_m", 0.05, 1e4);
  if (distances.empty()) throw params.at("distances_m").error("needs at least one distance");
  const std::vector<double> displacements = read_list(params, "displacements_mm", 0.0, 50.0);
  const std::vector<double> tilts = read_list(params, "tilts_deg", 0.0, 20.0);
  ctx.params_read();

  const std::vector<Eigen::Vector3d> points =
      mirror_grid_points(mirror, radial, azimuthal, inner, distances);
  const CatadioptricSensor nominal_sensor(mirror, pinhole,
                                          CatadioptricSensor::nominal_placement(mirror));
  const Camera nominal_model = nominal_sensor.unified_camera();

  json metrics = {{"xi", mirror.xi()},
                  {"gamma_px", mirror.gamma(pinhole.fx)},
                  {"focal_px", pinhole.fx},
                  {"rim_radius_px", nominal_sensor.rim_image_radius_px()},
                  {"grid_points", points.size()}};
  json rows = json::array();
  for (const Placement& placement : placements(mirror, displacements, tilts)) {
    if (metrics.contains(placement.key)) {
      throw params.error("the placement " + placement.key + " is listed twice");
    }
    const CatadioptricSensor sensor(mirror, pinhole, placement.sensor_from_camera);
    const Correspondences data = exact_map(sensor, points);
    if (data.points.size() < 20) {
      throw EstimationError("mirror_fidelity: only " + std::to_string(data.points.size()) +
                            " grid points are seen through the mirror for " + placement.label);
    }
    const Residuals unfitted = residuals_of(nominal_model, data);
    const Fit fit = fit_unified(nominal_model, data);
    metrics[placement.key] = {{"points", data.points.size()},
                              {"nominal_model_rms_px", unfitted.rms_px},
                              {"nominal_model_max_px", unfitted.max_px},
                              {"fit_rms_px", fit.residuals.rms_px},
                              {"fit_max_px", fit.residuals.max_px},
                              {"fit_converged", fit.converged},
                              {"fit_iterations", fit.iterations},
                              {"fit_xi", fit.camera.xi()}};
    rows.push_back({placement.label, data.points.size(), unfitted.rms_px, unfitted.max_px,
                    fit.residuals.rms_px, fit.residuals.max_px});
  }
  char note[512];
  std::snprintf(note, sizeof(note),
                "Mirror a = %g m, b = %g m, rim %g m (xi = %.6f); camera %dx%d, f = %.2f px. "
                "Points at %zu distance(s) along %d x %d bearings over the mirror. 'Model for "
                "F'': the unified model with the mirror's exact xi and gamma, as if the camera "
                "were still at F'; 'refit': all 11 parameters (with distortion) fitted by Ceres. "
                "The paper gives no figure for misalignment; its "
                "calibration error on real images (Table 2) is %.2f px mean.",
                mirror.a, mirror.b, mirror.rim_radius, mirror.xi(), pinhole.width, pinhole.height,
                pinhole.fx, distances.size(), radial, azimuthal, paper::kTable2MeanErrorPx);
  json table = {{"title", "What breaking the single viewpoint costs (pixels)"},
                {"columns",
                 {"camera placement", "points", "model for F' rms", "model for F' max", "refit rms",
                  "refit max"}},
                {"rows", rows},
                {"note", note}};
  return {{"metrics", metrics}, {"tables", nlohmann::json::array({table})}};
}

}  // namespace omni3d
