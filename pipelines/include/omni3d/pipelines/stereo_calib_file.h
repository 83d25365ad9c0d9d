#pragma once
// The stereo calibration file (STEREO_CALIB.yaml; a sequence's and a SLAM map's
// stereo_calib.yaml): a StereoRig, i.e. both sensors' calibrations and their relative pose, as
// named fields (docs/ARCHITECTURE.md "Names" and "File formats"). Kalibr's counterpart is its
// camera-chain file (camchain.yaml). Omni3d's older name for it was RIG.yaml; the content is the
// same.
//
//   low:                       # camera_files' named fields (files.h), as in CALIB.yaml
//     xi: ..  gamma_u: ..  gamma_v: ..  u0: ..  v0: ..  skew: ..  k: [k1, k2, k3, k4, k5]
//   high: {...}
//   high_from_low:
//     rotation: {w: .., x: .., y: .., z: ..}      # unit quaternion
//     rotation_matrix: [[..], [..], [..]]          # the same rotation, row by row
//     translation_m: [x, y, z]
//   baseline_m: 0.1
//   quality: {rms_px: .., rms_px_low: .., rms_px_high: .., corners: .., ...}   # optional
//   std_dev: {translation_m: [..], rotation_rad: [..], baseline_m: .., low: {..}, high: {..}}
//
// Reading checks every key (unknown keys are errors naming file, line and key), that the
// quaternion is unit, that the matrix agrees with it, and that baseline_m = |translation_m|.
#include <filesystem>

#include "omni3d/io/config.h"
#include "omni3d/model/stereo_rig.h"
#include "omni3d/stereo/stereo_calibration.h"

namespace omni3d::pipelines {

// Writes atomically; `report` (optional) adds the quality and std_dev sections.
void write_stereo_calib(const std::filesystem::path& file, const StereoRig& rig,
                        const StereoCalibrationReport* report = nullptr);

// Throws InputError naming the file, line and key for anything wrong.
StereoRig read_stereo_calib(const std::filesystem::path& file);

}  // namespace omni3d::pipelines
