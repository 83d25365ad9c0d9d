#pragma once
// The best unified model (all 11 parameters, with distortion) fitted by Ceres to an exact
// reflection map (mirror_grid.h): what the central model cannot absorb of a camera off F'
// (mirror_fidelity.cpp, design_tolerances.cpp).
//
//   const UnifiedFit fit = fit_unified(sensor_at_F.unified_camera(), exact_map(sensor, points));
//   fit.residuals.rms_px   // the unified model's floor for that placement
#include "mirror_grid.h"
#include "omni3d/model/rigid3.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d::stages {

struct Residuals {
  double rms_px = 0.0;
  double max_px = 0.0;
};

struct UnifiedFit {
  UnifiedCamera<double> camera;
  Residuals residuals;
  int iterations = 0;
  bool converged = false;
};

// rms and max pixel distance of the model's projections from the map (a point it cannot
// project counts as infinitely far).
Residuals residuals_of(const UnifiedCamera<double>& camera, const Correspondences& data);
UnifiedFit fit_unified(const UnifiedCamera<double>& start, const Correspondences& data);
// The same with the model's frame free as well (a rigid motion of the sensor frame, as a
// calibration's board poses allow): the floor a calibration can reach, below mirror_fidelity's
// for a camera moved across the axis (the viewpoint moves with it).
UnifiedFit fit_unified_free_frame(const UnifiedCamera<double>& start, const Correspondences& data,
                                  Rigid3d* model_from_sensor);

}  // namespace omni3d::stages
