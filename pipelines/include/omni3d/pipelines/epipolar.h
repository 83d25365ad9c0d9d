#pragma once
// `omni3d epipolar` (paper Fig 14): the epipolar curves of chosen pixels drawn on both images of
// a pair. A pixel of the low image gets a red cross there and a green curve on the high image
// (the curves of geometry/epipolar_curve.h), and the other way round for a pixel of the high one.
//
//   EpipolarCommandOptions o;    // the stereo calibration, the images, the pixels, the folder
//   run_epipolar_command(o);     // out/epipolar_low.png, out/epipolar_high.png
#include <Eigen/Core>
#include <string>
#include <vector>

namespace omni3d::pipelines {

// After the flags (apps/cmd_epipolar.cpp checked the output folder, which holds no input, and
// parsed the pixels).
struct EpipolarCommandOptions {
  std::string stereo_calib, low, high;  // STEREO_CALIB.yaml and the pair's images
  std::vector<Eigen::Vector2d> pixels_low, pixels_high;
  int thickness = 1;  // pixels
  std::string out;    // the folder, written whole (StagingDir) or not at all
};

// The rig and both images read (8-bit RGB copies: 16-bit and float scaled, grey replicated),
// every pixel checked to lie on its image (FlagError naming --pixels or --pixels-high, the image
// and its size), the crosses and curves drawn, both PNGs written (8 bits).
void run_epipolar_command(const EpipolarCommandOptions& options);

}  // namespace omni3d::pipelines
