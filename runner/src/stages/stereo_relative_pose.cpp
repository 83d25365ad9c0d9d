// Stage "stereo_relative_pose" (paper Table 3): the relative pose of two stacked sensors from
// boards seen by both, by closed form (eqs 8-9) and joint refinement (omni3d_stereo).
//
//   - name: relpose
//     type: stereo_relative_pose
//     params:
//       sensor: {...}            # both sensors (stereo_scene.h)
//       baseline: 0.10           # metres, high sensor above the low one, perfectly aligned
//       boards: [{cols: 9, rows: 6, square: 0.04, centre: [0.8, 0, 0.05]}, ...]   # one per pair
//       noise_px: 0.0            # Gaussian noise on the exact corner pixels (per axis)
//       refine_intrinsics: false
//
// Observations: exact corner pixels through the real mirrors (no rendering or detection: the
// stage isolates the relative pose). Estimator intrinsics: each sensor's exact unified model.
// Writes stereo_calib.yaml (the estimate, pipelines/stereo_calib_file.h). Scoring against the true
// rig happens here only.
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

#include "omni3d/io/error.h"
#include "omni3d/pipelines/stereo_calib_file.h"
#include "omni3d/reports/paper_values.h"
#include "omni3d/stereo/stereo_calibration.h"
#include "pair_figures.h"
#include "stages.h"
#include "stereo_scene.h"
#include "stereo_tables.h"

namespace omni3d {

nlohmann::json table3_result(const StereoCalibrationReport& r, const Rigid3d& true_high_from_low,
                             const std::string& note) {
  const Eigen::Vector3d t_mm = r.rig.high_from_low.translation * 1e3;
  const double true_mm = true_high_from_low.translation.norm() * 1e3;
  const double norm_error_pct = std::abs(t_mm.norm() - true_mm) / true_mm * 100.0;
  const Eigen::Matrix3d rot = r.rig.high_from_low.rotation.toRotationMatrix();
  const double rot_error_deg =
      rotation_angle_between(r.rig.high_from_low, true_high_from_low) * 180.0 / M_PI;
  const double closed_form_error_pct =
      std::abs(r.closed_form_high_from_low.translation.norm() * 1e3 - true_mm) / true_mm * 100.0;

  nlohmann::json metrics = {
      {"baseline_mm", t_mm.norm()},
      {"baseline_error_pct", norm_error_pct},
      {"closed_form_baseline_error_pct", closed_form_error_pct},
      {"translation_mm", {{"x", t_mm.x()}, {"y", t_mm.y()}, {"z", t_mm.z()}}},
      {"translation_error_mm", (t_mm - true_high_from_low.translation * 1e3).norm()},
      {"rotation_error_deg", rot_error_deg},
      {"rms_px", r.rms_px},
      {"baseline_std_mm", std::isfinite(r.baseline_std_m) ? r.baseline_std_m * 1e3 : -1.0},
      {"views", static_cast<int>(r.low_from_board.size())}};
  auto row3 = [&](int i) {
    std::ostringstream paper_row, our_row;
    paper_row << std::fixed << std::setprecision(4) << paper::kTable3Rotation[3 * i] << " "
              << paper::kTable3Rotation[3 * i + 1] << " " << paper::kTable3Rotation[3 * i + 2];
    our_row << std::fixed << std::setprecision(6) << rot(i, 0) << " " << rot(i, 1) << " "
            << rot(i, 2);
    return nlohmann::json::array(
        {"R row " + std::to_string(i + 1), paper_row.str(), our_row.str()});
  };
  nlohmann::json rows = {row3(0),
                         row3(1),
                         row3(2),
                         {"T x (mm)", paper::kTable3TranslationMm[0], t_mm.x()},
                         {"T y (mm)", paper::kTable3TranslationMm[1], t_mm.y()},
                         {"T z (mm)", paper::kTable3TranslationMm[2], t_mm.z()},
                         {"|T| (mm)", paper::kTable3TranslationNormMm, t_mm.norm()},
                         {"|T| error (%)", paper::kTable3TranslationNormErrorPct, norm_error_pct},
                         {"rotation error (deg)", nullptr, rot_error_deg},
                         {"reprojection rms (px)", nullptr, r.rms_px}};
  nlohmann::json table = {{"title", "Table 3: relative pose of the two sensors"},
                          {"columns", {"", "paper", "omni3d"}},
                          {"rows", rows},
                          {"note", note + " " + r.brief()}};
  return {{"metrics", metrics},
          {"tables", nlohmann::json::array({table})},
          {"files", {"stereo_calib.yaml"}}};
}

nlohmann::json run_stereo_relative_pose_stage(const ConfigNode& params, StageContext& ctx) {
  const CatadioptricSensor sensor = stages::read_sensor(params.at("sensor"));
  const double baseline = params.at("baseline").as_double(1e-3, 10.0);
  const std::vector<stages::PlacedBoard> boards = stages::read_boards(params.at("boards"));
  const double noise_px = stages::read_noise_px(params);
  StereoCalibrationOptions options;
  options.refine_intrinsics = params.get_or<bool>("refine_intrinsics", false);
  ctx.params_read();

  const Rigid3d low_from_rig = stages::rig_from_sensor_at(0.0).inverse();
  const Rigid3d high_from_rig = stages::rig_from_sensor_at(baseline).inverse();
  const Rigid3d true_high_from_low = high_from_rig * low_from_rig.inverse();
  std::mt19937_64 rng(ctx.seed);
  std::vector<StereoView> views;
  for (const stages::PlacedBoard& b : boards) {
    const auto low = stages::observe_board(sensor, low_from_rig, b, noise_px, rng);
    const auto high = stages::observe_board(sensor, high_from_rig, b, noise_px, rng);
    if (!low || !high) {
      throw params.at("boards").error("board '" + b.name + "' is not fully seen by both sensors");
    }
    views.push_back({b.name, b.spec.points(), *low, *high});
  }
  const UnifiedCamera<double> unified = sensor.unified_camera();
  const StereoCalibrationReport r = calibrate_stereo(unified, unified, views, options);
  pipelines::write_stereo_calib(ctx.out_dir / "stereo_calib.yaml", r.rig, &r);

  std::ostringstream note;
  note << views.size() << " board pairs, true baseline "
       << true_high_from_low.translation.norm() * 1e3
       << " mm, sensors aligned. Corners: exact projections through the real mirrors, noise "
       << noise_px << " px per axis (no rendering/detection). Intrinsics: the exact unified model"
       << (options.refine_intrinsics ? ", refined jointly" : ", held") << ".";
  nlohmann::json result = table3_result(r, true_high_from_low, note.str());
  const Eigen::Vector2i size(sensor.camera().width, sensor.camera().height);
  result["figures"] =
      nlohmann::json::array({stages::stereo_residuals_figure(ctx.out_dir, r, views, size)});
  return result;
}

}  // namespace omni3d
