// `omni3d compare-renderers` after its flags (pipelines/compare_renderers.h).
#include "omni3d/pipelines/compare_renderers.h"

#include <nlohmann/json.hpp>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/output_path.h"

namespace omni3d::pipelines {

void run_compare_renderers_command(const CompareRenderersCommandOptions& o, std::ostream& log) {
  const auto loaded = load_scene_selection(o.scene);
  check_disk_space(
      o.out, sim::agreement_disk_bytes(loaded->scene, loaded->sensors,
                                       loaded->frames[loaded->frame_indices.front()], o.options));
  StagingDir out(o.out);
  nlohmann::json result = nlohmann::json::object();
  for (int frame : loaded->frame_indices) {
    for (const sim::DesignSensor* sensor : loaded->sensors) {
      const sim::AgreementReport report = sim::compare_renderers(
          loaded->scene, loaded->design, *sensor, loaded->frames[frame], out.path(), o.options);
      log << "frame " << frame << " " << report.brief() << "\n";
      result[std::to_string(frame)][sensor->name] = report.to_json();
    }
  }
  write_json_atomic(out.path() / "agreement.json", result);
  out.commit();
}

}  // namespace omni3d::pipelines
