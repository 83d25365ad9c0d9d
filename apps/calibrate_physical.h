#pragma once
// The flags of `omni3d calibrate --model physical`: after the unified calibration, the physical
// (non-central) model of the mirror and camera, which pipelines/calibrate_physical.h fits and
// writes to --out with both fits and the information criterion's verdict in words.
//
//   omni3d calibrate --images DIR --board 9x6 --square 0.04 --out PHYSICAL.yaml
//       --model physical --mirror 0.0281,0.0234,0.03 [--rim-circle U,V,R] [--rim-sigma PX]
//       [--physical-fix a,b]
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "omni3d/pipelines/calibrate_physical.h"

namespace omni3d::apps {

struct PhysicalFlags {
  std::string model = "unified";
  std::vector<double> mirror;      // a, b, rim radius (metres)
  std::vector<double> rim_circle;  // u, v, radius (pixels); empty: found in the first image
  double rim_sigma_px = 0.2;
  std::vector<std::string> fix;

  bool physical() const { return model == "physical"; }
};

void add_physical_flags(CLI::App* cmd, PhysicalFlags* flags);
// The flags' combinations (FlagError), checked before any work; unified_outputs: --report,
// --opencv-out or --kalibr-out given.
void check_physical_flags(const PhysicalFlags& flags, bool no_mirror, bool unified_outputs);
// The options of the physical fit, with --rim-circle's observation when given (FlagError for an
// unknown --physical-fix name).
pipelines::PhysicalCalibrateOptions physical_options(const PhysicalFlags& flags);

}  // namespace omni3d::apps
