#pragma once
// The scene prepared for Embree queries: every object's triangles in world coordinates in one
// Embree scene, plus what shading needs to go from a hit back to the object (its pose, kind, the
// face). Embree is wrapped here once: the device (with an error callback that throws) and the
// scene are RAII-owned; each query makes its own intersect context. Thread-safe after
// construction. Internal to omni3d_sim (the only place Embree is included).
#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "omni3d/sim/render.h"
#include "omni3d/sim/scene.h"
#include "omni3d/sim/texture.h"

namespace omni3d::sim {

using TraceRay = WorldRay;  // world frame, double precision

// What a ray hit.
struct SurfaceHit {
  bool hit = false;
  double distance = 0.0;                             // along the ray
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // world, recomputed in double
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // world, unit, facing the ray's origin
  double reflectance = 0.0;                          // albedo * texture at the hit
};

// Buffers of shade(), reused across calls.
struct ShadeScratch {
  std::vector<double> irradiance;
  std::vector<TraceRay> shadow_rays;
  std::vector<size_t> shadow_hit;
  std::vector<char> blocked;
  std::vector<RTCRay> rays;
};

class SceneTracer {
 public:
  explicit SceneTracer(const Scene& scene);
  ~SceneTracer();
  SceneTracer(const SceneTracer&) = delete;
  SceneTracer& operator=(const SceneTracer&) = delete;

  // Closest hits of a stream of rays (rtcIntersect1M with a coherent context). `scratch` is the
  // caller's buffer, reused across calls.
  void intersect(const std::vector<TraceRay>& rays, std::vector<SurfaceHit>* hits,
                 std::vector<RTCRayHit>* scratch) const;
  // The Embree part alone: fills `scratch` from rays[begin, end) and runs rtcIntersect1M.
  void intersect_raw(const std::vector<TraceRay>& rays, size_t begin, size_t end,
                     std::vector<RTCRayHit>* scratch) const;
  // Which rays are blocked before their max_distance (rtcOccluded1M).
  void occluded(const std::vector<TraceRay>& rays, std::vector<char>* blocked,
                std::vector<RTCRay>* scratch) const;
  // Radiance of every hit toward its viewer under the scene's lights; the shadow rays of lights
  // that cast shadows are traced as one stream per light. Misses get the background.
  void shade(const std::vector<SurfaceHit>& hits, std::vector<double>* radiance,
             ShadeScratch* scratch) const;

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
  SurfaceHit resolve(const TraceRay& ray, const RTCRayHit& rayhit) const;

  const Scene& scene_;
  RTCDevice device_ = nullptr;
  RTCScene rtc_scene_ = nullptr;
  std::vector<Geometry> geometries_;      // by geomID
  std::vector<TextureSampler> samplers_;  // by object
};

}  // namespace omni3d::sim
