// The per-pixel pipeline: camera ray -> analytic mirror hit -> reflected ray -> Embree -> shading,
// n x n stratified samples per pixel with a box filter, tiles in parallel.
#include "omni3d/sim/render.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "omni3d/sim/texture.h"
#include "tracer.h"

namespace omni3d::sim {

std::string RenderOptions::invalid_reason() const {
  if (samples_per_axis < 1 || samples_per_axis > 64) return "samples_per_axis must be in [1, 64]";
  if (threads < 0) return "threads must be >= 0";
  if (tile_size < 1) return "tile_size must be >= 1";
  if (!(exposure > 0)) return "exposure must be > 0";
  if (!(noise.read_sigma >= 0 && noise.shot_scale >= 0 && noise.blur_sigma_px >= 0)) {
    return "noise parameters must be >= 0";
  }
  return "";
}

namespace {

// The k-th element of a hashed permutation of 0 .. n-1 (a Fisher-Yates shuffle by `seed`).
int permuted(int k, int n, std::uint64_t seed) {
  int order[64] = {};
  for (int i = 0; i < n; ++i) order[i] = i;
  for (int i = n - 1; i > 0; --i) {
    const int j = static_cast<int>(hash_uniform(seed, i, 0) * (i + 1));
    std::swap(order[i], order[j]);
  }
  return order[k];
}

}  // namespace

Eigen::Vector2d pixel_sample(int x, int y, int a, int b, int n, PixelSampling sampling) {
  if (sampling == PixelSampling::kGrid) {
    return Eigen::Vector2d(x + (a + 0.5) / n - 0.5, y + (b + 0.5) / n - 0.5);
  }
  // Multi-jittered (Chiu, Shirley, Wang 1994): stratum (a, b) holds one sample whose sub-stratum
  // along x is a per-column permutation and along y a per-row permutation, plus a jitter.
  const std::uint64_t pixel =
      mix64((static_cast<std::uint64_t>(y) << 32) ^ static_cast<std::uint64_t>(x));
  const int sub_x = permuted(b, n, pixel ^ mix64(2 * a + 1));
  const int sub_y = permuted(a, n, pixel ^ mix64(2 * b + 2));
  const double jx = hash_uniform(pixel, a, b), jy = hash_uniform(pixel, b + 1000, a);
  return Eigen::Vector2d(x + (a + (sub_x + jx) / n) / n - 0.5,
                         y + (b + (sub_y + jy) / n) / n - 0.5);
}

namespace {

// Distance along a ray (sensor frame) to the camera body disc, or infinity when it misses.
double body_distance(const SensorSpec& spec, const Eigen::Vector3d& camera_centre,
                     const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  if (spec.camera_body_radius <= 0 || std::abs(direction.z()) < 1e-15) return INFINITY;
  const double t = (camera_centre.z() - origin.z()) / direction.z();
  if (!(t > 0)) return INFINITY;
  const Eigen::Vector3d p = origin + t * direction;
  const double r = std::hypot(p.x() - camera_centre.x(), p.y() - camera_centre.y());
  return r <= spec.camera_body_radius ? t : INFINITY;
}

struct Tile {
  int x0, y0, x1, y1;
};

std::vector<Tile> make_tiles(int width, int height, int size,
                             const std::vector<cv::Rect>& regions) {
  std::vector<Tile> tiles;
  for (int y = 0; y < height; y += size) {
    for (int x = 0; x < width; x += size) {
      const Tile tile{x, y, std::min(x + size, width), std::min(y + size, height)};
      const cv::Rect rect(tile.x0, tile.y0, tile.x1 - tile.x0, tile.y1 - tile.y0);
      bool wanted = regions.empty();
      for (const cv::Rect& region : regions) wanted = wanted || (rect & region).area() > 0;
      if (wanted) tiles.push_back(tile);
    }
  }
  return tiles;
}

int thread_count(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

// Runs work(tile_index) for every tile on `threads` threads. Each tile writes only its own pixels.
template <typename Work>
void for_each_tile(size_t tile_count, int threads, const Work& work) {
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (size_t i = next++; i < tile_count; i = next++) work(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
}

// One tile's reflected rays: which pixel each belongs to and whether it stops at the body.
struct TileRays {
  std::vector<TraceRay> rays;
  std::vector<int> pixel;     // index into the tile, row-major
  std::vector<char> to_body;  // the ray ends on the camera body
  std::vector<SurfaceHit> hits;
  std::vector<RTCRayHit> scratch;
};

// Appends the world-frame reflected ray of `pixel` (sensor image coordinates); false if the pixel
// does not see the mirror.
bool add_reflected_ray(const CatadioptricSensor& sensor, const SensorSpec& spec,
                       const Rigid3d& world_from_sensor, const Eigen::Vector2d& pixel,
                       int pixel_index, TileRays* out) {
  const auto hit = sensor.pixel_to_reflected_ray(pixel);
  if (!hit) return false;
  const double body = body_distance(spec, sensor.camera_centre(), hit->point, hit->reflected);
  TraceRay ray;
  ray.origin = world_from_sensor * hit->point;
  ray.direction = world_from_sensor.rotation * hit->reflected;
  ray.max_distance = std::isfinite(body) ? body : 1e30;
  out->rays.push_back(ray);
  out->pixel.push_back(pixel_index);
  out->to_body.push_back(std::isfinite(body));
  return true;
}

void render_tile(const SceneTracer& tracer, const CatadioptricSensor& sensor,
                 const SensorSpec& spec, const Rigid3d& world_from_sensor,
                 const RenderOptions& options, const Tile& tile, RenderedImage* image) {
  const int n = options.samples_per_axis;
  const int tile_w = tile.x1 - tile.x0;
  TileRays stream;
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const int index = (y - tile.y0) * tile_w + (x - tile.x0);
      for (int b = 0; b < n; ++b) {
        for (int a = 0; a < n; ++a) {
          add_reflected_ray(sensor, spec, world_from_sensor,
                            pixel_sample(x, y, a, b, n, options.sampling), index, &stream);
        }
      }
    }
  }
  tracer.intersect(stream.rays, &stream.hits, &stream.scratch);
  std::vector<double> radiance;
  tracer.shade(stream.hits, &radiance);
  std::vector<double> sum(static_cast<size_t>(tile_w) * (tile.y1 - tile.y0), 0.0);
  for (size_t i = 0; i < stream.rays.size(); ++i) {
    // In sample order within each pixel, so the sum does not depend on threads.
    sum[stream.pixel[i]] +=
        !stream.hits[i].hit && stream.to_body[i] ? spec.body_radiance : radiance[i];
  }
  const double scale = options.exposure / (n * n);
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      image->radiance.at<float>(y, x) =
          static_cast<float>(sum[(y - tile.y0) * tile_w + (x - tile.x0)] * scale);
    }
  }
  // Pixel centres: mask, and optionally range and 3D point.
  TileRays centres;
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const int index = (y - tile.y0) * tile_w + (x - tile.x0);
      if (add_reflected_ray(sensor, spec, world_from_sensor, Eigen::Vector2d(x, y), index,
                            &centres) &&
          !centres.to_body.back()) {
        image->mask.at<unsigned char>(y, x) = 255;
      }
    }
  }
  if (!options.write_range) return;
  tracer.intersect(centres.rays, &centres.hits, &centres.scratch);
  const Rigid3d sensor_from_world = world_from_sensor.inverse();
  for (size_t i = 0; i < centres.rays.size(); ++i) {
    if (!centres.hits[i].hit) continue;
    const int x = tile.x0 + centres.pixel[i] % tile_w, y = tile.y0 + centres.pixel[i] / tile_w;
    const Eigen::Vector3d p = sensor_from_world * centres.hits[i].point;
    image->range.at<float>(y, x) = static_cast<float>(p.norm());
    image->points.at<cv::Vec3f>(y, x) =
        cv::Vec3f(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
  }
}

}  // namespace

Renderer::Renderer(const Scene& scene)
    : scene_(scene), tracer_(std::make_unique<SceneTracer>(scene)) {}

Renderer::~Renderer() = default;

RenderedImage Renderer::render(const SensorSpec& spec, const Rigid3d& world_from_sensor,
                               const RenderOptions& options) const {
  if (std::string reason = options.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("RenderOptions: " + reason);
  }
  if (std::string reason = spec.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("SensorSpec: " + reason);
  }
  const CatadioptricSensor sensor = spec.make_sensor();
  const int w = spec.camera.width, h = spec.camera.height;
  RenderedImage image;
  image.radiance = cv::Mat::zeros(h, w, CV_32F);
  image.mask = cv::Mat::zeros(h, w, CV_8U);
  if (options.write_range) {
    image.range = cv::Mat::zeros(h, w, CV_32F);
    image.points = cv::Mat::zeros(h, w, CV_32FC3);
  }
  const std::vector<Tile> tiles = make_tiles(w, h, options.tile_size, options.regions);
  for_each_tile(tiles.size(), thread_count(options.threads), [&](size_t i) {
    render_tile(*tracer_, sensor, spec, world_from_sensor, options, tiles[i], &image);
  });
  return image;
}

std::vector<WorldRay> Renderer::reflected_rays(const SensorSpec& spec,
                                               const Rigid3d& world_from_sensor,
                                               const RenderOptions& options) const {
  const CatadioptricSensor sensor = spec.make_sensor();
  const int n = options.samples_per_axis;
  TileRays all;
  for (const Tile& tile :
       make_tiles(spec.camera.width, spec.camera.height, options.tile_size, options.regions)) {
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) {
        for (int b = 0; b < n; ++b) {
          for (int a = 0; a < n; ++a) {
            add_reflected_ray(sensor, spec, world_from_sensor,
                              pixel_sample(x, y, a, b, n, options.sampling), 0, &all);
          }
        }
      }
    }
  }
  return all.rays;
}

size_t Renderer::trace_only(const std::vector<WorldRay>& rays, size_t stream_size) const {
  std::vector<RTCRayHit> scratch;
  size_t hits = 0;
  for (size_t begin = 0; begin < rays.size(); begin += stream_size) {
    const size_t end = std::min(rays.size(), begin + stream_size);
    tracer_->intersect_raw(rays, begin, end, &scratch);
    for (const RTCRayHit& rh : scratch) hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  }
  return hits;
}

bool Renderer::occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  const Eigen::Vector3d d = to - from;
  const double length = d.norm();
  // Ends excluded: a corner lies on its own board.
  const double kEnd = 1e-4;
  if (length <= 2 * kEnd) return false;
  std::vector<TraceRay> ray(1);
  ray[0].origin = from + kEnd * d / length;
  ray[0].direction = d / length;
  ray[0].max_distance = length - 2 * kEnd;
  std::vector<char> blocked;
  std::vector<RTCRay> scratch;
  tracer_->occluded(ray, &blocked, &scratch);
  return blocked[0] != 0;
}

}  // namespace omni3d::sim
