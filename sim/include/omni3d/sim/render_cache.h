#pragma once
// Renders kept in memory for later renders of exactly the same inputs (issue 27): the scenarios
// of one `omni3d run` that trace the same views (slam_chain and slam_facade drive the same front,
// table1_degraded degrades table1_calibration's views) trace them once. What is kept is the
// image before sensor effects (RenderedImage: radiance, mask, range), so renders that differ
// only in noise, seed, blur, degradation or bits share it, and every output keeps its bytes.
//
//   RenderCache cache(1ull << 30);   // at most 1 GiB of images; the least recently used go first
//   RenderCacheUse use{&cache, render_inputs_digest(scene_file, scene, design_file)};
//   render_sequence(scene, design, trajectory, options, out_dir, use);   // traced once per view
//
// The key of an image: `inputs` (the digest of the scene file, every file it names and the design
// file), the sensor's name, the exact bits of world_from_sensor and every render option the
// tracer reads (samples_per_axis, sampling, tile_size, exposure, write_range, regions).
// Thread-safe; an image is stored and returned as a deep copy.
#include <cstddef>
#include <filesystem>
#include <list>
#include <mutex>
#include <string>
#include <unordered_map>

#include "omni3d/sim/render.h"

namespace omni3d::sim {

class RenderCache {
 public:
  explicit RenderCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}

  // renderer.render(sensor.spec, world_from_sensor, options), or the copy kept from an earlier
  // call with the same inputs, sensor name, pose and tracer options.
  RenderedImage render(const Renderer& renderer, const std::string& inputs,
                       const DesignSensor& sensor, const Rigid3d& world_from_sensor,
                       const RenderOptions& options);

  std::size_t hits() const;
  std::size_t misses() const;
  std::size_t bytes() const;  // of the images kept now (at most max_bytes)

 private:
  struct Entry {
    std::string key;
    RenderedImage image;
    std::size_t bytes = 0;
  };
  void store(const std::string& key, const RenderedImage& image);

  const std::size_t max_bytes_;
  mutable std::mutex mutex_;
  std::list<Entry> entries_;  // most recently used first
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
  std::size_t bytes_ = 0, hits_ = 0, misses_ = 0;
};

// What a scene and a design are made of: FNV-1a 64 digests of the contents of the scene file, of
// every file it names (image textures, OBJ meshes) and of the design file, with their sizes.
std::string render_inputs_digest(const std::filesystem::path& scene_file, const Scene& scene,
                                 const std::filesystem::path& design_file);

}  // namespace omni3d::sim
