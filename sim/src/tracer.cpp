#include "tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

#include "target_clones.h"

namespace omni3d::sim {

namespace {

// Indices of the Shape variant's alternatives (scene.h).
constexpr int kQuad = 0, kBox = 1, kMesh = 2, kBoard = 3;
static_assert(std::is_same_v<std::variant_alternative_t<kQuad, Shape>, QuadObject>);
static_assert(std::is_same_v<std::variant_alternative_t<kBox, Shape>, BoxObject>);
static_assert(std::is_same_v<std::variant_alternative_t<kMesh, Shape>, MeshObject>);
static_assert(std::is_same_v<std::variant_alternative_t<kBoard, Shape>, BoardObject>);

void throw_on_embree_error(void* /*user*/, RTCError code, const char* message) {
  throw std::runtime_error("Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                           (message ? message : ""));
}

// Triangles of a rectangle [x0, x1] x [y0, y1] on z = 0 (object frame).
void rectangle(double x0, double x1, double y0, double y1, std::vector<Eigen::Vector3d>* v,
               std::vector<Eigen::Matrix<unsigned, 3, 1>>* f) {
  const auto base = static_cast<unsigned>(v->size());
  v->emplace_back(x0, y0, 0);
  v->emplace_back(x1, y0, 0);
  v->emplace_back(x1, y1, 0);
  v->emplace_back(x0, y1, 0);
  f->emplace_back(base, base + 1, base + 2);
  f->emplace_back(base, base + 2, base + 3);
}

// The two in-face axes of a box face (or a mesh triangle) whose normal is along `axis`: the
// vertical (z) axis is t on side faces so that bricks lie horizontally.
void face_axes(int axis, int* s_axis, int* t_axis) {
  *s_axis = axis == 0 ? 1 : 0;
  *t_axis = axis == 2 ? 1 : 2;
}

// Lanes [0, lanes) of `packet` from rays first .. first + lanes - 1 of the batch (the others
// inactive); returns how many lanes hold a ray. Compiled for AVX-512, AVX2 and the baseline:
// the float conversions are exact roundings, the same in each.
OMNI3D_TARGET_CLONES int fill_packet(const ReflectedRayBatch& rays, int first, int lanes,
                                     RTCRayHit16* __restrict packet, int* __restrict valid) {
  const double* __restrict ok = rays.valid.data() + first;
  const double *__restrict ox = rays.ox.data() + first, *__restrict oy = rays.oy.data() + first,
                          *__restrict oz = rays.oz.data() + first;
  const double *__restrict dx = rays.dx.data() + first, *__restrict dy = rays.dy.data() + first,
                          *__restrict dz = rays.dz.data() + first;
  const double* __restrict max_distance = rays.max_distance.data() + first;
  RTCRay16& ray = packet->ray;
  int active = 0;
  for (int lane = 0; lane < lanes; ++lane) {
    const int on = ok[lane] != 0.0 ? 1 : 0;
    valid[lane] = -on;
    active += on;
    ray.org_x[lane] = static_cast<float>(ox[lane]);
    ray.org_y[lane] = static_cast<float>(oy[lane]);
    ray.org_z[lane] = static_cast<float>(oz[lane]);
    ray.dir_x[lane] = static_cast<float>(dx[lane]);
    ray.dir_y[lane] = static_cast<float>(dy[lane]);
    ray.dir_z[lane] = static_cast<float>(dz[lane]);
    ray.tnear[lane] = 1e-6f;
    ray.tfar[lane] = static_cast<float>(std::min(max_distance[lane], 1e30));
    ray.time[lane] = 0.0f;
    ray.mask[lane] = 0xFFFFFFFFu;
    ray.id[lane] = static_cast<unsigned>(first + lane);
    ray.flags[lane] = 0;
    packet->hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    packet->hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
  }
  for (int lane = lanes; lane < 16; ++lane) {  // past the batch's end
    valid[lane] = 0;
    packet->hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
  }
  return active;
}

}  // namespace

SceneTracer::SceneTracer(const Scene& scene) : scene_(scene) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw std::runtime_error("cannot create an Embree device");
  rtcSetDeviceErrorFunction(device_, throw_on_embree_error, nullptr);
  rtc_scene_ = rtcNewScene(device_);
  rtcSetSceneBuildQuality(rtc_scene_, RTC_BUILD_QUALITY_HIGH);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    Geometry geometry;
    geometry.object = static_cast<int>(i);
    geometry.kind = static_cast<int>(object.shape.index());
    const Rigid3d object_from_world = object.world_from_object.inverse();
    geometry.object_from_world_rotation = object_from_world.rotation.toRotationMatrix();
    geometry.object_from_world_translation = object_from_world.translation;
    geometry.world_from_object_rotation = object.world_from_object.rotation.toRotationMatrix();
    for (int axis = 0; axis < 3; ++axis) {
      geometry.world_axis[axis] =
          (object.world_from_object.rotation * Eigen::Vector3d::Unit(axis)).normalized();
    }
    std::vector<Eigen::Vector3d> v;
    std::vector<Eigen::Matrix<unsigned, 3, 1>> f;
    const Texture* texture = nullptr;
    static const Texture kNoTexture = ConstantTexture{};
    if (const auto* quad = std::get_if<QuadObject>(&object.shape)) {
      rectangle(-0.5 * quad->size_x, 0.5 * quad->size_x, -0.5 * quad->size_y, 0.5 * quad->size_y,
                &v, &f);
      texture = &quad->material.texture;
      geometry.half_size = Eigen::Vector3d(0.5 * quad->size_x, 0.5 * quad->size_y, 0.0);
      geometry.albedo = quad->material.albedo;
    } else if (const auto* board = std::get_if<BoardObject>(&object.shape)) {
      const CheckerboardPattern& p = board->pattern;
      const double lo = -p.square - p.margin;
      rectangle(lo, p.inner_cols * p.square + p.margin, lo, p.inner_rows * p.square + p.margin, &v,
                &f);
    } else if (const auto* box = std::get_if<BoxObject>(&object.shape)) {
      // Face k: normal along axis k / 2, on the negative (even k) or positive (odd k) side.
      for (int k = 0; k < 6; ++k) {
        const int axis = k / 2;
        int sa, ta;
        face_axes(axis, &sa, &ta);
        const auto base = static_cast<unsigned>(v.size());
        for (int corner = 0; corner < 4; ++corner) {
          Eigen::Vector3d p;
          p[axis] = (k % 2 ? 0.5 : -0.5) * box->size[axis];
          p[sa] = ((corner == 1 || corner == 2) ? 0.5 : -0.5) * box->size[sa];
          p[ta] = (corner >= 2 ? 0.5 : -0.5) * box->size[ta];
          v.push_back(p);
        }
        f.emplace_back(base, base + 1, base + 2);
        f.emplace_back(base, base + 2, base + 3);
      }
      texture = &box->material.texture;
      geometry.half_size = 0.5 * box->size;
      geometry.albedo = box->material.albedo;
    } else {
      const auto& mesh = std::get<MeshObject>(object.shape);
      for (const auto& vertex : mesh.vertices) v.push_back(vertex.cast<double>());
      f = mesh.triangles;
      texture = &mesh.material.texture;
      geometry.albedo = mesh.material.albedo;
    }
    samplers_.emplace_back(texture ? *texture : kNoTexture);
    for (auto& vertex : v) vertex = object.world_from_object * vertex;
    geometries_.push_back(geometry);
    add_triangles(static_cast<int>(i), v, f);
  }
  rtcCommitScene(rtc_scene_);
}

SceneTracer::~SceneTracer() {
  if (rtc_scene_) rtcReleaseScene(rtc_scene_);
  if (device_) rtcReleaseDevice(device_);
}

void SceneTracer::add_triangles(int /*object*/, const std::vector<Eigen::Vector3d>& vertices,
                                const std::vector<Eigen::Matrix<unsigned, 3, 1>>& triangles) {
  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertices.size()));
  for (size_t i = 0; i < vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(vertices[i][k]);
  }
  auto* index = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), triangles.size()));
  for (size_t i = 0; i < triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) index[3 * i + k] = triangles[i][k];
  }
  rtcCommitGeometry(geometry);
  const unsigned id = rtcAttachGeometry(rtc_scene_, geometry);
  rtcReleaseGeometry(geometry);
  if (id != geometries_.size() - 1) throw std::logic_error("Embree geometry ids out of order");
}

void SceneTracer::intersect_raw(const std::vector<TraceRay>& rays, size_t begin, size_t end,
                                std::vector<RTCRayHit>* scratch) const {
  scratch->resize(end - begin);
  for (size_t i = begin; i < end; ++i) {
    RTCRayHit& rh = (*scratch)[i - begin];
    const TraceRay& r = rays[i];
    rh.ray.org_x = static_cast<float>(r.origin.x());
    rh.ray.org_y = static_cast<float>(r.origin.y());
    rh.ray.org_z = static_cast<float>(r.origin.z());
    rh.ray.dir_x = static_cast<float>(r.direction.x());
    rh.ray.dir_y = static_cast<float>(r.direction.y());
    rh.ray.dir_z = static_cast<float>(r.direction.z());
    rh.ray.tnear = 1e-6f;
    rh.ray.tfar = static_cast<float>(std::min(r.max_distance, 1e30));
    rh.ray.time = 0.0f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = static_cast<unsigned>(i - begin);
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context{};
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // the reflected rays share a focus
  if (end > begin) {
    rtcIntersect1M(rtc_scene_, &context, scratch->data(), static_cast<unsigned>(end - begin),
                   sizeof(RTCRayHit));
  }
}

void SceneTracer::intersect_packets(const ReflectedRayBatch& rays, TraceScratch* scratch) const {
  const int count = rays.size();
  const int packet_count = (count + 15) / 16;
  scratch->packets.resize(static_cast<size_t>(packet_count));
  scratch->valid.resize(static_cast<size_t>(packet_count));
  RTCIntersectContext context{};
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // the reflected rays share a focus
  for (int p = 0; p < packet_count; ++p) {
    RTCRayHit16& packet = scratch->packets[p];
    int* valid = scratch->valid[p].lane;
    const int first = 16 * p;
    const int active = fill_packet(rays, first, std::min(16, count - first), &packet, valid);
    if (active > 0) rtcIntersect16(valid, rtc_scene_, &context, &packet);
  }
}

void SceneTracer::intersect(const ReflectedRayBatch& rays, std::vector<SurfaceHit>* hits,
                            TraceScratch* scratch) const {
  intersect_packets(rays, scratch);
  const int count = rays.size();
  hits->resize(static_cast<size_t>(count));
  scratch->textured.resize(geometries_.size());
  for (auto& list : scratch->textured) list.clear();
  scratch->hit_s.resize(static_cast<size_t>(count));
  scratch->hit_t.resize(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    const RTCRayHit16& packet = scratch->packets[k / 16];
    const unsigned geometry = packet.hit.geomID[k % 16];
    if (rays.valid[k] == 0.0 || geometry == RTC_INVALID_GEOMETRY_ID) {
      (*hits)[k].hit = false;
      continue;
    }
    TraceRay ray;
    ray.origin = Eigen::Vector3d(rays.ox[k], rays.oy[k], rays.oz[k]);
    ray.direction = Eigen::Vector3d(rays.dx[k], rays.dy[k], rays.dz[k]);
    (*hits)[k] = resolve(ray, packet, k % 16, &scratch->hit_s[k], &scratch->hit_t[k]);
    if (geometries_[geometry].kind != kBoard) scratch->textured[geometry].push_back(k);
  }
  // Each object's texture over all its hits at once (a loop that vectorises).
  for (size_t geometry = 0; geometry < geometries_.size(); ++geometry) {
    const std::vector<int>& list = scratch->textured[geometry];
    if (list.empty()) continue;
    const auto m = static_cast<int>(list.size());
    scratch->s.resize(list.size());
    scratch->t.resize(list.size());
    scratch->value.resize(list.size());
    for (int j = 0; j < m; ++j) {
      scratch->s[j] = scratch->hit_s[list[j]];
      scratch->t[j] = scratch->hit_t[list[j]];
    }
    const Geometry& g = geometries_[geometry];
    samplers_[g.object].reflectance(scratch->s.data(), scratch->t.data(), m, scratch->value.data());
    for (int j = 0; j < m; ++j) (*hits)[list[j]].reflectance = g.albedo * scratch->value[j];
  }
}

void SceneTracer::occluded(const std::vector<TraceRay>& rays, std::vector<char>* blocked,
                           std::vector<RTCRay>* scratch) const {
  scratch->resize(rays.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    RTCRay& ray = (*scratch)[i];
    const TraceRay& r = rays[i];
    ray.org_x = static_cast<float>(r.origin.x());
    ray.org_y = static_cast<float>(r.origin.y());
    ray.org_z = static_cast<float>(r.origin.z());
    ray.dir_x = static_cast<float>(r.direction.x());
    ray.dir_y = static_cast<float>(r.direction.y());
    ray.dir_z = static_cast<float>(r.direction.z());
    ray.tnear = 1e-5f;
    ray.tfar = static_cast<float>(std::min(r.max_distance, 1e30));
    ray.time = 0.0f;
    ray.mask = 0xFFFFFFFFu;
    ray.id = static_cast<unsigned>(i);
    ray.flags = 0;
  }
  RTCIntersectContext context{};
  rtcInitIntersectContext(&context);
  if (!rays.empty()) {
    rtcOccluded1M(rtc_scene_, &context, scratch->data(), static_cast<unsigned>(rays.size()),
                  sizeof(RTCRay));
  }
  blocked->resize(rays.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    (*blocked)[i] = (*scratch)[i].tfar == -std::numeric_limits<float>::infinity();
  }
}

SurfaceHit SceneTracer::resolve(const TraceRay& ray, const RTCRayHit16& packet, int lane, double* s,
                                double* t) const {
  SurfaceHit out;
  const Geometry& g = geometries_[packet.hit.geomID[lane]];
  // Recompute the hit in double on the exact plane for planar shapes (Embree works in float).
  const Eigen::Vector3d o =
      g.object_from_world_rotation * ray.origin + g.object_from_world_translation;
  const Eigen::Vector3d d = g.object_from_world_rotation * ray.direction;
  double distance = packet.ray.tfar[lane];
  int axis = 2;            // of the local normal
  Eigen::Vector3d normal;  // world
  if (g.kind == kBox) {
    const int face = static_cast<int>(packet.hit.primID[lane] / 2);
    axis = face / 2;
    const double plane = face % 2 ? g.half_size[axis] : -g.half_size[axis];
    if (std::abs(d[axis]) > 1e-15) distance = (plane - o[axis]) / d[axis];
    normal = g.world_axis[axis];
  } else if (g.kind == kMesh) {
    const Eigen::Vector3d world_normal =
        Eigen::Vector3d(packet.hit.Ng_x[lane], packet.hit.Ng_y[lane], packet.hit.Ng_z[lane])
            .normalized();
    (g.object_from_world_rotation * world_normal).cwiseAbs().maxCoeff(&axis);
    normal = world_normal;
  } else {  // quad or board: the object's z = 0 plane
    if (std::abs(d.z()) > 1e-15) distance = -o.z() / d.z();
    normal = g.world_axis[2];
  }
  const Eigen::Vector3d local = o + distance * d;
  double reflectance = 0.0;
  if (g.kind == kBoard) {
    const auto& board = std::get<BoardObject>(scene_.objects[g.object].shape);
    reflectance = board_reflectance(board.pattern, local.x(), local.y());
  } else {
    int sa = 0, ta = 1;  // the quad's (x, y)
    if (g.kind != kQuad) face_axes(axis, &sa, &ta);
    *s = local[sa] + g.half_size[sa];
    *t = local[ta] + g.half_size[ta];
  }
  out.hit = true;
  out.distance = distance;
  out.point = ray.origin + distance * ray.direction;
  out.normal = normal.dot(ray.direction) > 0 ? -normal : normal;
  out.reflectance = reflectance;
  return out;
}

void SceneTracer::shade(const std::vector<SurfaceHit>& hits, std::vector<double>* radiance,
                        ShadeScratch* scratch) const {
  const int count = static_cast<int>(hits.size());
  std::vector<double>& irradiance = scratch->irradiance;
  irradiance.assign(hits.size(), scene_.lighting.ambient);
  const int packet_count = (count + 15) / 16;
  scratch->packets.resize(static_cast<size_t>(packet_count));
  scratch->valid.resize(static_cast<size_t>(packet_count));
  RTCIntersectContext context{};
  rtcInitIntersectContext(&context);
  for (const DirectionalLight& light : scene_.lighting.directional) {
    const Eigen::Vector3f direction = (-light.direction).cast<float>();
    // Packet by packet, so that its 16 hits stay in cache from the cosines to the irradiance.
    for (int first = 0; first < count; first += 16) {
      const int lanes = std::min(16, count - first);
      double cosine[16];
      for (int lane = 0; lane < lanes; ++lane) {
        const SurfaceHit& hit = hits[first + lane];
        cosine[lane] = hit.hit ? -hit.normal.dot(light.direction) : 0.0;
      }
      if (!light.shadows) {
        for (int lane = 0; lane < lanes; ++lane) {
          if (cosine[lane] > 0) irradiance[first + lane] += light.intensity * cosine[lane];
        }
        continue;
      }
      RTCRay16& packet = scratch->packets[first / 16];
      int* valid = scratch->valid[first / 16].lane;
      int active = 0;
      for (int lane = 0; lane < 16; ++lane) {
        valid[lane] = lane < lanes && cosine[lane] > 0 ? -1 : 0;
        if (valid[lane] == 0) continue;
        ++active;
        const SurfaceHit& hit = hits[first + lane];
        packet.org_x[lane] = static_cast<float>(hit.point.x() + 1e-6 * hit.normal.x());
        packet.org_y[lane] = static_cast<float>(hit.point.y() + 1e-6 * hit.normal.y());
        packet.org_z[lane] = static_cast<float>(hit.point.z() + 1e-6 * hit.normal.z());
        packet.dir_x[lane] = direction.x();
        packet.dir_y[lane] = direction.y();
        packet.dir_z[lane] = direction.z();
        packet.tnear[lane] = 1e-5f;
        packet.tfar[lane] = static_cast<float>(1e30);
        packet.time[lane] = 0.0f;
        packet.mask[lane] = 0xFFFFFFFFu;
        packet.id[lane] = static_cast<unsigned>(first + lane);
        packet.flags[lane] = 0;
      }
      if (active == 0) continue;
      rtcOccluded16(valid, rtc_scene_, &context, &packet);
      for (int lane = 0; lane < lanes; ++lane) {
        const bool blocked = packet.tfar[lane] == -std::numeric_limits<float>::infinity();
        if (valid[lane] != 0 && !blocked) {
          irradiance[first + lane] += light.intensity * cosine[lane];
        }
      }
    }
  }
  radiance->resize(hits.size());
  for (size_t i = 0; i < hits.size(); ++i) {
    (*radiance)[i] = hits[i].hit ? hits[i].reflectance * irradiance[i] : scene_.background;
  }
}

}  // namespace omni3d::sim
