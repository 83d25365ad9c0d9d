#pragma once
// The scene prepared for Embree queries: every object's triangles in world coordinates in one
// Embree scene, plus what shading needs to go from a hit back to the object (its pose, kind, the
// face). Embree is wrapped here once: the device (with an error callback that throws) and the
// scene are RAII-owned; each query makes its own intersect context. Thread-safe after
// construction. Internal to omni3d_sim (the only place Embree is included).
#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <memory>
#include <utility>
#include <vector>

#include "omni3d/sim/reflected_rays.h"
#include "omni3d/sim/render.h"
#include "omni3d/sim/scene.h"
#include "omni3d/sim/texture.h"

namespace omni3d::sim {

using TraceRay = WorldRay;  // world frame, double precision

// The closest hits of a batch of rays, structure of arrays (the loops over them vectorise).
struct HitBatch {
  void resize(int count);
  int size() const { return static_cast<int>(hit.size()); }

  std::vector<double> hit;          // 1 when the ray hit the scene, else 0 (doubles: vectorises)
  std::vector<double> px, py, pz;   // the hit, world, recomputed in double
  std::vector<double> nx, ny, nz;   // unit world normal, facing the ray's origin
  std::vector<double> reflectance;  // albedo * texture at the hit
};

// Embree's answers for a batch, contiguous, and the texture coordinates of the hits.
struct TileHits {
  void resize(int count);

  std::vector<int> geometry;       // Embree's geomID of the hit, -1 for none
  std::vector<double> distance;    // Embree's, in float
  std::vector<double> face;        // Embree's primID / 2 (a box's face; doubles: vectorises)
  std::vector<double> s, t;        // texture coordinates, resolved in double
  std::vector<double> s_of, t_of;  // one geometry's (gathered), room for count
  std::vector<double> value;       // its texture there
};

// A valid mask of a packet of 16 rays (-1 active, 0 not), aligned as rtcIntersect16 needs.
struct alignas(64) PacketMask16 {
  int lane[16];
};

// Buffers of intersect(), reused across calls (no allocation once they have grown).
struct TraceScratch {
  std::vector<RTCRayHit16> packets;  // the batch's rays, 16 to a packet, filled in place
  std::vector<PacketMask16> valid;   // which lanes hold a ray
  // Per geometry: the runs [first, end) of consecutive rays of the batch that hit it.
  std::vector<std::vector<std::pair<int, int>>> runs;
  TileHits tile;
};

// Buffers of shade(), reused across calls.
struct ShadeScratch {
  std::vector<double> irradiance;
  std::vector<RTCRay16> packets;  // shadow rays, lane k of packet p for hit 16 p + k
  std::vector<PacketMask16> valid;
};

class SceneTracer {
 public:
  explicit SceneTracer(const Scene& scene);
  ~SceneTracer();
  SceneTracer(const SceneTracer&) = delete;
  SceneTracer& operator=(const SceneTracer&) = delete;

  // Closest hits of a batch of rays (rays with valid[k] == 0 get no hit): the rays go from the
  // batch's arrays straight into packets of 16 for rtcIntersect16 (coherent context); each run
  // of consecutive rays on one object is recomputed in double at once, and each object's
  // texture is evaluated over all its hits at once.
  void intersect(const ReflectedRayBatch& rays, HitBatch* hits, TraceScratch* scratch) const;
  // The Embree part alone: fills scratch->packets from the batch and runs rtcIntersect16.
  void intersect_packets(const ReflectedRayBatch& rays, TraceScratch* scratch) const;
  // The Embree part of a stream of rays[begin, end) (rtcIntersect1M): the bare-traversal
  // benchmark's baseline.
  void intersect_raw(const std::vector<TraceRay>& rays, size_t begin, size_t end,
                     std::vector<RTCRayHit>* scratch) const;
  // Which rays are blocked before their max_distance (rtcOccluded1M).
  void occluded(const std::vector<TraceRay>& rays, std::vector<char>* blocked,
                std::vector<RTCRay>* scratch) const;
  // Radiance of every hit toward its viewer under the scene's lights; the shadow rays of lights
  // that cast shadows go in packets of 16 (rtcOccluded16), lane for lane with the hits. Misses
  // get the background.
  void shade(const HitBatch& hits, std::vector<double>* radiance, ShadeScratch* scratch) const;

  const Scene& scene() const { return scene_; }

 private:
  // Everything resolve() needs of one Embree geometry (= one scene object), precomputed.
  struct Geometry {
    int object = -1;  // index in scene.objects
    int kind = 0;     // index into the Shape variant (kQuad, kBox, kMesh, kBoard in tracer.cpp)
    Eigen::Matrix3d object_from_world_rotation;
    Eigen::Vector3d object_from_world_translation;
    Eigen::Matrix3d world_from_object_rotation;
    Eigen::Vector3d half_size = Eigen::Vector3d::Zero();  // quad: (x, y, 0); box: its size / 2
    Eigen::Vector3d world_axis[3];  // unit world directions of the object's axes (face normals)
    double albedo = 1.0;
  };
  void add_triangles(int object, const std::vector<Eigen::Vector3d>& vertices,
                     const std::vector<Eigen::Matrix<unsigned, 3, 1>>& triangles);
  // The hits of rays [first, end) of the batch, all on geometry `g`: in double on the exact
  // surface (meshes: Embree's normal), into `hits` and scratch->tile's s, t.
  void resolve(int g, int first, int end, const ReflectedRayBatch& rays, TraceScratch* scratch,
               HitBatch* hits) const;
  // resolve() of a mesh's hits, one by one.
  void resolve_mesh(const Geometry& g, int first, int end, const ReflectedRayBatch& rays,
                    TraceScratch* scratch, HitBatch* hits) const;
  // The reflectance of geometry g's hits (scratch->runs[g]): its texture over them at once.
  void texture(int g, TraceScratch* scratch, HitBatch* hits) const;

  const Scene& scene_;
  RTCDevice device_ = nullptr;
  RTCScene rtc_scene_ = nullptr;
  std::vector<Geometry> geometries_;      // by geomID
  std::vector<TextureSampler> samplers_;  // by object
};

}  // namespace omni3d::sim
