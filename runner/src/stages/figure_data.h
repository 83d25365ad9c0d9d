#pragma once
// The stages' figure data: omni3d/reports/figure_data.h (points_json, figure, relative_to).
#include "omni3d/reports/figure_data.h"

namespace omni3d::stages {

using reports::figure;
using reports::points_json;
using reports::relative_to;

}  // namespace omni3d::stages
