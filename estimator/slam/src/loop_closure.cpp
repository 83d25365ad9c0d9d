// StereoSlam's loop closure (stereo_slam.h): descriptor voting, geometric check, pose graph,
// landmark merge, global BA.

#include <algorithm>
#include <numeric>

#include "omni3d/slam/pose_graph.h"
#include "omni3d/slam/stereo_slam.h"

namespace omni3d {
namespace {

// Indices of the n strongest keypoints (by response, ties by index).
std::vector<int> strongest(const SensorFeatures& f, int n) {
  std::vector<int> idx(f.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](int a, int b) { return f.keypoints[a].response > f.keypoints[b].response; });
  if (static_cast<int>(idx.size()) > n) idx.resize(n);
  return idx;
}

}  // namespace

int StereoSlam::vote_keyframe(const SensorFeatures& cur, int last_candidate, int* votes,
                              bool within_each) const {
  *votes = 0;
  if (last_candidate < 0) return -1;
  cv::Mat query;
  for (int i : strongest(cur, options_.loop_query_features))
    query.push_back(cur.descriptors.row(i));
  std::vector<int> count(last_candidate + 1, 0);
  cv::Mat train;
  std::vector<int> owner;
  // Each query descriptor votes for the keyframe of its nearest one when that passes the ratio
  // test: against the whole map, or within each keyframe.
  const auto vote = [&] {
    if (train.rows < 2 || query.empty()) return;
    for (const int j :
         ratio_test_nearest(query, train, options_.norm_type, options_.temporal_ratio)) {
      if (j >= 0) ++count[owner[j]];
    }
    train = cv::Mat();
    owner.clear();
  };
  for (int j = 0; j <= last_candidate; ++j) {
    const SensorFeatures& f = data_[j].features.low;
    for (int i : strongest(f, options_.loop_features_per_keyframe)) {
      train.push_back(f.descriptors.row(i));
      owner.push_back(j);
    }
    if (within_each) vote();
  }
  vote();
  const auto best = std::max_element(count.begin(), count.end());
  *votes = *best;
  return *best >= options_.loop_min_votes ? static_cast<int>(best - count.begin()) : -1;
}

int StereoSlam::vote_loop_candidate(int k, int* votes) const {
  return vote_keyframe(data_[k].features.low, k - options_.loop_min_separation, votes, false);
}

void StereoSlam::correct_with_pose_graph(int j, int k, const Rigid3d& world_from_k) {
  const int n = static_cast<int>(map_.keyframes.size());
  std::vector<Rigid3d> before(n), poses(n);
  for (int i = 0; i < n; ++i) before[i] = poses[i] = world_from_keyframe(i);
  std::vector<PoseGraphEdge> edges;
  for (int i = 0; i + 1 < n; ++i) {
    edges.push_back({i, i + 1, before[i].inverse() * before[i + 1], 1.0});
  }
  edges.push_back({j, k, before[j].inverse() * world_from_k, 1.0});
  optimise_pose_graph(edges, &poses);
  std::vector<int> first_keyframe(map_.landmarks.size(), -1);
  for (std::size_t l = 0; l < map_.landmarks.size(); ++l) {
    if (!map_.landmarks[l].observations.empty()) {
      first_keyframe[l] = map_.landmarks[l].observations.front().keyframe;
    }
  }
  for (std::size_t l = 0; l < map_.landmarks.size(); ++l) {
    const int f = first_keyframe[l];
    if (f < 0) continue;
    Landmark& lm = map_.landmarks[l];
    lm.point_in_world = poses[f] * (before[f].inverse() * lm.point_in_world);
  }
  for (int i = 0; i < n; ++i) map_.keyframes[i].set_world_from_low(poses[i]);
}

void StereoSlam::merge_landmarks(int k, const std::vector<Association>& associations) {
  KeyframeData& data = data_[k];
  for (const Association& a : associations) {
    const int duplicate = data.landmark_of_low[a.low_feature];
    if (duplicate < 0 || duplicate == a.landmark) continue;
    Landmark& from = map_.landmarks[duplicate];
    Landmark& into = map_.landmarks[a.landmark];
    for (const Observation& o : from.observations) {
      into.observations.push_back(o);
      KeyframeData& owner = data_[o.keyframe];
      std::vector<int>& of =
          o.sensor == Sensor::kLow ? owner.landmark_of_low : owner.landmark_of_high;
      std::replace(of.begin(), of.end(), duplicate, a.landmark);
    }
    from.observations.clear();
  }
}

bool StereoSlam::close_loop(int k, std::string* message) {
  int votes = 0;
  const int j = vote_loop_candidate(k, &votes);
  if (j < 0) return false;
  const Located loop = locate(j, data_[k].features, data_[k].stereo);
  if (!loop.success || static_cast<int>(loop.associations.size()) < options_.loop_min_inliers) {
    return false;
  }
  LoopClosure closure;
  closure.before = trajectory();
  correct_with_pose_graph(j, k, loop.world_from_low);
  closure.after_pose_graph = trajectory();
  merge_landmarks(k, loop.associations);
  closure.frame = map_.keyframes[k].frame;
  closure.matched_frame = map_.keyframes[j].frame;
  closure.inliers = static_cast<int>(loop.associations.size());
  closure.votes = votes;
  closure.global = finish();
  closure.after = trajectory();
  loops_.push_back(closure);
  *message = "loop closed with the keyframe of frame " + std::to_string(closure.matched_frame) +
             " (" + std::to_string(votes) + " votes, " + std::to_string(closure.inliers) +
             " inliers), pose graph and global BA";
  return true;
}

}  // namespace omni3d
