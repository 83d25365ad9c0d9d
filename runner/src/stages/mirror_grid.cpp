#include "mirror_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace omni3d::stages {

std::vector<Eigen::Vector3d> mirror_grid_points(const HyperbolicMirror& mirror, int radial,
                                                int azimuthal, double inner_fraction,
                                                const std::vector<double>& distances) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < radial; ++i) {
    // Ring radii at the centres of equal bands from inner_fraction to the rim (the rim itself
    // is the edge of the mirror, where a point may or may not be seen).
    const double r =
        mirror.rim_radius * (inner_fraction + (1.0 - inner_fraction) * (i + 0.5) / radial);
    for (int j = 0; j < azimuthal; ++j) {
      const double phi = 2.0 * M_PI * j / azimuthal;
      const Eigen::Vector3d on_mirror(r * std::cos(phi), r * std::sin(phi), mirror.surface_z(r));
      for (double distance : distances) points.push_back(distance * on_mirror.normalized());
    }
  }
  return points;
}

Correspondences exact_map(const CatadioptricSensor& sensor,
                          const std::vector<Eigen::Vector3d>& points) {
  Correspondences out;
  for (const Eigen::Vector3d& point : points) {
    Eigen::Vector2d px;
    if (!sensor.project_exact(point, &px)) continue;  // not seen through the mirror any more
    const PinholeCamera& camera = sensor.camera();
    if (px.x() < -0.5 || px.y() < -0.5 || px.x() >= camera.width - 0.5 ||
        px.y() >= camera.height - 0.5) {
      continue;  // seen through the mirror, but off the image
    }
    out.points.push_back(point);
    out.pixels.push_back(px);
  }
  return out;
}

HyperbolicMirror read_mirror(const ConfigNode& node) {
  HyperbolicMirror mirror{node.at("a").as_double(1e-4, 10.0), node.at("b").as_double(1e-4, 10.0),
                          node.at("rim_radius").as_double(1e-4, 10.0)};
  return mirror;
}

PinholeCamera read_camera(const ConfigNode& node, const HyperbolicMirror& mirror) {
  PinholeCamera camera;
  camera.width = node.at("width").as_int(16, 20000);
  camera.height = node.at("height").as_int(16, 20000);
  camera.cx = 0.5 * (camera.width - 1);
  camera.cy = 0.5 * (camera.height - 1);
  if (auto focal = node.find("focal_px")) {
    if (node.has("rim_fill")) throw focal->error("give focal_px or rim_fill, not both");
    camera.fx = camera.fy = focal->as_double(1.0, 1e6);
  } else {
    // The rim's image fills rim_fill of the smaller half-size (paper Fig 3's green circle).
    const double fill = node.get_or<double>("rim_fill", 0.95);
    if (!(fill > 0.0 && fill <= 1.0)) throw node.at("rim_fill").error("must be in (0, 1]");
    const double depth = mirror.d() - mirror.surface_z(mirror.rim_radius);
    camera.fx = camera.fy =
        fill * 0.5 * std::min(camera.width, camera.height) * depth / mirror.rim_radius;
  }
  return camera;
}

std::string label_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

std::vector<double> read_list(const ConfigNode& params, const char* key, double min, double max) {
  const ConfigNode node = params.at(key);
  std::vector<double> values = node.as_doubles();
  for (size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] >= min && values[i] <= max)) {
      throw node.items()[i].error("must be in [" + label_number(min) + ", " + label_number(max) +
                                  "]");
    }
  }
  return values;
}

std::vector<Eigen::Vector3d> read_grid_points(const ConfigNode& params,
                                              const HyperbolicMirror& mirror) {
  const ConfigNode grid = params.at("grid");
  const double inner = grid.get_or<double>("inner_radius_fraction", 0.1);
  if (!(inner > 0.0 && inner < 1.0)) {
    throw grid.at("inner_radius_fraction").error("must be in (0, 1)");
  }
  const std::vector<double> distances = read_list(params, "distances_m", 0.05, 1e4);
  if (distances.empty()) throw params.at("distances_m").error("needs at least one distance");
  return mirror_grid_points(mirror, grid.at("radial").as_int(2, 2000),
                            grid.at("azimuthal").as_int(3, 4000), inner, distances);
}

}  // namespace omni3d::stages
