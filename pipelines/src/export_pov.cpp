// `omni3d export-pov` after its flags (pipelines/export_pov.h).
#include "omni3d/pipelines/export_pov.h"

#include <cstdio>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/output_path.h"

namespace omni3d::pipelines {

void run_export_pov_command(const ExportPovCommandOptions& o, std::ostream& log) {
  const auto loaded = load_scene_selection(o.scene);
  const sim::PovExporter exporter(loaded->scene, o.options);
  StagingDir out(o.out);
  int written = 0;
  for (int frame : loaded->frame_indices) {
    for (const sim::DesignSensor* sensor : loaded->sensors) {
      char stem[64];
      std::snprintf(stem, sizeof(stem), "%06d_%s", frame, sensor->name.c_str());
      const std::string title = "frame " + std::to_string(frame) + ", sensor " + sensor->name;
      write_file_atomic(
          out.path() / (std::string(stem) + ".pov"),
          exporter.sensor_scene(*sensor, loaded->frames[frame].world_from_rig, title));
      write_file_atomic(out.path() / (std::string(stem) + ".ini"),
                        exporter.ini_file(*sensor, std::string(stem) + ".pov"));
      ++written;
    }
  }
  const auto textures = exporter.write_textures(out.path());
  out.commit();
  log << "omni3d export-pov: " << written << " scene(s) and " << textures.size()
      << " texture image(s) in " << o.out << " (render: cd " << o.out
      << " && povray NNNNNN_<sensor>.ini)\n";
}

}  // namespace omni3d::pipelines
