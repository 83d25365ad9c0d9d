#include "omni3d/sim/render_cache.h"

#include <cstdio>
#include <cstring>
#include <fstream>

#include "omni3d/io/error.h"

namespace omni3d::sim {
namespace fs = std::filesystem;

namespace {

std::string hex64(std::uint64_t v) {
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(v));
  return out;
}

// "<FNV-1a 64 of the file's bytes>:<size>".
std::string file_digest(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "cannot read the file");
  std::uint64_t h = 0xcbf29ce484222325ULL;
  std::uintmax_t size = 0;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) {
      h = (h ^ static_cast<unsigned char>(buffer[i])) * 0x100000001b3ULL;
    }
    size += static_cast<std::uintmax_t>(n);
  }
  return hex64(h) + ":" + std::to_string(size);
}

void append_bits(double v, std::string* key) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  *key += hex64(bits);
  *key += ' ';
}

// Everything the tracer's output depends on beyond the scene and the rig (render.cpp reads no
// other field of RenderOptions; threads do not change the bytes).
std::string image_key(const std::string& inputs, const DesignSensor& sensor,
                      const Rigid3d& world_from_sensor, const RenderOptions& options) {
  std::string key = inputs + "|" + sensor.name + "|";
  const Eigen::Quaterniond& q = world_from_sensor.rotation;
  for (const double v : {q.w(), q.x(), q.y(), q.z()}) append_bits(v, &key);
  for (int i = 0; i < 3; ++i) append_bits(world_from_sensor.translation[i], &key);
  append_bits(options.exposure, &key);
  key += "|" + std::to_string(options.samples_per_axis) + " " +
         std::to_string(static_cast<int>(options.sampling)) + " " +
         std::to_string(options.tile_size) + " " + (options.write_range ? "range" : "-");
  for (const cv::Rect& r : options.regions) {
    key += " " + std::to_string(r.x) + "," + std::to_string(r.y) + "," + std::to_string(r.width) +
           "," + std::to_string(r.height);
  }
  return key;
}

RenderedImage deep_copy(const RenderedImage& image) {
  return {image.radiance.clone(), image.mask.clone(), image.range.clone(), image.points.clone()};
}

std::size_t image_bytes(const RenderedImage& image) {
  std::size_t bytes = 0;
  for (const cv::Mat* m : {&image.radiance, &image.mask, &image.range, &image.points}) {
    bytes += m->total() * m->elemSize();
  }
  return bytes;
}

}  // namespace

RenderedImage RenderCache::render(const Renderer& renderer, const std::string& inputs,
                                  const DesignSensor& sensor, const Rigid3d& world_from_sensor,
                                  const RenderOptions& options) {
  const std::string key = image_key(inputs, sensor, world_from_sensor, options);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = index_.find(key);
    if (found != index_.end()) {
      ++hits_;
      entries_.splice(entries_.begin(), entries_, found->second);
      return deep_copy(found->second->image);
    }
    ++misses_;
  }
  RenderedImage image = renderer.render(sensor.spec, world_from_sensor, options);
  store(key, image);
  return image;
}

void RenderCache::store(const std::string& key, const RenderedImage& image) {
  const std::size_t bytes = image_bytes(image);
  if (bytes > max_bytes_) return;
  RenderedImage copy = deep_copy(image);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (index_.count(key) != 0) return;  // another thread traced it meanwhile
  while (bytes_ + bytes > max_bytes_) {
    bytes_ -= entries_.back().bytes;
    index_.erase(entries_.back().key);
    entries_.pop_back();
  }
  entries_.push_front({key, std::move(copy), bytes});
  index_[key] = entries_.begin();
  bytes_ += bytes;
}

std::size_t RenderCache::hits() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

std::size_t RenderCache::misses() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return misses_;
}

std::size_t RenderCache::bytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

std::string render_inputs_digest(const fs::path& scene_file, const Scene& scene,
                                 const fs::path& design_file) {
  std::string digest = "scene " + file_digest(scene_file);
  for (const SceneObject& object : scene.objects) {
    if (const auto* mesh = std::get_if<MeshObject>(&object.shape)) {
      digest += " mesh " + file_digest(mesh->file);
    }
    const Material* material = nullptr;
    if (const auto* quad = std::get_if<QuadObject>(&object.shape)) material = &quad->material;
    if (const auto* box = std::get_if<BoxObject>(&object.shape)) material = &box->material;
    if (const auto* mesh = std::get_if<MeshObject>(&object.shape)) material = &mesh->material;
    if (material == nullptr) continue;
    if (const auto* image = std::get_if<ImageTexture>(&material->texture)) {
      digest += " texture " + file_digest(image->file);
    }
  }
  return digest + " rig " + file_digest(design_file);
}

}  // namespace omni3d::sim
