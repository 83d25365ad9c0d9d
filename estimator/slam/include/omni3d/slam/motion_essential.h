#pragma once
// The paper's initialisation of the motion between k-1 and k (section 4.1): the essential matrix
// from the low sensor's lifted bearings at k-1 and k (RANSAC with eq 16's angular error, the
// eight-point algorithm on the sphere, eq 15), its four decompositions and Fig 9's choice
// (omni3d_geometry), then the scale from points triangulated by the stereo rig at both times,
// eq 18: t = X_k - R X_{k-1}, the norm of t along E's unit translation (median over the points).
//
//   EssentialMotion m = estimate_motion_essential(bearings_prev, bearings_cur,
//                                                 stereo_prev, stereo_cur, {});
//   if (m.success) current_from_previous = m.current_from_previous;
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omni3d/geometry/essential.h"
#include "omni3d/model/rigid3.h"

namespace omni3d {

struct EssentialMotionOptions {
  RelativePoseOptions relative{.max_error_rad = 2e-3, .max_iterations = 2000};
  int min_scale_points = 3;  // stereo points seen at both times needed for eq 18
};

struct EssentialMotion {
  bool success = false;
  std::string why_not;            // when !success
  Rigid3d current_from_previous;  // metric
  RelativePoseReport relative;    // E, RANSAC, Fig 9 choice (unit translation)
  double scale_m = 0;             // |t| from eq 18
  int scale_points = 0;
};

// previous[i] <-> current[i]: the same point's low bearings at k-1 and k. points_previous[j] <->
// points_current[j]: stereo-triangulated points (low frames of k-1 and k) of the same landmark.
EssentialMotion estimate_motion_essential(const std::vector<Eigen::Vector3d>& previous,
                                          const std::vector<Eigen::Vector3d>& current,
                                          const std::vector<Eigen::Vector3d>& points_previous,
                                          const std::vector<Eigen::Vector3d>& points_current,
                                          const EssentialMotionOptions& options);

}  // namespace omni3d
