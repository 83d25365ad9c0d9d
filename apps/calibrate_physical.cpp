#include "calibrate_physical.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "flag_checks.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/pipelines/calib_files.h"

namespace omni3d::apps {
namespace {

namespace fs = std::filesystem;

// The border circle: --rim-circle, else found in the first image used (when it is a file).
std::optional<RimObservation> rim_observation(const PhysicalFlags& flags,
                                              const CalibrationReport& unified) {
  if (!flags.rim_circle.empty()) {
    return RimObservation{Eigen::Vector2d(flags.rim_circle[0], flags.rim_circle[1]),
                          flags.rim_circle[2], flags.rim_sigma_px};
  }
  const std::string& first = unified.views.front().name;
  std::string why = "no image file (corners given)";
  if (fs::is_regular_file(first)) {
    if (const auto circle = find_mirror_circle(to_gray_float(read_image(first)), &why)) {
      return RimObservation{circle->centre, circle->radius_px, flags.rim_sigma_px};
    }
  }
  std::cerr << "note: no rim circle (" << why
            << "): the physical fit rests on the corners alone (give --rim-circle U,V,R)\n";
  return std::nullopt;
}

}  // namespace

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
  physical_options(flags, 1);  // unknown --physical-fix names
}

PhysicalCalibrationOptions physical_options(const PhysicalFlags& flags, int threads) {
  PhysicalCalibrationOptions options;
  options.mirror = HyperbolicMirror{flags.mirror[0], flags.mirror[1], flags.mirror[2]};
  options.threads = threads;
  for (const std::string& name : flags.fix) {
    const auto& names = physical::names();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw FlagError("--physical-fix", "unknown parameter '" + name +
                                            "' (known: a b fx fy cx cy k1 k2 skew offset_x "
                                            "offset_y offset_z tilt_x tilt_y tilt_z)");
    }
    options.fix(name);
  }
  return options;
}

void run_physical_calibration(const PhysicalFlags& flags, const CalibrationReport& unified,
                              const pipelines::CornersFile& corners, const BoardSpec& board,
                              const std::string& out, int threads, bool verbose) {
  PhysicalCalibrationOptions options = physical_options(flags, threads);
  options.rim = rim_observation(flags, unified);
  const PhysicalCalibrationReport report =
      calibrate_physical(unified, corners.views, board, options);
  write_file_atomic(
      out, pipelines::physical_calibration_yaml(report, corners.image_width, corners.image_height));
  std::cout << (verbose ? report.full() : report.brief() + "\n");
  if (!report.covariance_ok) std::cerr << "warning: " << report.covariance_message << "\n";
  if (report.scale_held) {
    std::cerr << "note: a held at its nominal value: without the rim circle the corners do not "
                 "tell the mirror's scale, so only its shape (b / a) was fitted\n";
  }
  std::cout << "wrote " << out << "\n";
}

}  // namespace omni3d::apps
