#include "stereo_scene.h"

#include <Eigen/Geometry>

namespace omni3d::stages {

CatadioptricSensor read_sensor(const ConfigNode& node) {
  const ConfigNode m = node.at("mirror");
  HyperbolicMirror mirror{m.at("a").as_double(1e-4, 1.0), m.at("b").as_double(1e-4, 1.0),
                          m.at("rim_radius").as_double(1e-4, 1.0)};
  const ConfigNode c = node.at("camera");
  PinholeCamera camera;
  camera.fx = camera.fy = c.at("focal_px").as_double(1.0, 1e6);
  camera.width = c.at("width").as_int(16, 100000);
  camera.height = c.at("height").as_int(16, 100000);
  const std::vector<double> pp = c.at("principal_point").as_doubles(2);
  camera.cx = pp[0];
  camera.cy = pp[1];
  if (const std::string why = mirror.invalid_reason(); !why.empty()) throw m.error(why);
  if (const std::string why = camera.invalid_reason(); !why.empty()) throw c.error(why);
  return CatadioptricSensor(mirror, camera, CatadioptricSensor::nominal_placement(mirror));
}

double read_noise_px(const ConfigNode& params) {
  const auto node = params.find("noise_px");
  return node ? node->as_double(0.0, 100.0) : 0.0;
}

std::vector<PlacedBoard> read_boards(const ConfigNode& list) {
  std::vector<PlacedBoard> boards;
  for (const ConfigNode& node : list.items()) {
    PlacedBoard b;
    b.name = node.get_or<std::string>("name", "board" + std::to_string(boards.size() + 1));
    b.spec = BoardSpec{node.at("cols").as_int(2, 100), node.at("rows").as_int(2, 100),
                       node.at("square").as_double(1e-3, 10.0)};
    const std::vector<double> c = node.at("centre").as_doubles(3);
    const Eigen::Vector3d centre(c[0], c[1], c[2]);
    Eigen::Vector3d facing = Eigen::Vector3d::Zero();
    if (const auto f = node.find("facing")) {
      const std::vector<double> v = f->as_doubles(3);
      facing = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    const Eigen::Vector3d z = (facing - centre).normalized();
    if (!(std::abs(z.z()) < 0.99)) throw node.error("the board must not face straight up or down");
    const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z).normalized();
    Eigen::Matrix3d r;
    r << x, z.cross(x), z;
    const Eigen::Vector3d half((b.spec.cols - 1) * b.spec.square_m / 2,
                               (b.spec.rows - 1) * b.spec.square_m / 2, 0.0);
    b.rig_from_board = Rigid3d(r, centre - r * half);
    boards.push_back(b);
  }
  return boards;
}

Rigid3d rig_from_sensor_at(double height) {
  return Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())),
                 Eigen::Vector3d(0, 0, height));
}

std::optional<Eigen::Vector2d> observe_point(const CatadioptricSensor& sensor,
                                             const Eigen::Vector3d& point_in_sensor,
                                             double noise_px, std::mt19937_64& rng) {
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  if (!sensor.project_exact(point_in_sensor, &px)) return std::nullopt;
  if (noise_px > 0) {
    std::normal_distribution<double> noise(0.0, noise_px);
    const double dy = noise(rng);  // sequenced: a call's arguments have no order of evaluation
    const double dx = noise(rng);
    px += Eigen::Vector2d(dx, dy);
  }
  const PinholeCamera& cam = sensor.camera();
  if (px.x() < 0 || px.y() < 0 || px.x() > cam.width - 1 || px.y() > cam.height - 1) {
    return std::nullopt;
  }
  return px;
}

std::optional<std::vector<Eigen::Vector2d>> observe_board(const CatadioptricSensor& sensor,
                                                          const Rigid3d& sensor_from_rig,
                                                          const PlacedBoard& board, double noise_px,
                                                          std::mt19937_64& rng) {
  std::vector<Eigen::Vector2d> corners;
  for (const Eigen::Vector3d& p : board.spec.points()) {
    const auto px =
        observe_point(sensor, sensor_from_rig * (board.rig_from_board * p), noise_px, rng);
    if (!px) return std::nullopt;
    corners.push_back(*px);
  }
  return corners;
}

}  // namespace omni3d::stages
