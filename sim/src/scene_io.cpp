// YAML loaders of scenes, sensor designs and trajectories. Every value is read through ConfigNode,
// with range checks; check_all_used() at the end turns unknown keys into file:line errors.
#include "omni3d/sim/scene_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include "obj_loader.h"
#include "omni3d/io/enum_names.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/limits.h"

namespace omni3d::sim {
namespace fs = std::filesystem;

namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3d vec3(const ConfigNode& node) {
  const std::vector<double> v = node.as_doubles(3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector2d vec2(const ConfigNode& node) {
  const std::vector<double> v = node.as_doubles(2);
  return Eigen::Vector2d(v[0], v[1]);
}

// `value` (a coordinate or a size, metres, of `node`) within limits::kMaxCoordinateMetres.
void check_metres(const ConfigNode& node, double value) {
  if (std::abs(value) <= limits::kMaxCoordinateMetres) return;
  std::ostringstream message;
  message << value << " m is above the limit of " << limits::kMaxCoordinateMetres
          << " m of a coordinate or size";
  throw node.error(message.str());
}

// vec3 / vec2 of positions or sizes in metres, each component checked by check_metres.
Eigen::Vector3d metres3(const ConfigNode& node) {
  const Eigen::Vector3d v = vec3(node);
  for (double c : v) check_metres(node, c);
  return v;
}

Eigen::Vector2d metres2(const ConfigNode& node) {
  const Eigen::Vector2d v = vec2(node);
  for (double c : v) check_metres(node, c);
  return v;
}

std::uint64_t read_seed(const ConfigNode& node, const std::string& key) {
  auto child = node.find(key);
  return child ? static_cast<std::uint64_t>(child->as_int(0)) : 1u;
}

Rigid3d look_at_pose(const ConfigNode& node) {
  const Eigen::Vector3d from = metres3(node.at("look_from"));
  const Eigen::Vector3d to = metres3(node.at("look_at"));
  const Eigen::Vector3d up = node.has("up") ? vec3(node.at("up")) : Eigen::Vector3d(0, 0, 1);
  const Eigen::Vector3d z = to - from;
  if (z.norm() < 1e-12) throw node.error("look_from and look_at must differ");
  const Eigen::Vector3d z_axis = z.normalized();
  Eigen::Vector3d x_axis = up.cross(z_axis);
  if (x_axis.norm() < 1e-9) throw node.error("up must not be parallel to look_at - look_from");
  x_axis.normalize();
  Eigen::Matrix3d r;
  r.col(0) = x_axis;
  r.col(1) = z_axis.cross(x_axis);
  r.col(2) = z_axis;
  return Rigid3d(r, from);
}

}  // namespace

Rigid3d parse_pose(const ConfigNode& node) {
  if (!node.is_map()) throw node.error("expected a pose mapping");
  if (node.has("look_from")) return look_at_pose(node);
  const Eigen::Vector3d t =
      node.has("translation") ? metres3(node.at("translation")) : Eigen::Vector3d::Zero();
  if (node.has("rotation") && node.has("rpy_deg")) {
    throw node.error("give either rotation or rpy_deg, not both");
  }
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  if (auto rotation = node.find("rotation")) {
    q = Eigen::Quaterniond(rotation->at("w").as_double(), rotation->at("x").as_double(),
                           rotation->at("y").as_double(), rotation->at("z").as_double());
    if (std::abs(q.norm() - 1.0) > 1e-6) {
      throw rotation->error("quaternion must have unit norm, got " + std::to_string(q.norm()));
    }
  } else if (auto rpy = node.find("rpy_deg")) {
    const Eigen::Vector3d a = vec3(*rpy) * kDeg;
    q = Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX());
  }
  return Rigid3d(q, t);
}

namespace {

Texture parse_texture(const ConfigNode& node, const fs::path& base_dir,
                      const Eigen::Vector2d& extent) {
  const std::string type =
      node.at("type").as_choice({"constant", "noise", "bricks", "poster", "image"});
  if (type == "constant") return ConstantTexture{node.get_or("value", 0.8)};
  if (type == "noise") {
    ValueNoiseTexture t;
    t.feature_size = node.at("feature_size").as_double(1e-4, 1e3);
    t.octaves = node.get_or("octaves", t.octaves);
    if (t.octaves < 1 || t.octaves > 12) throw node.at("octaves").error("must be in [1, 12]");
    t.mean = node.get_or("mean", t.mean);
    t.contrast = node.get_or("contrast", t.contrast);
    t.seed = read_seed(node, "seed");
    return t;
  }
  if (type == "bricks") {
    BrickTexture t;
    if (auto v = node.find("brick_width")) t.brick_width = v->as_double(1e-3, 10);
    if (auto v = node.find("brick_height")) t.brick_height = v->as_double(1e-3, 10);
    if (auto v = node.find("mortar")) t.mortar = v->as_double(0, 1);
    t.brick_value = node.get_or("brick_value", t.brick_value);
    t.mortar_value = node.get_or("mortar_value", t.mortar_value);
    t.variation = node.get_or("variation", t.variation);
    t.seed = read_seed(node, "seed");
    if (2 * t.mortar >= std::min(t.brick_width, t.brick_height)) {
      throw node.error("mortar must be less than half the brick size");
    }
    return t;
  }
  if (type == "poster") {
    PosterTexture t;
    if (auto v = node.find("shape_count")) t.shape_count = v->as_int(0, 100000);
    if (auto v = node.find("min_size")) t.min_size = v->as_double(1e-4, 1e3);
    if (auto v = node.find("max_size")) t.max_size = v->as_double(1e-4, 1e3);
    if (t.max_size < t.min_size) throw node.error("max_size must be >= min_size");
    t.background = node.get_or("background", t.background);
    t.seed = read_seed(node, "seed");
    t.extent_s = extent.x();
    t.extent_t = extent.y();
    return t;
  }
  ImageTexture t;
  const ConfigNode file = node.at("file");
  t.file = base_dir / file.as_string();
  t.width = node.at("width").as_double(1e-6, 1e4);
  t.height = node.at("height").as_double(1e-6, 1e4);
  try {
    t.image = read_image_gray_float(t.file);
  } catch (const InputError& e) {
    throw file.error(e.what());
  }
  return t;
}

Material parse_material(const std::optional<ConfigNode>& node, const fs::path& base_dir,
                        const Eigen::Vector2d& extent) {
  Material m;
  if (!node) return m;
  if (auto albedo = node->find("albedo")) m.albedo = albedo->as_double(0.0, 10.0);
  if (auto texture = node->find("texture")) m.texture = parse_texture(*texture, base_dir, extent);
  return m;
}

Shape parse_shape(const ConfigNode& node, const std::string& type, const fs::path& base_dir) {
  if (type == "board") {
    CheckerboardPattern p;
    p.inner_cols = node.at("inner_cols").as_int(2, limits::kMaxBoardCornersPerSide);
    p.inner_rows = node.at("inner_rows").as_int(2, limits::kMaxBoardCornersPerSide);
    p.square = node.at("square").as_double(1e-4, 10.0);
    if (auto v = node.find("margin")) p.margin = v->as_double(0.0, 10.0);
    if (auto v = node.find("dark")) p.dark = v->as_double(0.0, 1.0);
    if (auto v = node.find("light")) p.light = v->as_double(0.0, 1.0);
    return BoardObject{p};
  }
  if (type == "quad") {
    QuadObject q;
    const ConfigNode size = node.at("size");
    const Eigen::Vector2d s = metres2(size);
    if (!(s.minCoeff() > 0)) throw size.error("sizes must be > 0");
    q.size_x = s.x();
    q.size_y = s.y();
    q.material = parse_material(node.find("material"), base_dir, s);
    return q;
  }
  if (type == "box") {
    BoxObject b;
    const ConfigNode size = node.at("size");
    b.size = metres3(size);
    if (!(b.size.minCoeff() > 0)) throw size.error("sizes must be > 0");
    b.material = parse_material(node.find("material"), base_dir,
                                Eigen::Vector2d(b.size.maxCoeff(), b.size.maxCoeff()));
    return b;
  }
  MeshObject m;
  const ConfigNode file = node.at("file");
  m.file = base_dir / file.as_string();
  if (auto v = node.find("scale")) m.scale = v->as_double(1e-9, 1e9);
  load_obj(m.file, m.scale, &m.vertices, &m.triangles);
  Eigen::Vector3f extent = Eigen::Vector3f::Zero();
  if (!m.vertices.empty()) {
    Eigen::Vector3f lo = m.vertices[0], hi = m.vertices[0];
    for (const auto& v : m.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    extent = hi - lo;
  }
  m.material = parse_material(node.find("material"), base_dir,
                              Eigen::Vector2d::Constant(std::max(1e-3f, extent.maxCoeff())));
  return m;
}

// Names reach file names and the POV-Ray export: letters, digits, '_' and '-' only.
void check_object_name(const ConfigNode& node, const std::string& name) {
  const bool allowed = std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  if (name.empty() || name.size() > 64 || !allowed) {
    throw node.error(
        "a name is 1 to 64 of A-Z a-z 0-9 _ - (it reaches file names and the "
        "POV-Ray export)");
  }
}

}  // namespace

Scene parse_scene(const ConfigNode& root, const fs::path& base_dir) {
  Scene scene;
  scene.name = fs::path(root.file()).stem().string();
  if (auto v = root.find("background")) scene.background = v->as_double(0.0, 1e3);
  if (auto lighting = root.find("lighting")) {
    if (auto v = lighting->find("ambient")) scene.lighting.ambient = v->as_double(0.0, 1e3);
    if (auto list = lighting->find("directional")) {
      for (const ConfigNode& item : list->items()) {
        DirectionalLight light;
        const ConfigNode direction = item.at("direction");
        light.direction = vec3(direction);
        if (light.direction.norm() < 1e-12) throw direction.error("must be non-zero");
        light.direction.normalize();
        if (auto v = item.find("intensity")) light.intensity = v->as_double(0.0, 1e3);
        light.shadows = item.get_or("shadows", false);
        scene.lighting.directional.push_back(light);
      }
    }
  }
  std::set<std::string> names;
  const ConfigNode objects = root.at("objects");
  const std::vector<ConfigNode> items = objects.items();
  check_limit(static_cast<std::int64_t>(items.size()), limits::kMaxSceneObjects, objects.file(),
              objects.line(), "objects (count)");
  for (const ConfigNode& item : items) {
    SceneObject object;
    const ConfigNode name = item.at("name");
    object.name = name.as_string();
    check_object_name(name, object.name);
    if (!names.insert(object.name).second) throw name.error("duplicate object name");
    const std::string type = item.at("type").as_choice({"board", "quad", "box", "mesh"});
    object.world_from_object = item.has("pose") ? parse_pose(item.at("pose")) : Rigid3d();
    object.shape = parse_shape(item, type, base_dir);
    scene.objects.push_back(std::move(object));
  }
  root.check_all_used();
  return scene;
}

Scene load_scene(const fs::path& file) {
  return parse_scene(ConfigNode::load(file), file.parent_path());
}

namespace {

PinholeCamera parse_camera(const ConfigNode& node) {
  PinholeCamera c;
  c.width = node.at("width").as_int(1, limits::kMaxImageSide);
  c.height = node.at("height").as_int(1, limits::kMaxImageSide);
  check_image_size(c.width, c.height, node.file(), node.line(),
                   node.key_path() + " (width x height)");
  if (auto f = node.find("focal_px")) {
    if (node.has("fx") || node.has("fy")) throw f->error("give focal_px or fx/fy, not both");
    c.fx = c.fy = f->as_double(1e-3, limits::kMaxFocalPx);
  } else {
    c.fx = node.at("fx").as_double(1e-3, limits::kMaxFocalPx);
    c.fy = node.at("fy").as_double(1e-3, limits::kMaxFocalPx);
  }
  // Within the plausibility bounds of limits.h (docs/LIMITS.md).
  using limits::kMaxDistortion, limits::kMaxPrincipalPointPx;
  if (auto pp = node.find("principal_point")) {
    const std::vector<double> p = pp->as_doubles(2, -kMaxPrincipalPointPx, kMaxPrincipalPointPx);
    c.cx = p[0];
    c.cy = p[1];
  } else {
    c.cx = 0.5 * (c.width - 1);
    c.cy = 0.5 * (c.height - 1);
  }
  if (auto k1 = node.find("k1")) c.k1 = k1->as_double(-kMaxDistortion, kMaxDistortion);
  if (auto k2 = node.find("k2")) c.k2 = k2->as_double(-kMaxDistortion, kMaxDistortion);
  return c;
}

// A wide-angle lens without a mirror: lens: {law: unified|equidistant|equisolid, xi, fov_deg}.
LensSpec parse_lens(const ConfigNode& node) {
  LensSpec lens;
  lens.law = lens_law_names().parse(node.at("law"));
  if (lens.law == LensLaw::kUnified) {
    lens.xi = node.at("xi").as_double(0.0, limits::kMaxXi);
  } else if (auto xi = node.find("xi")) {
    throw xi->error("xi belongs to the unified lens law only");
  }
  lens.fov_deg = node.at("fov_deg").as_double(1.0, limits::kMaxLensFovDeg);
  return lens;
}

SensorSpec parse_sensor(const ConfigNode& node) {
  SensorSpec s;
  if (auto lens = node.find("lens")) {
    if (auto mirror = node.find("mirror")) throw mirror->error("give mirror or lens, not both");
    for (const char* key : {"placement", "camera_body_radius", "body_radiance"}) {
      if (auto v = node.find(key))
        throw v->error("a wide-angle lens has no mirror: no " + std::string(key));
    }
    s.lens = parse_lens(*lens);
    s.camera = parse_camera(node.at("camera"));
    if (std::string reason = s.invalid_reason(); !reason.empty()) throw node.error(reason);
    return s;
  }
  const ConfigNode mirror = node.at("mirror");
  s.mirror.a = mirror.at("a").as_double(1e-6, 10.0);
  s.mirror.b = mirror.at("b").as_double(1e-6, 10.0);
  s.mirror.rim_radius = mirror.at("rim_radius").as_double(1e-6, 10.0);
  s.camera = parse_camera(node.at("camera"));
  if (auto placement = node.find("placement")) {
    if (auto v = placement->find("offset")) {
      const std::vector<double> offset =
          v->as_doubles(3, -limits::kMaxCameraOffsetM, limits::kMaxCameraOffsetM);
      s.placement.offset = Eigen::Vector3d(offset[0], offset[1], offset[2]);
    }
    if (auto v = placement->find("tilt_deg")) s.placement.tilt = vec3(*v) * kDeg;
  }
  if (auto v = node.find("camera_body_radius")) s.camera_body_radius = v->as_double(0.0, 10.0);
  if (auto v = node.find("body_radiance")) s.body_radiance = v->as_double(0.0, 1e3);
  if (std::string reason = s.invalid_reason(); !reason.empty()) throw node.error(reason);
  return s;
}

}  // namespace

SensorDesign parse_design(const ConfigNode& root) {
  SensorDesign design;
  design.name = fs::path(root.file()).stem().string();
  const bool separate = root.has("low");
  if (separate && root.has("sensor")) throw root.error("give `sensor` or `low`/`high`, not both");
  const SensorSpec low = parse_sensor(separate ? root.at("low") : root.at("sensor"));
  // Mirrors stacked vertically, lenses side by side (design.h).
  const auto place = [&](double offset) {
    return low.has_lens() ? rig_from_lens(offset) : stacked_rig_from_sensor(offset);
  };
  design.sensors.push_back({"low", low, place(0.0)});
  const bool stereo = separate || root.has("baseline") || root.has("high_from_low");
  if (stereo) {
    const SensorSpec high = separate ? parse_sensor(root.at("high")) : low;
    if (high.has_lens() != low.has_lens()) {
      throw root.at("high").error("low and high must both have a mirror or both a lens");
    }
    Rigid3d rig_from_high;
    if (auto baseline = root.find("baseline")) {
      if (root.has("high_from_low")) throw baseline->error("give baseline or high_from_low");
      rig_from_high = place(baseline->as_double(1e-4, 100.0));
    } else if (auto pose = root.find("high_from_low")) {
      rig_from_high = design.sensors[0].rig_from_sensor * parse_pose(*pose).inverse();
    } else {
      throw root.error("a stereo rig needs `baseline` or `high_from_low`");
    }
    design.sensors.push_back({"high", high, rig_from_high});
  }
  root.check_all_used();
  return design;
}

SensorDesign load_design(const fs::path& file) { return parse_design(ConfigNode::load(file)); }

TrajectorySpec parse_trajectory(const ConfigNode& root) {
  using Kind = TrajectorySpec::Kind;
  static const EnumNames<Kind> kinds{{Kind::kPoses, "poses"},
                                     {Kind::kLine, "line"},
                                     {Kind::kLoop, "loop"},
                                     {Kind::kSpline, "spline"}};
  TrajectorySpec t;
  t.name = fs::path(root.file()).stem().string();
  t.kind = kinds.parse(root.at("kind"));
  // At least one frame per limits::kMaxFrameGapNs: read_sequence refuses a longer gap.
  if (auto v = root.find("frame_rate")) {
    t.frame_rate = v->as_double(1e9 / static_cast<double>(limits::kMaxFrameGapNs), 1e6);
  }
  if (t.kind == Kind::kPoses) {
    for (const ConfigNode& item : root.at("poses").items()) t.poses.push_back(parse_pose(item));
    if (t.poses.empty()) throw root.at("poses").error("needs at least one pose");
  } else {
    if (auto v = root.find("speed")) t.speed = v->as_double(1e-6, 1e3);
    if (auto v = root.find("height")) t.height = v->as_double(-1e3, 1e3);
    if (t.kind == Kind::kLine) {
      t.start = metres2(root.at("start"));
      t.end = metres2(root.at("end"));
      if ((t.end - t.start).norm() < 1e-9) throw root.at("end").error("must differ from start");
    } else if (t.kind == Kind::kLoop) {
      t.centre = metres2(root.at("centre"));
      const ConfigNode radii = root.at("radii");
      t.radii = metres2(radii);
      if (!(t.radii.minCoeff() > 0)) throw radii.error("radii must be > 0");
      if (auto v = root.find("laps")) t.laps = v->as_double(1e-3, 1e3);
    } else {
      const ConfigNode waypoints = root.at("waypoints");
      for (const ConfigNode& item : waypoints.items()) t.waypoints.push_back(metres2(item));
      if (t.waypoints.size() < 2) throw waypoints.error("needs at least two waypoints");
      t.closed = root.get_or("closed", false);
    }
  }
  if (auto odometry = root.find("odometry")) {
    OdometryNoise& n = t.odometry;
    if (auto v = odometry->find("distance_sigma_per_m"))
      n.distance_sigma_per_m = v->as_double(0, 10);
    if (auto v = odometry->find("heading_sigma_per_m")) n.heading_sigma_per_m = v->as_double(0, 10);
    if (auto v = odometry->find("heading_sigma_per_rad")) {
      n.heading_sigma_per_rad = v->as_double(0, 10);
    }
  }
  root.check_all_used();
  const double frames = trajectory_frame_count(t);
  if (frames > limits::kMaxFrames) {
    throw root.error(std::to_string(static_cast<long long>(std::min(frames, 9e18))) +
                     " frames (path length / (speed / frame_rate)), above the limit of " +
                     std::to_string(limits::kMaxFrames));
  }
  return t;
}

TrajectorySpec load_trajectory(const fs::path& file) {
  return parse_trajectory(ConfigNode::load(file));
}

}  // namespace omni3d::sim
