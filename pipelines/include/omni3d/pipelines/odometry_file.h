#pragma once
// The odometry file of `omni3d slam` (SEQ/odometry.tum or --odometry) and of the scenario's slam
// stage, read into the estimator's data type (omni3d/slam/odometry.h: the estimator reads no file).
//
//   std::optional<Odometry> prior = pipelines::read_odometry(sequence.odometry_file);
#include <filesystem>

#include "omni3d/slam/odometry.h"

namespace omni3d::pipelines {

// An odometry file: TUM (world_from_body), opened by comment lines `# KEY: VALUE` that state its
// noise (OdometryNoise's fields: distance_sigma_per_m, heading_sigma_per_m,
// heading_sigma_per_rad, out_of_plane_sigma_per_m, floor_m, floor_rad) and `# body_from_low: tx
// ty tz qx qy qz qw` (sim's odometry_header writes them); what it does not state is taken from
// `defaults` (identity body_from_low). Other comments are ignored. InputError naming the file,
// line and key for a malformed or out-of-range value.
Odometry read_odometry(const std::filesystem::path& file, const OdometryNoise& defaults = {});

}  // namespace omni3d::pipelines
