#pragma once
// Runs POV-Ray 3.7 on an exported scene and reads the image back, anti-aliased exactly like our
// renderer: POV-Ray renders n times the resolution with its own anti-aliasing off (one ray
// through each sub-pixel centre) and the result is box-filtered n x n. Its pixel (i', j') is then
// our stratified sample (i' + 0.5) / n - 0.5 (see pov_camera()): with RenderOptions::sampling =
// PixelSampling::kGrid both renderers average the same n x n rays per pixel. (POV-Ray's own
// Sampling_Method 1 at threshold 0 would add the pixel centre's ray with weight 1 / (n^2 + 1), a
// different filter.)
//
//   PovrayOptions options;  options.samples_per_axis = 4;
//   PovrayResult result = render_with_povray("out/scene_low.pov", 1024, 1024, options);
//   cv::Mat radiance = result.radiance;   // CV_32F, linear
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace omni3d::sim {

struct PovrayOptions {
  std::string executable;    // empty: $OMNI3D_POVRAY when set, else `povray` on the PATH
  int samples_per_axis = 4;  // n: rendered at n x n times the pixels, then box-filtered
  int threads = 1;           // POV-Ray's work threads (+WT); its output does not depend on it
  // Use POV-Ray's own anti-aliasing instead (Sampling_Method 1, threshold 0, depth n, no jitter:
  // n x n rays plus the centre ray per pixel, at the final resolution): how a user would render
  // the exported scene; the benchmark uses it. Not the same filter as ours (see above).
  bool native_antialiasing = false;
};

struct PovrayResult {
  cv::Mat radiance;            // CV_32F, width x height, linear (mean of POV-Ray's R, G, B)
  double seconds = 0.0;        // wall time of the POV-Ray process (parse + render + write)
  double parse_seconds = 0.0;  // POV-Ray's own "Parse Time" (reading the scene and textures)
  double trace_seconds = 0.0;  // POV-Ray's own "Trace Time" (the rays)
  std::filesystem::path log;   // POV-Ray's messages, beside the .pov file
};

// The POV-Ray executable that `executable` (or $OMNI3D_POVRAY, or `povray` on the PATH) names.
// Throws InputError ("POV-Ray not found ...") when there is none.
std::filesystem::path find_povray(const std::string& executable = "");

// Renders `pov_file` (run from its own folder, with a povray.conf that permits file I/O in that
// folder only) to <stem>.povray.exr beside it, then box-filters it. A file with any directive
// other than #version and #declare (what the exporter writes) is refused unrun: POV-Ray 3.7's
// own file I/O restrictions are not applied (see povray_runner.cpp). Throws InputError when
// POV-Ray is missing or fails (the message quotes the end of its log).
PovrayResult render_with_povray(const std::filesystem::path& pov_file, int width, int height,
                                const PovrayOptions& options);

}  // namespace omni3d::sim
