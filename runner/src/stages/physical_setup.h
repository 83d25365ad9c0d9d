#pragma once
// What the physical-model stages share (physical_calibration.cpp, physical_triangulation.cpp):
// camera placements off F', the mono calibration's setup, board corners projected exactly through
// the real mirror (the renderer's reflection) plus noise, and the unified and physical
// calibrations of them.
//
//   params:
//     mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}
//     camera: {width: 1024, height: 1024, rim_fill: 0.95}
//     board: {cols: 8, rows: 6, square: 0.04}
//     views: 24
//     noise_px: 0.1                 # per axis, on every corner
//     rim_sigma_px: 0.1             # the border circle's noise (and its weight in the fit)
//     known_mirror: true            # a, b held at the mirror's drawing; false: estimated too
//     poses: {distance_m: [0.3, 1.2], zs: [-0.15, 0.45], max_tilt_deg: 35}
//     placements:                   # offset of the camera centre from F' (sensor frame, mm)
//       - {name: across_2mm, offset_mm: [2, 0, 0], tilt_deg: [0, 0]}   # tilt about camera x, y
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "board_views.h"
#include "mirror_grid.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/calib/physical_calibration.h"
#include "omni3d/io/config.h"
#include "omni3d/stereo/stereo_calibration.h"
#include "stereo_scene.h"

namespace omni3d::stages {

struct PhysicalPlacement {
  std::string name;
  Eigen::Vector3d offset_m;
  Eigen::Vector2d tilt_rad;  // about the camera's x and y axes
};

struct PhysicalSetup {
  HyperbolicMirror mirror;
  PinholeCamera camera;
  BoardSpec board;
  int views = 0;
  double noise_px = 0, rim_sigma_px = 0;
  bool known_mirror = true;
  PoseSampling sampling;
};

PhysicalSetup read_physical_setup(const ConfigNode& params);
std::vector<PhysicalPlacement> read_physical_placements(const ConfigNode& list);

CatadioptricSensor placed_sensor(const PhysicalSetup& setup, const PhysicalPlacement& placement);
// The board's corners in each pose through the exact reflection, plus noise; views named
// "view<index>".
std::vector<CalibrationView> observe(const CatadioptricSensor& sensor, const PhysicalSetup& setup,
                                     const std::vector<Rigid3d>& poses, std::mt19937_64& rng);
// The rigid motion (no scale) that best maps the true corners onto the estimated ones.
Rigid3d est_from_true(const std::vector<ViewResult>& estimated, const std::vector<Rigid3d>& truth,
                      const BoardSpec& board);
// The unified calibration (principal point started at the image centre, no view left out).
CalibrationReport calibrate_unified(const PhysicalSetup& setup,
                                    const std::vector<CalibrationView>& views);
// The physical calibration's options: a, b held when known_mirror, the rim's image observed
// with rim_sigma_px of noise.
PhysicalCalibrationOptions physical_options(const PhysicalSetup& setup,
                                            const CatadioptricSensor& truth, std::mt19937_64& rng);

// A sensor's unified and physical calibration from its own board views, drawn from `seed`
// (`stage` names the draw and its errors).
struct MonoCalibrations {
  CalibrationReport unified;
  PhysicalCalibrationReport physical;
};
MonoCalibrations calibrate_mono(const PhysicalSetup& setup, const CatadioptricSensor& truth,
                                std::uint64_t seed, const std::string& stage);

// A board's corners in both images of a rig (exact plus noise); EstimationError (naming `stage`)
// when one sensor does not see every corner.
std::pair<std::vector<Eigen::Vector2d>, std::vector<Eigen::Vector2d>> observe_both(
    const CatadioptricSensor& low, const CatadioptricSensor& high, const Rigid3d& low_from_rig,
    const Rigid3d& high_from_rig, const PlacedBoard& board, double noise_px, std::mt19937_64& rng,
    const std::string& stage);
// The pair boards as stereo views (the rig's relative pose), in the order given.
std::vector<StereoView> observe_pairs(const CatadioptricSensor& low, const CatadioptricSensor& high,
                                      const Rigid3d& low_from_rig, const Rigid3d& high_from_rig,
                                      const std::vector<PlacedBoard>& pairs, double noise_px,
                                      std::mt19937_64& rng, const std::string& stage);

}  // namespace omni3d::stages
