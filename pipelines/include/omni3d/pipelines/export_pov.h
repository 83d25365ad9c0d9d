#pragma once
// `omni3d export-pov`: per selected frame and sensor, a self-contained POV-Ray 3.7 scene
// NNNNNN_<sensor>.pov and the NNNNNN_<sensor>.ini that renders it (sim/pov_export.h), plus the
// image maps of the procedural textures, all in one folder (POV-Ray reads only its own folder).
//
//   run_export_pov_command({{scene, design, trajectory, -1, ""}, {}, "pov"}, std::cout);
#include <ostream>
#include <string>

#include "omni3d/pipelines/scene_selection.h"
#include "omni3d/sim/pov_export.h"

namespace omni3d::pipelines {

// After the flags (apps/cmd_export_pov.cpp checked the output folder, which holds no input).
struct ExportPovCommandOptions {
  SceneSelection scene;
  sim::PovExportOptions options;
  std::string out;  // the folder, written whole (StagingDir) or not at all
};

// The files loaded (load_scene_selection), the scenes, .ini files and textures written, one line
// on `log` saying how many and how to render them.
void run_export_pov_command(const ExportPovCommandOptions& options, std::ostream& log);

}  // namespace omni3d::pipelines
