#pragma once
// Camera files. Our own form names every field (CALIB.yaml embeds it, see the calibrate command):
//
//   xi: 0.9661
//   gamma_u: 274.2          # pixels
//   gamma_v: -274.2         # pixels; < 0 for a catadioptric sensor (see unified_camera.h)
//   u0: 511.5
//   v0: 511.5
//   skew: 0                 # the paper's alpha (eq 4): pixel skew is gamma_u * skew
//   k: [0, 0, 0, 0, 0]      # k1..k5 in eq 3's order: k1, k2, k5 radial; k3, k4 tangential
//
// The peers' files:
//   OpenCV omnidir (cv::FileStorage YAML): K (3x3), D (1x4), xi, image_width, image_height.
//   Kalibr camchain: cam0: {camera_model: omni, intrinsics: [xi, fu, fv, pu, pv],
//                           distortion_model: radtan, distortion_coeffs: [k1, k2, r1, r2],
//                           resolution: [w, h]}
//
// Readers throw InputError naming the file, line (where the format has lines) and key; writers
// write atomically and throw std::invalid_argument for what the format cannot hold.
#include <filesystem>
#include <string>

#include "omni3d/io/config.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d {

struct CameraFile {
  UnifiedCamera<double> camera;
  int width = 0;  // pixels; 0 when the file does not say
  int height = 0;
};

// Our named fields, read from a mapping inside any YAML (every key is read; the caller calls
// check_all_used() on the enclosing document). The parameters must be valid.
UnifiedCamera<double> read_unified_camera(const ConfigNode& node);
// The unified model of a calibration file (CALIB.yaml): our named fields at the top level or
// under `camera:`; the file's other keys belong to its writer and are not checked.
UnifiedCamera<double> read_calibration_file(const std::filesystem::path& file);
// Refuses, with an InputError naming the calibration file, line and key, a calibration file
// whose image_width or image_height (CALIB.yaml's; a file without them passes) is not the size
// of `image`, an image it is used with, or is beyond limits::kMaxImageSide.
void check_calibration_image_size(const std::filesystem::path& calib_file,
                                  const std::filesystem::path& image);
// The same fields as YAML text, each line indented by `indent` spaces; numbers round-trip exactly.
std::string unified_camera_yaml(const UnifiedCamera<double>& camera, int indent = 0);

CameraFile read_omnidir_file(const std::filesystem::path& file);
void write_omnidir_file(const std::filesystem::path& file, const CameraFile& camera);

CameraFile read_kalibr_file(const std::filesystem::path& file);
void write_kalibr_file(const std::filesystem::path& file, const CameraFile& camera);

}  // namespace omni3d
