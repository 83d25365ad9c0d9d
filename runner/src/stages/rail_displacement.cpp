// Stage "rail_displacement" (paper Table 4): one sensor moves along a rail; each position's
// displacement from the first is estimated from the boards seen at both positions (the stereo
// calibration of "first position" and "this position", omni3d_stereo).
//
//   - name: rail
//     type: rail_displacement
//     params:
//       sensor: {...}                 # stereo_scene.h
//       height: 0.0                   # sensor focus height in the rig frame, metres
//       direction: [1, 0, 0]          # rail direction, rig frame
//       steps: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]   # metres from the first position
//       boards: [...]                 # five boards in the room (stereo_scene.h)
//       noise_px: 0.0
//
// Observations: exact corner pixels through the real mirror (no rendering/detection); the
// estimator uses the sensor's exact unified model. Boards not fully seen at both positions are
// left out of that step (counted in the metrics).
#include <random>
#include <sstream>

#include "omni3d/io/error.h"
#include "omni3d/reports/paper_values.h"
#include "rail_table.h"
#include "stages.h"
#include "stereo_scene.h"

namespace omni3d {

nlohmann::json run_rail_displacement_stage(const ConfigNode& params, StageContext& ctx) {
  const CatadioptricSensor sensor = stages::read_sensor(params.at("sensor"));
  const double height = params.get_or<double>("height", 0.0);
  const std::vector<double> d = params.at("direction").as_doubles(3);
  const Eigen::Vector3d direction = Eigen::Vector3d(d[0], d[1], d[2]).normalized();
  const std::vector<double> steps = params.at("steps").as_doubles();
  const std::vector<stages::PlacedBoard> boards = stages::read_boards(params.at("boards"));
  const double noise_px = stages::read_noise_px(params);
  ctx.params_read();
  const UnifiedCamera<double> unified = sensor.unified_camera();

  std::mt19937_64 rng(ctx.seed);
  auto sensor_from_rig_at = [&](double s) {
    Rigid3d rig_from_sensor = stages::rig_from_sensor_at(height);
    rig_from_sensor.translation += s * direction;
    return rig_from_sensor.inverse();
  };
  const Rigid3d first_from_rig = sensor_from_rig_at(0.0);
  std::vector<std::optional<std::vector<Eigen::Vector2d>>> first;
  for (const auto& b : boards)
    first.push_back(stages::observe_board(sensor, first_from_rig, b, noise_px, rng));

  stages::RailTable table;
  for (size_t j = 0; j < steps.size(); ++j) {
    const Rigid3d here_from_rig = sensor_from_rig_at(steps[j]);
    std::vector<StereoView> views;
    for (size_t b = 0; b < boards.size(); ++b) {
      const auto here = stages::observe_board(sensor, here_from_rig, boards[b], noise_px, rng);
      if (first[b] && here)
        views.push_back({boards[b].name, boards[b].spec.points(), *first[b], *here});
    }
    if (views.empty()) {
      throw params.at("steps").error("no board is seen at both the first position and step " +
                                     std::to_string(j + 1));
    }
    table.add_step(steps[j], views, unified);
  }
  std::ostringstream note;
  note << boards.size() << " boards; corners: exact projections through the real mirror, noise "
       << noise_px << " px per axis (no rendering/detection); intrinsics: the exact unified model. "
       << "Paper: real images, under " << paper::kTable4MaxErrorPct << " % error.";
  return table.result(note.str(), ctx.out_dir);
}

}  // namespace omni3d
