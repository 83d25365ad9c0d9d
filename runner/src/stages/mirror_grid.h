#pragma once
// The mirror's grid of test points and their exact pixels, shared by the stages that measure a
// model against the real reflection over the whole mirror (mirror_fidelity.cpp,
// physical_calibration.cpp), and their `mirror` and `camera` parameters:
//
//   params:
//     mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03}     # metres
//     camera: {width: 1024, height: 1024, rim_fill: 0.95}   # or focal_px instead of rim_fill
#include <Eigen/Core>
#include <string>
#include <vector>

#include "omni3d/io/config.h"
#include "omni3d/model/hyperbolic_mirror.h"

namespace omni3d::stages {

struct Correspondences {
  std::vector<Eigen::Vector3d> points;  // sensor frame
  std::vector<Eigen::Vector2d> pixels;  // exact map
};

// Points at each distance along bearings from F through a polar grid on the mirror: `radial`
// rings from inner_fraction of the rim to the rim, `azimuthal` bearings on each.
std::vector<Eigen::Vector3d> mirror_grid_points(const HyperbolicMirror& mirror, int radial,
                                                int azimuthal, double inner_fraction,
                                                const std::vector<double>& distances);
// The exact pixels (CatadioptricSensor::project_exact) of the points seen through the mirror and
// inside the image.
Correspondences exact_map(const CatadioptricSensor& sensor,
                          const std::vector<Eigen::Vector3d>& points);

HyperbolicMirror read_mirror(const ConfigNode& node);
// mirror_grid_points from the `grid: {radial, azimuthal, inner_radius_fraction}` and
// `distances_m` keys of params.
std::vector<Eigen::Vector3d> read_grid_points(const ConfigNode& params,
                                              const HyperbolicMirror& mirror);
// The camera looking into the mirror, principal point at the image centre.
PinholeCamera read_camera(const ConfigNode& node, const HyperbolicMirror& mirror);

// "%g" of a number, for labels.
std::string label_number(double value);
// The list `key` of params, each value in [min, max] (else the item's file:line error).
std::vector<double> read_list(const ConfigNode& params, const char* key, double min, double max);

}  // namespace omni3d::stages
