#pragma once
// The POV-Ray 3.7 export of a scene as one sensor of the rig sees it at one frame: a
// self-contained .pov (plus texture images and a .ini) that POV-Ray renders into the same image
// as our renderer (pov_geometry.h has the conventions; povray_runner.h runs it).
//
// What is exported, and how:
//   - the camera at its place (nominal F' or displaced / tilted), pixel centres as ours;
//   - the mirror quadric (perfect reflection, clipped at the rim), the blocker, the camera body;
//   - boards as exact polygons (dark squares, and the light squares plus margin as one polygon
//     with the dark squares as holes): no pattern tolerance, the edges are where ours are;
//   - quads and boxes as polygons; constant textures as pigments, every other texture (noise,
//     bricks, poster, image) as an image map that our own TextureSampler renders at
//     `texels_per_metre` (at most `max_texture_size` texels a side; the .pov states it);
//   - meshes as POV-Ray meshes, constant textures only;
//   - lighting: ambient and directional (parallel) lights, diffuse only: POV-Ray's
//     pigment * (ambient * ambient_light + diffuse * sum(light * cos)) with ambient_light 1,
//     diffuse 1, no specular / phong / radiosity / attenuation, assumed_gamma 1: exactly our
//     reflectance * (ambient + sum(intensity * cos)); shadows where the light asks for them;
//   - scene objects are `no_image`: the camera sees only the mirror, as in our renderer.
// Anything else is an InputError naming the object and why: lens distortion (k1, k2), textured
// meshes.
//
//   PovExportOptions options;
//   PovExporter exporter(scene, options);
//   exporter.write_textures(out_dir);                   // once, shared by sensors and frames
//   write_file_atomic(out_dir / "f0_low.pov",
//                     exporter.sensor_scene(design.sensors[0], world_from_rig, "frame 0, low"));
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "omni3d/model/rigid3.h"
#include "omni3d/sim/design.h"
#include "omni3d/sim/scene.h"

namespace omni3d::sim {

struct PovExportOptions {
  double units_per_metre = 1000.0;   // POV-Ray units per metre (millimetres, see PovWriter)
  double texels_per_metre = 2000.0;  // image-map resolution of procedural textures
  int max_texture_size = 4096;       // at most this many texels along a side (coarser if larger)
  double exposure = 1.0;             // as RenderOptions::exposure: scales every radiance
  int samples_per_axis = 4;          // anti-aliasing depth written to the .ini files

  std::string invalid_reason() const;
};

// Throws InputError for a scene or sensor feature that has no POV-Ray equivalent, and for image
// maps of more than limits::kMaxPovTextureTexels texels together (before any is sampled).
class PovExporter {
 public:
  PovExporter(const Scene& scene, PovExportOptions options);

  // The texels of all the image maps, and the bytes of their PNGs at most (uncompressed).
  std::int64_t texture_texels() const;
  std::uintmax_t texture_bytes() const { return 2 * static_cast<std::uintmax_t>(texture_texels()); }

  // The image maps of the non-constant textures, as 16-bit linear PNGs in `dir` (POV-Ray's file
  // security lets a scene read only its own folder). Returns their file names.
  std::vector<std::string> write_textures(const std::filesystem::path& dir) const;
  // The whole .pov text for one sensor of the rig at world_from_rig.
  std::string sensor_scene(const DesignSensor& sensor, const Rigid3d& world_from_rig,
                           const std::string& title) const;
  // A .ini that renders `pov_name` as the sensor's image with POV-Ray's own anti-aliasing
  // (Sampling_Method 1, threshold 0, depth n, no jitter), linear EXR output.
  std::string ini_file(const DesignSensor& sensor, const std::string& pov_name) const;

 private:
  struct TextureMap {       // one image map: a face of an object
    std::string file;       // file name in the export folder
    double extent_s = 0.0;  // metres covered along s
    double extent_t = 0.0;  // metres covered along t
    int width = 0, height = 0;
  };
  std::string object_text(size_t index) const;
  std::string board_text(const SceneObject& object, const BoardObject& board) const;
  std::string face_pigment(size_t object, int face, const Material& material) const;
  std::string lights_text(double scene_extent) const;
  void plan_textures();

  const Scene& scene_;
  PovExportOptions options_;
  std::map<std::pair<size_t, int>, TextureMap> textures_;  // (object, face) -> image map
};

// The scene's extent: the largest distance of any object's vertex from the world origin (for
// placing parallel lights beyond everything).
double scene_extent(const Scene& scene);

}  // namespace omni3d::sim
