#pragma once
// Two catadioptric sensors and their relative pose (paper eq 20, vector V5):
// x_in_high = high_from_low * x_in_low.
#include "omni3d/model/rigid3.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d {

struct StereoRig {
  UnifiedCamera<double> low;
  UnifiedCamera<double> high;
  Rigid3d high_from_low;

  double baseline_m() const { return high_from_low.translation.norm(); }
};

}  // namespace omni3d
