#pragma once
// Temporal matches between the same sensor's features at k-1 and k: nearest descriptor with the
// ratio test and a mutual check (no geometric gate: the motion is what is being estimated).
//
//   std::vector<FeatureMatch> m = match_temporal(previous.low, current.low, norm, 0.8);
#include <vector>

#include "omni3d/features/features.h"

namespace omni3d {

struct FeatureMatch {
  int previous = -1, current = -1;  // feature indices
};

std::vector<FeatureMatch> match_temporal(const SensorFeatures& previous,
                                         const SensorFeatures& current, int norm_type,
                                         double ratio);

// The matches of match_temporal(previous, current, ...) whose previous feature is listed in
// `previous_subset` (indices, ascending), the same ones (the ratio test and mutual check still
// see every previous feature) at a fraction of the cost: e.g. a keyframe's features with a
// landmark, all that tracking against it can use.
std::vector<FeatureMatch> match_temporal(const SensorFeatures& previous,
                                         const std::vector<int>& previous_subset,
                                         const SensorFeatures& current, int norm_type,
                                         double ratio);

}  // namespace omni3d
