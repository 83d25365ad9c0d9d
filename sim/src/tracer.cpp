#include "tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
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

// What resolving a planar object's hits needs: a quad's or board's z = 0 plane, or a box's faces.
struct PlanarConstants {
  double r[9];     // object_from_world rotation, row-major
  double t[3];     // object_from_world translation
  double half[3];  // half sizes (a board's are 0: its frame's origin is its corner 0)
  double axis[9];  // world directions of the object's axes, axis a at 3 a
  bool box;
};

// Rays [first, first + count) of a batch and where their resolved hits go (HitBatch, TileHits).
struct PlanarRun {
  int first = 0, count = 0;
  const ReflectedRayBatch* rays = nullptr;
  TileHits* tile = nullptr;
  HitBatch* hits = nullptr;
};

// A run of one geometry's hits in double on the exact plane (Embree works in float): distance,
// point, normal facing the ray's origin, texture coordinates. Branch-free, so that it
// vectorises; compiled for AVX-512, AVX2 and the baseline. The rotations are summed in the
// association of Eigen's Matrix3d * Vector3d (rows 0 and 1 from the left, row 2 as
// m20 x + (m21 y + m22 z)) and the dot product from the left, as the Eigen code before it did:
// the same bits.
// kBox: a box's faces (the face from Embree's primID), else a quad's or board's plane (face 4
// as a constant: the compiler folds the selects on it, the operations left are the same).
template <bool kBox>
inline __attribute__((always_inline)) void resolve_planar_run(const PlanarConstants& c,
                                                              const PlanarRun& run) {
  const double r0 = c.r[0], r1 = c.r[1], r2 = c.r[2], r3 = c.r[3], r4 = c.r[4], r5 = c.r[5],
               r6 = c.r[6], r7 = c.r[7], r8 = c.r[8];
  const double t0 = c.t[0], t1 = c.t[1], t2 = c.t[2];
  const double h0 = c.half[0], h1 = c.half[1], h2 = c.half[2];
  const double a00 = c.axis[0], a01 = c.axis[1], a02 = c.axis[2], a10 = c.axis[3], a11 = c.axis[4],
               a12 = c.axis[5], a20 = c.axis[6], a21 = c.axis[7], a22 = c.axis[8];
  const bool box = kBox;
  const int first = run.first, count = run.count;
  const ReflectedRayBatch& rays = *run.rays;
  const double *__restrict ox = rays.ox.data() + first, *__restrict oy = rays.oy.data() + first,
                          *__restrict oz = rays.oz.data() + first;
  const double *__restrict dx = rays.dx.data() + first, *__restrict dy = rays.dy.data() + first,
                          *__restrict dz = rays.dz.data() + first;
  TileHits& tile = *run.tile;
  HitBatch& hits = *run.hits;
  const double* __restrict embree_distance = tile.distance.data() + first;
  const double* __restrict face = tile.face.data() + first;
  double *__restrict px = hits.px.data() + first, *__restrict py = hits.py.data() + first,
                    *__restrict pz = hits.pz.data() + first;
  double *__restrict nx = hits.nx.data() + first, *__restrict ny = hits.ny.data() + first,
                    *__restrict nz = hits.nz.data() + first;
  double* __restrict s = tile.s.data() + first, * __restrict t = tile.t.data() + first;
  // The arrays are distinct (GCC does not take the restrict of pointers from vectors).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC ivdep
#endif
  for (int j = 0; j < count; ++j) {
    const double wx = ox[j], wy = oy[j], wz = oz[j], vx = dx[j], vy = dy[j], vz = dz[j];
    const double embree = embree_distance[j];  // loaded unconditionally: the selects vectorise
    const double hit_face = face[j];
    const double o0 = ((r0 * wx + r1 * wy) + r2 * wz) + t0;  // the ray in the object frame
    const double o1 = ((r3 * wx + r4 * wy) + r5 * wz) + t1;
    const double o2 = (r6 * wx + (r7 * wy + r8 * wz)) + t2;
    const double d0 = (r0 * vx + r1 * vy) + r2 * vz;
    const double d1 = (r3 * vx + r4 * vy) + r5 * vz;
    const double d2 = r6 * vx + (r7 * vy + r8 * vz);
    // Box face f: normal along axis f / 2, on the negative (even f) or positive side; a quad's
    // or board's plane is a face 4's: z = -0, and -0 - oa has the bits of -oa.
    const double f = box ? hit_face : 4.0;
    const bool x_axis = f < 2.0, z_axis = f >= 4.0;
    const double side = 2.0 * (f - 2.0 * std::floor(0.5 * f)) - 1.0;  // -1 even f, 1 odd
    const double oa = x_axis ? o0 : z_axis ? o2 : o1;
    const double da = x_axis ? d0 : z_axis ? d2 : d1;
    const double ha = x_axis ? h0 : z_axis ? h2 : h1;
    const double numerator = side * ha - oa;  // side * ha: exactly -ha or ha
    const double distance = std::abs(da) > 1e-15 ? numerator / da : embree;
    const double l0 = o0 + distance * d0, l1 = o1 + distance * d1, l2 = o2 + distance * d2;
    // The in-face axes of face_axes(): (y, z) on x faces, (x, z) on y faces, (x, y) on z.
    s[j] = (x_axis ? l1 : l0) + (x_axis ? h1 : h0);
    t[j] = (z_axis ? l1 : l2) + (z_axis ? h1 : h2);
    const double n0 = x_axis ? a00 : z_axis ? a20 : a10;
    const double n1 = x_axis ? a01 : z_axis ? a21 : a11;
    const double n2 = x_axis ? a02 : z_axis ? a22 : a12;
    const bool away = ((n0 * vx + n1 * vy) + n2 * vz) > 0;
    nx[j] = away ? -n0 : n0;
    ny[j] = away ? -n1 : n1;
    nz[j] = away ? -n2 : n2;
    px[j] = wx + distance * vx;
    py[j] = wy + distance * vy;
    pz[j] = wz + distance * vz;
  }
}

OMNI3D_TARGET_CLONES void resolve_planar_box(const PlanarConstants& c, const PlanarRun& run) {
  resolve_planar_run<true>(c, run);
}

OMNI3D_TARGET_CLONES void resolve_planar_plane(const PlanarConstants& c, const PlanarRun& run) {
  resolve_planar_run<false>(c, run);
}

// What Embree answered for rays [16 p, 16 p + 16) of a batch (packet p), contiguous: the
// geometry hit (-1 for none or an invalid ray), its distance, the face (primID / 2), hit or not.
OMNI3D_TARGET_CLONES void embree_answers(const RTCRayHit16* __restrict packets,
                                         const double* __restrict valid, int count,
                                         int* __restrict geometry, double* __restrict distance,
                                         double* __restrict face, double* __restrict hit) {
  for (int first = 0; first < count; first += 16) {
    const RTCRayHit16& packet = packets[first / 16];
    const int lanes = std::min(16, count - first);
    for (int lane = 0; lane < lanes; ++lane) {
      const unsigned id = packet.hit.geomID[lane];
      const bool on = (valid[first + lane] != 0.0) & (id != RTC_INVALID_GEOMETRY_ID);
      geometry[first + lane] = on ? static_cast<int>(id) : -1;
      distance[first + lane] = packet.ray.tfar[lane];
      face[first + lane] = packet.hit.primID[lane] / 2;
      hit[first + lane] = on ? 1.0 : 0.0;
    }
  }
}

// The cosines of a light's incidence at hits [first, first + lanes) (0 at misses).
OMNI3D_TARGET_CLONES void light_cosines(const HitBatch& hits, int first, int lanes,
                                        const Eigen::Vector3d& light_direction,
                                        double* __restrict cosine) {
  const double lx = light_direction.x(), ly = light_direction.y(), lz = light_direction.z();
  const double* __restrict hit = hits.hit.data() + first;
  const double *__restrict nx = hits.nx.data() + first, *__restrict ny = hits.ny.data() + first,
                          *__restrict nz = hits.nz.data() + first;
  for (int lane = 0; lane < lanes; ++lane) {
    const double c = -((nx[lane] * lx + ny[lane] * ly) + nz[lane] * lz);
    cosine[lane] = hit[lane] != 0.0 ? c : 0.0;
  }
}

// The shadow rays of hits [first, first + lanes) toward the light (`toward`), active in the
// lanes whose cosine is positive; returns how many are.
OMNI3D_TARGET_CLONES int fill_shadow_packet(const HitBatch& hits, int first, int lanes,
                                            const double* __restrict cosine,
                                            const Eigen::Vector3f& toward,
                                            RTCRay16* __restrict packet, int* __restrict valid) {
  const float tx = toward.x(), ty = toward.y(), tz = toward.z();
  const double *__restrict px = hits.px.data() + first, *__restrict py = hits.py.data() + first,
                          *__restrict pz = hits.pz.data() + first;
  const double *__restrict nx = hits.nx.data() + first, *__restrict ny = hits.ny.data() + first,
                          *__restrict nz = hits.nz.data() + first;
  int active = 0;
  for (int lane = 0; lane < lanes; ++lane) {
    const int on = cosine[lane] > 0 ? 1 : 0;
    valid[lane] = -on;
    active += on;
    packet->org_x[lane] = static_cast<float>(px[lane] + 1e-6 * nx[lane]);
    packet->org_y[lane] = static_cast<float>(py[lane] + 1e-6 * ny[lane]);
    packet->org_z[lane] = static_cast<float>(pz[lane] + 1e-6 * nz[lane]);
    packet->dir_x[lane] = tx;
    packet->dir_y[lane] = ty;
    packet->dir_z[lane] = tz;
    packet->tnear[lane] = 1e-5f;
    packet->tfar[lane] = static_cast<float>(1e30);
    packet->time[lane] = 0.0f;
    packet->mask[lane] = 0xFFFFFFFFu;
    packet->id[lane] = static_cast<unsigned>(first + lane);
    packet->flags[lane] = 0;
  }
  for (int lane = lanes; lane < 16; ++lane) valid[lane] = 0;
  return active;
}

// irradiance[lane] += intensity * cosine[lane] where the light reaches the hit: a positive
// cosine and, with `shadows`, a shadow ray that Embree did not find blocked (tfar = -inf).
OMNI3D_TARGET_CLONES void add_light(double intensity, const double* __restrict cosine, bool shadows,
                                    const float* __restrict tfar, int lanes,
                                    double* __restrict irradiance) {
  const float kBlocked = -std::numeric_limits<float>::infinity();
  for (int lane = 0; lane < lanes; ++lane) {
    const bool lit = (cosine[lane] > 0) & !(shadows & (tfar[lane] == kBlocked));
    irradiance[lane] = lit ? irradiance[lane] + intensity * cosine[lane] : irradiance[lane];
  }
}

// out[k] = reflectance[k] * irradiance[k] for a hit, else the background: the product taken in
// every lane (a miss's is discarded), so that the loop vectorises.
OMNI3D_TARGET_CLONES void hit_radiance(const double* __restrict hit,
                                       const double* __restrict reflectance,
                                       const double* __restrict irradiance, double background,
                                       int count, double* __restrict out) {
  for (int k = 0; k < count; ++k) {
    const double lit = reflectance[k] * irradiance[k];
    out[k] = hit[k] != 0.0 ? lit : background;
  }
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

void HitBatch::resize(int count) {
  const auto n = static_cast<size_t>(count);
  for (auto* v : {&hit, &px, &py, &pz, &nx, &ny, &nz, &reflectance}) v->resize(n);
}

void TileHits::resize(int count) {
  const auto n = static_cast<size_t>(count);
  geometry.resize(n);
  for (auto* v : {&distance, &face, &s, &t, &s_of, &t_of, &value}) v->resize(n);
}

void SceneTracer::intersect(const ReflectedRayBatch& rays, HitBatch* hits,
                            TraceScratch* scratch) const {
  intersect_packets(rays, scratch);
  const int count = rays.size();
  hits->resize(count);
  TileHits& tile = scratch->tile;
  tile.resize(count);
  embree_answers(scratch->packets.data(), rays.valid.data(), count, tile.geometry.data(),
                 tile.distance.data(), tile.face.data(), hits->hit.data());
  scratch->runs.resize(geometries_.size());
  for (auto& list : scratch->runs) list.clear();
  // Runs of consecutive rays on one object (a pixel's samples, neighbouring pixels): resolved
  // in place, without gathering them.
  for (int first = 0, end = 0; first < count; first = end) {
    const int geometry = tile.geometry[first];
    for (end = first + 1; end < count && tile.geometry[end] == geometry;) ++end;
    if (geometry < 0) continue;
    resolve(geometry, first, end, rays, scratch, hits);
    scratch->runs[geometry].emplace_back(first, end);
  }
  for (size_t geometry = 0; geometry < geometries_.size(); ++geometry) {
    if (!scratch->runs[geometry].empty()) texture(static_cast<int>(geometry), scratch, hits);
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

void SceneTracer::resolve(int index, int first, int end, const ReflectedRayBatch& rays,
                          TraceScratch* scratch, HitBatch* hits) const {
  const Geometry& g = geometries_[index];
  if (g.kind == kMesh) {
    resolve_mesh(g, first, end, rays, scratch, hits);
    return;
  }
  PlanarConstants c{};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      c.r[3 * row + col] = g.object_from_world_rotation(row, col);
      c.axis[3 * row + col] = g.world_axis[row][col];
    }
    c.t[row] = g.object_from_world_translation[row];
    c.half[row] = g.half_size[row];
  }
  c.box = g.kind == kBox;
  PlanarRun run;
  run.first = first;
  run.count = end - first;
  run.rays = &rays;
  run.tile = &scratch->tile;
  run.hits = hits;
  if (c.box) {
    resolve_planar_box(c, run);
  } else {
    resolve_planar_plane(c, run);
  }
}

void SceneTracer::resolve_mesh(const Geometry& g, int first, int end, const ReflectedRayBatch& rays,
                               TraceScratch* scratch, HitBatch* hits) const {
  TileHits& tile = scratch->tile;
  for (int k = first; k < end; ++k) {
    const RTCRayHit16& packet = scratch->packets[k / 16];
    const int lane = k % 16;
    const Eigen::Vector3d origin(rays.ox[k], rays.oy[k], rays.oz[k]);
    const Eigen::Vector3d direction(rays.dx[k], rays.dy[k], rays.dz[k]);
    const Eigen::Vector3d o =
        g.object_from_world_rotation * origin + g.object_from_world_translation;
    const Eigen::Vector3d d = g.object_from_world_rotation * direction;
    const Eigen::Vector3d normal =
        Eigen::Vector3d(packet.hit.Ng_x[lane], packet.hit.Ng_y[lane], packet.hit.Ng_z[lane])
            .normalized();
    int axis = 2;  // the object axis closest to the normal
    (g.object_from_world_rotation * normal).cwiseAbs().maxCoeff(&axis);
    const double distance = tile.distance[k];
    const Eigen::Vector3d local = o + distance * d;
    int sa = 0, ta = 1;
    face_axes(axis, &sa, &ta);
    tile.s[k] = local[sa] + g.half_size[sa];
    tile.t[k] = local[ta] + g.half_size[ta];
    const Eigen::Vector3d point = origin + distance * direction;
    const Eigen::Vector3d facing = normal.dot(direction) > 0 ? -normal : normal;
    hits->px[k] = point.x();
    hits->py[k] = point.y();
    hits->pz[k] = point.z();
    hits->nx[k] = facing.x();
    hits->ny[k] = facing.y();
    hits->nz[k] = facing.z();
  }
}

void SceneTracer::texture(int index, TraceScratch* scratch, HitBatch* hits) const {
  const Geometry& g = geometries_[index];
  const std::vector<std::pair<int, int>>& runs = scratch->runs[index];
  TileHits& tile = scratch->tile;
  int count = 0;  // the runs' texture coordinates, contiguous (one run: where they are)
  const double *s = tile.s.data() + runs[0].first, *t = tile.t.data() + runs[0].first;
  if (runs.size() == 1) {
    count = runs[0].second - runs[0].first;
  } else {
    for (const auto& [first, end] : runs) {
      std::copy(tile.s.begin() + first, tile.s.begin() + end, tile.s_of.begin() + count);
      std::copy(tile.t.begin() + first, tile.t.begin() + end, tile.t_of.begin() + count);
      count += end - first;
    }
    s = tile.s_of.data();
    t = tile.t_of.data();
  }
  if (g.kind == kBoard) {
    const auto& board = std::get<BoardObject>(scene_.objects[g.object].shape);
    board_reflectance(board.pattern, s, t, count, tile.value.data());
  } else {
    samplers_[g.object].reflectance(s, t, count, tile.value.data());
  }
  const double* value = tile.value.data();
  for (const auto& [first, end] : runs) {
    for (int k = first; k < end; ++k) hits->reflectance[k] = g.albedo * *value++;
  }
}

void SceneTracer::shade(const HitBatch& hits, std::vector<double>* radiance,
                        ShadeScratch* scratch) const {
  const int count = hits.size();
  std::vector<double>& irradiance = scratch->irradiance;
  irradiance.assign(static_cast<size_t>(count), scene_.lighting.ambient);
  const int packet_count = (count + 15) / 16;
  scratch->packets.resize(static_cast<size_t>(packet_count));
  scratch->valid.resize(static_cast<size_t>(packet_count));
  RTCIntersectContext context{};
  rtcInitIntersectContext(&context);
  for (const DirectionalLight& light : scene_.lighting.directional) {
    const Eigen::Vector3f toward = (-light.direction).cast<float>();
    // Packet by packet, so that its 16 hits stay in cache from the cosines to the irradiance.
    for (int first = 0; first < count; first += 16) {
      const int lanes = std::min(16, count - first);
      double cosine[16];
      light_cosines(hits, first, lanes, light.direction, cosine);
      RTCRay16& packet = scratch->packets[first / 16];
      if (light.shadows) {
        int* valid = scratch->valid[first / 16].lane;
        if (fill_shadow_packet(hits, first, lanes, cosine, toward, &packet, valid) > 0) {
          rtcOccluded16(valid, rtc_scene_, &context, &packet);
        }
      }
      add_light(light.intensity, cosine, light.shadows, packet.tfar, lanes,
                irradiance.data() + first);
    }
  }
  radiance->resize(static_cast<size_t>(count));
  hit_radiance(hits.hit.data(), hits.reflectance.data(), irradiance.data(), scene_.background,
               count, radiance->data());
}

}  // namespace omni3d::sim
