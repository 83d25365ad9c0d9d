#pragma once
// Synthetic truth for the SLAM tests: a calibrated stereo rig, landmarks on two walls and a
// floor, each with its own descriptor, and a trajectory of the low sensor; features per frame are
// the exact projections (and exact bearings) of the landmarks each sensor sees.
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "../geometry/synthetic_bearings.h"
#include "omni3d/model/stereo_rig.h"
#include "omni3d/slam/stereo_slam.h"

namespace omni3d::testing {

// 1024 x 1024 sensors close to the paper's (xi 0.96, gamma 1350 px-ish), the high one 10 cm above.
inline StereoRig synthetic_rig() {
  StereoRig rig;
  rig.low = UnifiedCamera<double>::ideal(0.96, 450.0, -450.0, 511.5, 511.5);
  rig.high = UnifiedCamera<double>::ideal(0.96, 455.0, -452.0, 512.0, 510.0);
  // Sensor frames have z down (toward the camera below the mirror); the high sensor is 10 cm up.
  rig.high_from_low = Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX())),
                              Eigen::Vector3d(0.0, 0.0, 0.1));
  return rig;
}

struct SyntheticLandmarks {
  std::vector<Eigen::Vector3d> points_in_world;
  cv::Mat descriptors;  // CV_32F, one row per landmark
};

// Points on walls at y = +-4 and on the floor, along x in [-5, 25]; world = first low frame of a
// sensor whose z axis points down (so "up" is -z).
inline SyntheticLandmarks make_landmarks(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> x(-5, 25), h(-3.0, 0.8), u(0, 1), d(0, 100);
  SyntheticLandmarks lm;
  lm.descriptors.create(n, 128, CV_32F);
  for (int i = 0; i < n; ++i) {
    const double side = u(rng);
    // The second draw first, then x: the order GCC evaluated the constructor's arguments in when
    // the tests were written (a call's arguments have none; clang's gave other points).
    const double second = side < 0.8 ? h(rng) : 8 * u(rng) - 4;
    const double along = x(rng);
    const Eigen::Vector3d p = side < 0.4   ? Eigen::Vector3d(along, 4.0, second)
                              : side < 0.8 ? Eigen::Vector3d(along, -4.0, second)
                                           : Eigen::Vector3d(along, second, 0.8);
    lm.points_in_world.push_back(p);
    for (int j = 0; j < 128; ++j) lm.descriptors.at<float>(i, j) = static_cast<float>(d(rng));
  }
  return lm;
}

// world_from_low along +x, 0.5 m a frame, a slow yaw (about the sensor's z, the vertical).
inline std::vector<Rigid3d> make_path(int frames, double step = 0.5, double yaw_per_frame = 0.01) {
  std::vector<Rigid3d> path;
  for (int k = 0; k < frames; ++k) {
    path.emplace_back(
        Eigen::Quaterniond(Eigen::AngleAxisd(yaw_per_frame * k, Eigen::Vector3d::UnitZ())),
        Eigen::Vector3d(step * k, 0.1 * std::sin(0.3 * k), 0.0));
  }
  return path;
}

inline SensorFeatures observe(const UnifiedCamera<double>& camera, const Rigid3d& sensor_from_world,
                              const SyntheticLandmarks& lm, double max_range = 15.0) {
  SensorFeatures f;
  for (int i = 0; i < static_cast<int>(lm.points_in_world.size()); ++i) {
    const Eigen::Vector3d p = sensor_from_world * lm.points_in_world[i];
    Eigen::Vector2d px;
    if (p.norm() > max_range || !camera.project(p, &px)) continue;
    if (px.x() < 0 || px.y() < 0 || px.x() > 1023 || px.y() > 1023) continue;
    f.keypoints.emplace_back(static_cast<float>(px.x()), static_cast<float>(px.y()), 3.0f);
    // The bearing of the pixel the detector reports (float), as the front end lifts it.
    Eigen::Vector3d bearing;
    camera.lift(Eigen::Vector2d(f.keypoints.back().pt.x, f.keypoints.back().pt.y), &bearing);
    f.bearings.push_back(bearing.normalized());
    f.descriptors.push_back(lm.descriptors.row(i));
  }
  return f;
}

inline FrameFeatures observe_frame(const StereoRig& rig, const Rigid3d& world_from_low,
                                   const SyntheticLandmarks& lm, double max_range = 15.0) {
  const Rigid3d low_from_world = world_from_low.inverse();
  return {observe(rig.low, low_from_world, lm, max_range),
          observe(rig.high, rig.high_from_low * low_from_world, lm, max_range)};
}

}  // namespace omni3d::testing
