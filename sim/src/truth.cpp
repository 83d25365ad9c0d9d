// Ground truth: exact corner pixels through the real mirror, visibility, and the JSON form.
#include "omni3d/sim/truth.h"

#include <nlohmann/json.hpp>

#include "omni3d/io/sequence.h"
#include "omni3d/sim/render.h"

namespace omni3d::sim {

namespace {

// Is the segment from the mirror point to the scene point (sensor frame) blocked by the body?
bool body_blocks(const SensorSpec& spec, const Eigen::Vector3d& camera_centre,
                 const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  if (spec.camera_body_radius <= 0) return false;
  const Eigen::Vector3d d = to - from;
  if (std::abs(d.z()) < 1e-15) return false;
  const double t = (camera_centre.z() - from.z()) / d.z();
  if (!(t > 0 && t < 1)) return false;
  const Eigen::Vector3d p = from + t * d;
  return std::hypot(p.x() - camera_centre.x(), p.y() - camera_centre.y()) <=
         spec.camera_body_radius;
}

// A corner whose exact map has a solution at `pixel`: in the mirror (or the lens's field), and
// in the image or not.
CornerTruth projected_corner(const SensorSpec& spec, const Eigen::Vector2d& pixel) {
  CornerTruth c;
  c.in_mirror = true;
  c.pixel = pixel;
  c.in_image = pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() <= spec.camera.width - 1 &&
               pixel.y() <= spec.camera.height - 1;
  return c;
}

CornerTruth corner_truth(const Renderer& renderer, const CatadioptricSensor& sensor,
                         const SensorSpec& spec, const Rigid3d& world_from_sensor,
                         const Eigen::Vector3d& corner_in_world) {
  const Eigen::Vector3d point = world_from_sensor.inverse() * corner_in_world;
  Eigen::Vector2d pixel;
  if (!sensor.project_exact(point, &pixel)) return CornerTruth();
  CornerTruth c = projected_corner(spec, pixel);
  const auto hit = sensor.pixel_to_reflected_ray(pixel);
  c.occluded = !hit || body_blocks(spec, sensor.camera_centre(), hit->point, point) ||
               renderer.occluded(world_from_sensor * hit->point, corner_in_world);
  c.visible = c.in_mirror && c.in_image && !c.occluded;
  return c;
}

// The same through a wide-angle lens: the ray from the camera centre (the sensor origin).
CornerTruth lens_corner_truth(const Renderer& renderer, const WideAngleLens& lens,
                              const SensorSpec& spec, const Rigid3d& world_from_sensor,
                              const Eigen::Vector3d& corner_in_world) {
  Eigen::Vector2d pixel;
  if (!lens.project(world_from_sensor.inverse() * corner_in_world, &pixel)) return CornerTruth();
  CornerTruth c = projected_corner(spec, pixel);
  c.occluded = renderer.occluded(world_from_sensor.translation, corner_in_world);
  c.visible = c.in_image && !c.occluded;
  return c;
}

// The header's sensor: its unified model (exact or near the axis) and its image circle.
SensorTruth sensor_truth(const DesignSensor& rs) {
  SensorTruth s;
  s.name = rs.name;
  s.spec = rs.spec;
  s.sensor_from_rig = rs.rig_from_sensor.inverse();
  s.sensor_from_camera = rs.spec.sensor_from_camera();
  if (rs.spec.has_lens()) {
    const WideAngleLens lens = rs.spec.make_lens();
    s.unified = lens.unified_camera();
    s.unified_is_exact = lens.unified_is_exact();
    s.rim_radius_px = lens.image_circle_radius_px();
    return s;
  }
  const CatadioptricSensor sensor = rs.spec.make_sensor();
  s.unified = sensor.unified_camera();
  s.unified_is_exact =
      rs.spec.placement.is_nominal() && rs.spec.camera.k1 == 0 && rs.spec.camera.k2 == 0;
  s.rim_radius_px = sensor.rim_image_radius_px();
  return s;
}

// The truth of every corner of one board in one sensor.
BoardSightTruth board_sight(const Renderer& renderer, const DesignSensor& rs,
                            const Rigid3d& world_from_sensor, const BoardTruth& board) {
  BoardSightTruth sight;
  sight.board = board.name;
  const std::optional<WideAngleLens> lens =
      rs.spec.has_lens() ? std::optional(rs.spec.make_lens()) : std::nullopt;
  const std::optional<CatadioptricSensor> sensor =
      lens ? std::nullopt : std::optional(rs.spec.make_sensor());
  for (const Eigen::Vector3d& corner : board.corners_in_world) {
    sight.corners.push_back(
        lens ? lens_corner_truth(renderer, *lens, rs.spec, world_from_sensor, corner)
             : corner_truth(renderer, *sensor, rs.spec, world_from_sensor, corner));
    sight.visible_count += sight.corners.back().visible;
  }
  return sight;
}

}  // namespace

SequenceTruth sequence_truth_header(const Scene& scene, const SensorDesign& design) {
  SequenceTruth truth;
  truth.scene = scene.name;
  truth.design = design.name;
  for (const DesignSensor& rs : design.sensors) truth.sensors.push_back(sensor_truth(rs));
  if (design.sensors.size() == 2) {
    truth.has_high_from_low = true;
    truth.high_from_low = design.high_from_low();
  }
  for (const SceneObject& object : scene.objects) {
    const auto* board = std::get_if<BoardObject>(&object.shape);
    if (!board) continue;
    BoardTruth b;
    b.name = object.name;
    b.world_from_board = object.world_from_object;
    b.inner_cols = board->pattern.inner_cols;
    b.inner_rows = board->pattern.inner_rows;
    b.square = board->pattern.square;
    for (int k = 0; k < board->pattern.corner_count(); ++k) {
      b.corners_in_world.push_back(object.world_from_object * board->pattern.corner(k));
    }
    truth.boards.push_back(b);
  }
  return truth;
}

FrameTruth frame_truth(const Renderer& renderer, const Scene& scene, const SensorDesign& design,
                       const TrajectoryFrame& frame, int index) {
  FrameTruth out;
  out.index = index;
  out.time = frame.time;
  out.world_from_rig = frame.world_from_rig;
  const SequenceTruth header = sequence_truth_header(scene, design);
  for (size_t camera = 0; camera < design.sensors.size(); ++camera) {
    const DesignSensor& rs = design.sensors[camera];
    SensorFrameTruth s;
    s.sensor = rs.name;
    s.image = SequenceWriter::image_name(static_cast<int>(camera), sequence_time_ns(frame.time),
                                         ImageBits::k8);
    const Rigid3d world_from_sensor = frame.world_from_rig * rs.rig_from_sensor;
    for (const BoardTruth& board : header.boards) {
      s.boards.push_back(board_sight(renderer, rs, world_from_sensor, board));
    }
    out.sensors.push_back(std::move(s));
  }
  return out;
}

nlohmann::json pose_to_json(const Rigid3d& pose) {
  const Eigen::Quaterniond& q = pose.rotation;
  return {{"rotation", {{"w", q.w()}, {"x", q.x()}, {"y", q.y()}, {"z", q.z()}}},
          {"translation", {pose.translation.x(), pose.translation.y(), pose.translation.z()}}};
}

nlohmann::json unified_to_json(const UnifiedCamera<double>& camera) {
  nlohmann::json out = nlohmann::json::object();
  for (int i = 0; i < UnifiedCamera<double>::N; ++i) {
    out[UnifiedCamera<double>::names()[i]] = camera.params()[i];
  }
  return out;
}

namespace {

nlohmann::json vec_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json sensor_fields_json(const SensorTruth& s) {
  const SensorSpec& spec = s.spec;
  const PinholeCamera& c = spec.camera;
  return {{"name", s.name},
          {"unified", unified_to_json(s.unified)},
          {"unified_is_exact", s.unified_is_exact},
          {"sensor_from_rig", pose_to_json(s.sensor_from_rig)},
          {"sensor_from_camera", pose_to_json(s.sensor_from_camera)},
          {"mirror",
           {{"a", spec.mirror.a}, {"b", spec.mirror.b}, {"rim_radius", spec.mirror.rim_radius}}},
          {"camera",
           {{"fx", c.fx},
            {"fy", c.fy},
            {"cx", c.cx},
            {"cy", c.cy},
            {"k1", c.k1},
            {"k2", c.k2},
            {"width", c.width},
            {"height", c.height}}},
          {"placement",
           {{"offset", vec_json(spec.placement.offset)}, {"tilt", vec_json(spec.placement.tilt)}}},
          {"camera_body_radius", spec.camera_body_radius},
          {"rim_radius_px", s.rim_radius_px}};
}

// A wide-angle lens adds its law (its mirror fields are zeros, rim_radius_px its image circle).
nlohmann::json sensor_json(const SensorTruth& s) {
  nlohmann::json out = sensor_fields_json(s);
  if (const std::optional<LensSpec>& lens = s.spec.lens) {
    out["lens"] = {{"law", lens_law_name(lens->law)}, {"xi", lens->xi}, {"fov_deg", lens->fov_deg}};
  }
  return out;
}

nlohmann::json frame_json(const FrameTruth& f) {
  nlohmann::json sensors = nlohmann::json::array();
  for (const SensorFrameTruth& s : f.sensors) {
    nlohmann::json boards = nlohmann::json::array();
    for (const BoardSightTruth& b : s.boards) {
      nlohmann::json corners = nlohmann::json::array();
      for (const CornerTruth& c : b.corners) {
        corners.push_back({{"pixel", c.in_mirror ? nlohmann::json{c.pixel.x(), c.pixel.y()}
                                                 : nlohmann::json(nullptr)},
                           {"visible", c.visible},
                           {"in_image", c.in_image},
                           {"in_mirror", c.in_mirror},
                           {"occluded", c.occluded}});
      }
      boards.push_back(
          {{"board", b.board}, {"visible_count", b.visible_count}, {"corners", corners}});
    }
    sensors.push_back({{"sensor", s.sensor}, {"image", s.image.string()}, {"boards", boards}});
  }
  return {{"index", f.index},
          {"time", f.time},
          {"world_from_rig", pose_to_json(f.world_from_rig)},
          {"sensors", sensors}};
}

}  // namespace

nlohmann::json to_json(const SequenceTruth& truth) {
  nlohmann::json out;
  out["format"] = "omni3d.truth/1";
  out["scene"] = truth.scene;
  out["design"] = truth.design;
  out["trajectory"] = truth.trajectory;
  out["sensors"] = nlohmann::json::array();
  for (const SensorTruth& s : truth.sensors) out["sensors"].push_back(sensor_json(s));
  if (truth.has_high_from_low) out["high_from_low"] = pose_to_json(truth.high_from_low);
  out["boards"] = nlohmann::json::array();
  for (const BoardTruth& b : truth.boards) {
    nlohmann::json corners = nlohmann::json::array();
    for (const Eigen::Vector3d& c : b.corners_in_world) corners.push_back(vec_json(c));
    out["boards"].push_back({{"name", b.name},
                             {"world_from_board", pose_to_json(b.world_from_board)},
                             {"inner_cols", b.inner_cols},
                             {"inner_rows", b.inner_rows},
                             {"square", b.square},
                             {"corners_in_world", corners}});
  }
  out["frames"] = nlohmann::json::array();
  for (const FrameTruth& f : truth.frames) out["frames"].push_back(frame_json(f));
  return out;
}

}  // namespace omni3d::sim
