#include "calibrate_physical.h"

#include <algorithm>

#include "flag_checks.h"
#include "omni3d/io/error.h"

namespace omni3d::apps {

void add_physical_flags(CLI::App* cmd, PhysicalFlags* flags) {
  cmd->add_option("--model", flags->model,
                  "unified (the paper's central model) or physical: then the real mirror and "
                  "camera (non-central), refined from the unified calibration, with the "
                  "information criterion's verdict on which model the data support")
      ->check(CLI::IsMember({"unified", "physical"}));
  cmd->add_option("--mirror", flags->mirror,
                  "--model physical: the mirror's nominal a,b and its rim radius, metres")
      ->delimiter(',')
      ->check(FinitePositive);
  cmd->add_option("--rim-circle", flags->rim_circle,
                  "--model physical: the border circle u,v,radius in pixels (default: found in "
                  "the first image)")
      ->delimiter(',')
      ->check(FiniteNumber);
  cmd->add_option("--rim-sigma", flags->rim_sigma_px,
                  "--model physical: standard deviation of the border circle, pixels")
      ->check(FinitePositive);
  cmd->add_option("--physical-fix", flags->fix,
                  "--model physical: hold parameters (a b fx fy cx cy k1 k2 skew offset_x "
                  "offset_y offset_z tilt_x tilt_y tilt_z; skew and tilt_z are held anyway)")
      ->delimiter(',');
}

void check_physical_flags(const PhysicalFlags& flags, bool no_mirror, bool unified_outputs) {
  if (!flags.physical()) {
    if (!flags.mirror.empty() || !flags.rim_circle.empty() || !flags.fix.empty()) {
      throw FlagError("--mirror/--rim-circle/--physical-fix", "only with --model physical");
    }
    return;
  }
  if (no_mirror) throw FlagError("--model", "physical needs a mirror (not with --no-mirror)");
  if (unified_outputs) {
    throw FlagError("--report/--opencv-out/--kalibr-out",
                    "the unified model's outputs: not with --model physical");
  }
  if (flags.mirror.size() != 3) {
    throw FlagError("--mirror",
                    "--model physical needs the mirror's a,b,rim_radius (3 numbers, "
                    "metres), got " +
                        std::to_string(flags.mirror.size()));
  }
  if (!flags.rim_circle.empty() && (flags.rim_circle.size() != 3 || !(flags.rim_circle[2] > 0))) {
    throw FlagError("--rim-circle", "expected u,v,radius with a radius > 0 (pixels)");
  }
  physical_options(flags);  // unknown --physical-fix names
}

pipelines::PhysicalCalibrateOptions physical_options(const PhysicalFlags& flags) {
  pipelines::PhysicalCalibrateOptions physical;
  PhysicalCalibrationOptions& options = physical.fit;
  options.mirror = HyperbolicMirror{flags.mirror[0], flags.mirror[1], flags.mirror[2]};
  if (!flags.rim_circle.empty()) {
    options.rim = RimObservation{Eigen::Vector2d(flags.rim_circle[0], flags.rim_circle[1]),
                                 flags.rim_circle[2], flags.rim_sigma_px};
  }
  physical.rim_sigma_px = flags.rim_sigma_px;
  for (const std::string& name : flags.fix) {
    const auto& names = physical::names();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw FlagError("--physical-fix", "unknown parameter '" + name +
                                            "' (known: a b fx fy cx cy k1 k2 skew offset_x "
                                            "offset_y offset_z tilt_x tilt_y tilt_z)");
    }
    options.fix(name);
  }
  return physical;
}

}  // namespace omni3d::apps
