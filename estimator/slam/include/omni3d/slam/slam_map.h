#pragma once
// The SLAM map: keyframes (the pose of the low sensor) and landmarks with their observations in
// either sensor of a keyframe.
//
//   SlamMap map;
//   map.keyframes.push_back({.frame = 0, .t = 0.0, .low_from_world = {q, t}});
//   map.landmarks.push_back({point_in_world, {{0, Sensor::kLow, px_low}, {0, Sensor::kHigh,
//   px_high}}});
#include <vector>

#include <Eigen/Core>

#include "omni3d/costs/reprojection_cost.h"
#include "omni3d/model/rigid3.h"

namespace omni3d {

enum class Sensor { kLow = 0, kHigh = 1 };

struct Observation {
  int keyframe = -1;
  Sensor sensor = Sensor::kLow;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

struct Landmark {
  Eigen::Vector3d point_in_world = Eigen::Vector3d::Zero();
  std::vector<Observation> observations;
};

struct Keyframe {
  int frame = -1;   // index of the sequence frame
  double t = 0;     // seconds
  int segment = 0;  // a new segment starts when tracking was lost and re-initialised
  PoseBlock low_from_world{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()};

  Rigid3d world_from_low() const {
    return Rigid3d(low_from_world.rotation, low_from_world.translation).inverse();
  }
  void set_world_from_low(const Rigid3d& world_from_low) {
    const Rigid3d inv = world_from_low.inverse();
    low_from_world = {inv.rotation, inv.translation};
  }
};

struct SlamMap {
  std::vector<Keyframe> keyframes;
  std::vector<Landmark> landmarks;
};

}  // namespace omni3d
