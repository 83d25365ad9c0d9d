#pragma once
// `omni3d render`: a scene seen by a sensor design rendered into a sequence folder with its ground
// truth (sim/render.h, render_sequence), and, for a stereo design, the folder's stereo_calib.yaml
// (stereo_calib_file.h), which `omni3d slam SEQ` takes by default.
//
//   RenderCommandOptions o;   // the scene, design and trajectory files, the options, the folder
//   run_render_command(o);
#include <filesystem>
#include <string>

#include "omni3d/sim/render.h"
#include "omni3d/sim/truth.h"

namespace omni3d::pipelines {

// A stereo render's stereo_calib.yaml in `folder`: the unified models of its two sensors and
// their high_from_low (from each sensor_from_rig); nothing for a design of one sensor.
void write_sequence_stereo_calib(const std::filesystem::path& folder,
                                 const sim::SequenceTruth& truth);

// After the flags (apps/cmd_render.cpp checked the output folder, which holds no input).
struct RenderCommandOptions {
  std::string scene, design;  // the scene and sensor design files
  std::string trajectory;     // empty: one frame, the rig at the world origin
  sim::RenderOptions render;
  std::string out;  // the sequence folder
};

// The scene, the design and the trajectory loaded (in that order), then the sequence rendered
// with write_sequence_stereo_calib.
void run_render_command(const RenderCommandOptions& options);

}  // namespace omni3d::pipelines
