#include "omni3d/features/temporal_matching.h"

#include "omni3d/features/stereo_matching.h"

namespace omni3d {

std::vector<FeatureMatch> match_temporal(const SensorFeatures& previous,
                                         const SensorFeatures& current, int norm_type,
                                         double ratio) {
  std::vector<FeatureMatch> out;
  for (const auto& [p, c] :
       mutual_ratio_matches(previous.descriptors, current.descriptors, norm_type, ratio)) {
    out.push_back({p, c});
  }
  return out;
}

std::vector<FeatureMatch> match_temporal(const SensorFeatures& previous,
                                         const std::vector<int>& previous_subset,
                                         const SensorFeatures& current, int norm_type,
                                         double ratio) {
  std::vector<FeatureMatch> out;
  for (const auto& [p, c] : mutual_ratio_matches_of(previous.descriptors, previous_subset,
                                                    current.descriptors, norm_type, ratio)) {
    out.push_back({p, c});
  }
  return out;
}

}  // namespace omni3d
