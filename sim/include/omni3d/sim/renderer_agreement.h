#pragma once
// Agreement between our Embree renderer and POV-Ray on the same scene, sensor and frame, at
// matched anti-aliasing (both average the same n x n stratified rays per pixel with a box
// filter: see povray_runner.h). Reports PSNR inside the mirror disc and the difference between
// the checkerboard corners measured in the two images (cv::cornerSubPix started from the true
// corner pixels of the truth, in both images).
//
//   AgreementOptions options;  options.samples_per_axis = 4;
//   AgreementReport report = compare_renderers(scene, design, design.sensors[0], frame, "out/cmp",
//                                              options);
//   std::cout << report.brief() << "\n";
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "omni3d/sim/design.h"
#include "omni3d/sim/pov_export.h"
#include "omni3d/sim/povray_runner.h"
#include "omni3d/sim/render.h"
#include "omni3d/sim/scene.h"
#include "omni3d/sim/trajectory.h"

namespace omni3d::sim {

struct AgreementOptions {
  int samples_per_axis = 4;  // n: n x n rays per pixel in both renderers
  int threads = 0;           // our renderer's threads (0: all cores)
  // Our renderer's sample placement. kGrid (stratum centres) traces exactly POV-Ray's rays (its
  // n-times larger image's pixel centres); the renderer's default, kMultiJittered, shows how
  // much the jitter alone changes.
  PixelSampling sampling = PixelSampling::kGrid;
  PovrayOptions povray;         // executable, POV-Ray threads (samples_per_axis is set from n)
  PovExportOptions pov_export;  // units, texture resolution, exposure
  int corner_half_window = 3;   // cornerSubPix window: (2 h + 1)^2 pixels
  // Both refinements start from the true corner plus this offset (pixels), so that they iterate
  // rather than stop at once; the same start in both images.
  Eigen::Vector2d corner_start_offset_px = Eigen::Vector2d(0.5, -0.3);
  double corner_max_shift_px = 1.0;  // a refined corner farther than this from the truth (in
                                     // either image) is left out as a failed refinement
  bool write_images = true;          // write both renders and their difference as EXR in work_dir

  std::string invalid_reason() const;
};

struct AgreementReport {
  std::string sensor;
  int width = 0, height = 0;
  int samples_per_axis = 0;
  int disc_pixels = 0;                // pixels inside the mirror disc (our mask)
  double psnr_db = 0.0;               // 10 log10(1 / mean squared difference) in the disc, values
                                      // clamped to [0, 1] as in the image files
  double rms_difference = 0.0;        // sqrt(mean squared difference) in the disc
  double max_abs_difference = 0.0;    // largest |difference| in the disc
  int corners = 0;                    // visible true corners refined in both images
  int corners_dropped = 0;            // visible corners whose refinement failed in either image
  double corner_rms_px = 0.0;         // rms distance between the two refined positions
  double corner_max_px = 0.0;         // largest such distance
  double omni3d_corner_rms_px = 0.0;  // rms distance from the truth, our image
  double povray_corner_rms_px = 0.0;  // rms distance from the truth, POV-Ray's image
  double omni3d_seconds = 0.0;        // Renderer construction + render of this sensor
  double povray_seconds = 0.0;        // the POV-Ray process (parse + render + write)
  double povray_parse_seconds = 0.0;  // of which POV-Ray's parse (scene and texture files)
  double povray_trace_seconds = 0.0;  // of which POV-Ray's trace (the rays)

  std::string brief() const;
  // The numbers above, named as here. Times vary from run to run: `with_times` false leaves them
  // out (scenario metrics must be the same bytes for the same input).
  nlohmann::json to_json(bool with_times = true) const;
};

// At most the bytes that compare_renderers leaves in its work_dir for `sensors` at `frame` (other
// frames rewrite the same files): the image maps (uncompressed), and per sensor its .pov, POV-Ray's
// image (n x n times larger, RGBA float) and the three EXRs. Throws as PovExporter does (too
// many texels), before anything is sampled or written.
std::uintmax_t agreement_disk_bytes(const Scene& scene,
                                    const std::vector<const DesignSensor*>& sensors,
                                    const TrajectoryFrame& frame, const AgreementOptions& options);

// Renders `sensor` of `rig` at `frame` with both renderers (the POV-Ray files go to work_dir,
// which must exist) and compares them. Throws InputError when the scene cannot be exported or
// POV-Ray is missing.
AgreementReport compare_renderers(const Scene& scene, const SensorDesign& design,
                                  const DesignSensor& sensor, const TrajectoryFrame& frame,
                                  const std::filesystem::path& work_dir,
                                  const AgreementOptions& options);

}  // namespace omni3d::sim
