#pragma once
// A stereo rig of two physical (non-central) sensors (physical_camera.h): every pixel's ray has
// its own origin on its mirror. high_from_low maps the low sensor's frame (at its mirror's focus
// F) into the high one's, as StereoRig's does (eq 20).
//
//   PhysicalRig rig{low, high, high_from_low};
//   std::optional<MirrorHit> ray = rig.low.lift(px);   // origin and direction in the low frame
#include "omni3d/model/physical_camera.h"
#include "omni3d/model/rigid3.h"

namespace omni3d {

struct PhysicalRig {
  PhysicalCamera<double> low, high;
  Rigid3d high_from_low;
};

}  // namespace omni3d
