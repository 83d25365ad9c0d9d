// StereoSlam's relocalisation in the whole map (place recognition by the loop closure's vote,
// then the absolute pose) and its localisation in a fixed map (stereo_slam.h).
#include <stdexcept>

#include "omni3d/slam/stereo_slam.h"

namespace omni3d {

std::string FixedSlamMap::invalid_reason() const {
  const int keyframe_count = static_cast<int>(map.keyframes.size());
  const int landmark_count = static_cast<int>(map.landmarks.size());
  if (keyframe_count == 0) return "the map has no keyframe";
  if (static_cast<int>(keyframes.size()) != keyframe_count) {
    return "features of " + std::to_string(keyframes.size()) + " keyframes for " +
           std::to_string(keyframe_count);
  }
  for (int k = 0; k < keyframe_count; ++k) {
    const SlamKeyframeFeatures& f = keyframes[k];
    const std::string at = "keyframe " + std::to_string(k) + ": ";
    for (const auto& [sensor, landmarks] : {std::pair{&f.features.low, &f.landmark_of_low},
                                            {&f.features.high, &f.landmark_of_high}}) {
      const int n = sensor->size();
      if (static_cast<int>(landmarks->size()) != n ||
          static_cast<int>(sensor->bearings.size()) != n || sensor->descriptors.rows != n) {
        return at + "keypoints, bearings, descriptors and landmarks differ in number";
      }
      for (int l : *landmarks) {
        if (l < -1 || l >= landmark_count) return at + "landmark index out of range";
      }
    }
  }
  for (const Landmark& l : map.landmarks) {
    for (const Observation& o : l.observations) {
      if (o.keyframe < 0 || o.keyframe >= keyframe_count) {
        return "an observation of a keyframe out of range";
      }
    }
  }
  return "";
}

StereoSlam::StereoSlam(const StereoRig& rig, const SlamOptions& options, FixedSlamMap fixed)
    : StereoSlam(rig, options) {
  if (const std::string why = fixed.invalid_reason(); !why.empty()) {
    throw std::invalid_argument("FixedSlamMap: " + why);
  }
  localise_ = true;
  options_.initialisation = MotionInitialisation::kAbsolutePose;
  map_ = std::move(fixed.map);
  for (SlamKeyframeFeatures& f : fixed.keyframes) {
    KeyframeData data;
    data.stereo_of_low.assign(f.features.low.size(), -1);
    data.landmark_of_low = std::move(f.landmark_of_low);
    data.landmark_of_high = std::move(f.landmark_of_high);
    index_landmarks(&data);
    data.features = std::move(f.features);
    data_.push_back(std::move(data));
  }
}

std::vector<SlamKeyframeFeatures> StereoSlam::keyframe_features() const {
  std::vector<SlamKeyframeFeatures> out;
  for (const KeyframeData& data : data_) {
    out.push_back({data.features, data.landmark_of_low, data.landmark_of_high});
  }
  return out;
}

int StereoSlam::relocalise_in_map(const FrameFeatures& cur, const StereoMatches& stereo,
                                  int older_than, Located* located, std::string* why) const {
  int votes = 0;
  const int candidate = vote_keyframe(cur.low, older_than - 1, &votes, true);
  if (candidate < 0) {
    *why = "place recognition: no keyframe with " + std::to_string(options_.loop_min_votes) +
           " votes (best " + std::to_string(votes) + ")";
    return -1;
  }
  *located = locate(candidate, cur, stereo);
  *why = "place recognition: keyframe of frame " + std::to_string(map_.keyframes[candidate].frame) +
         ", " + std::to_string(votes) + " votes" +
         (located->success ? "" : ": " + located->why_not);
  return located->success ? candidate : -1;
}

}  // namespace omni3d

namespace omni3d {

bool StereoSlam::rejoin_segment(int k, std::string* message) {
  int first = k;
  while (first > 0 && map_.keyframes[first - 1].segment == segment_) --first;
  Located located;
  std::string why;
  const int j = relocalise_in_map(data_[k].features, data_[k].stereo, first, &located, &why);
  if (j < 0) return false;
  // The segment's frame -> the map's: from where k is in each.
  const Rigid3d map_from_segment = located.world_from_low * world_from_keyframe(k).inverse();
  std::vector<char> in_segment(map_.keyframes.size(), 0);
  for (int i = first; i <= k; ++i) {
    in_segment[i] = map_.keyframes[i].segment == segment_;
    if (!in_segment[i]) continue;
    map_.keyframes[i].set_world_from_low(map_from_segment * world_from_keyframe(i));
    map_.keyframes[i].segment = map_.keyframes[j].segment;
  }
  for (Landmark& l : map_.landmarks) {
    if (!l.observations.empty() && in_segment[l.observations.front().keyframe]) {
      l.point_in_world = map_from_segment * l.point_in_world;
    }
  }
  merge_landmarks(k, located.associations);
  segment_ = map_.keyframes[j].segment;
  *message = "segment rejoined the map at the keyframe of frame " +
             std::to_string(map_.keyframes[j].frame) + " (" + why + ")";
  return true;
}

}  // namespace omni3d
