// `omni3d render` after its flags (pipelines/render.h).
#include "omni3d/pipelines/render.h"

#include "omni3d/pipelines/stereo_calib_file.h"
#include "omni3d/sim/scene_io.h"

namespace omni3d::pipelines {

void write_sequence_stereo_calib(const std::filesystem::path& folder,
                                 const sim::SequenceTruth& truth) {
  if (truth.sensors.size() != 2) return;
  const Rigid3d high_from_low =
      truth.sensors[1].sensor_from_rig * truth.sensors[0].sensor_from_rig.inverse();
  write_stereo_calib(folder / "stereo_calib.yaml",
                     StereoRig{truth.sensors[0].unified, truth.sensors[1].unified, high_from_low});
}

void run_render_command(const RenderCommandOptions& o) {
  const sim::Scene scene = sim::load_scene(o.scene);
  const sim::SensorDesign design = sim::load_design(o.design);
  sim::TrajectorySpec trajectory;
  if (!o.trajectory.empty()) {
    trajectory = sim::load_trajectory(o.trajectory);
  } else {
    trajectory.name = "static";
    trajectory.poses = {Rigid3d()};  // one frame, rig at the world origin
  }
  sim::render_sequence(scene, design, trajectory, o.render, o.out, write_sequence_stereo_calib);
}

}  // namespace omni3d::pipelines
