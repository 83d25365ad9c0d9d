#pragma once
// `omni3d compare-renderers`: the same scene, sensor and frame rendered with omni3d and with
// POV-Ray at matched anti-aliasing (sim/renderer_agreement.h); the two renders, their difference
// and agreement.json in one folder.
//
//   run_compare_renderers_command({{scene, design, "", 0, ""}, {}, "cmp"}, std::cout);
#include <ostream>
#include <string>

#include "omni3d/pipelines/scene_selection.h"
#include "omni3d/sim/renderer_agreement.h"

namespace omni3d::pipelines {

// After the flags (apps/cmd_compare_renderers.cpp checked the output folder, which holds no
// input).
struct CompareRenderersCommandOptions {
  SceneSelection scene;
  sim::AgreementOptions options;
  std::string out;  // the folder, written whole (StagingDir) or not at all
};

// The files loaded (load_scene_selection), the disk space the first view needs checked, each
// selected frame and sensor compared (one line on `log` each: PSNR in the mirror disc, the
// board-corner agreement, both times), agreement.json written.
void run_compare_renderers_command(const CompareRenderersCommandOptions& options,
                                   std::ostream& log);

}  // namespace omni3d::pipelines
