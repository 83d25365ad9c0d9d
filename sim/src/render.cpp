// The per-pixel pipeline: camera ray -> analytic mirror hit -> reflected ray -> Embree -> shading,
// n x n stratified samples per pixel with a box filter, tiles in parallel.
#include "omni3d/sim/render.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "omni3d/io/limits.h"
#include "omni3d/sim/reflected_rays.h"
#include "omni3d/sim/texture.h"
#include "tracer.h"

namespace omni3d::sim {

std::string RenderOptions::invalid_reason() const {
  static_assert(limits::kMaxSamplesPerAxis <= 64, "permuted() holds 64 strata");
  if (samples_per_axis < 1 || samples_per_axis > limits::kMaxSamplesPerAxis) {
    return "samples_per_axis must be in [1, " + std::to_string(limits::kMaxSamplesPerAxis) + "]";
  }
  if (threads < 0 || threads > limits::kMaxThreads) {
    return "threads must be in [0, " + std::to_string(limits::kMaxThreads) + "]";
  }
  if (tile_size < 1) return "tile_size must be >= 1";
  if (!(exposure > 0)) return "exposure must be > 0";
  if (!(noise.read_sigma >= 0 && noise.shot_scale >= 0 && noise.blur_sigma_px >= 0)) {
    return "noise parameters must be >= 0";
  }
  if (std::string reason = degradation.invalid_reason(); !reason.empty()) return reason;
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

// Runs work(tile_index, worker) for every tile on `threads` threads (worker in [0, threads)).
// Each tile writes only its own pixels.
template <typename Work>
void for_each_tile(size_t tile_count, int threads, const Work& work) {
  std::atomic<size_t> next{0};
  auto worker = [&](int id) {
    for (size_t i = next++; i < tile_count; i = next++) work(i, id);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& thread : pool) thread.join();
}

// One tile's reflected rays: which pixel each belongs to and whether it stops at the body.
struct TileRays {
  std::vector<TraceRay> rays;
  std::vector<int> pixel;     // index into the tile, row-major
  std::vector<char> to_body;  // the ray ends on the camera body
  std::vector<SurfaceHit> hits;
  std::vector<RTCRayHit> scratch;

  void clear() {
    rays.clear();
    pixel.clear();
    to_body.clear();
  }
  void add(const ReflectedRay& ray, int pixel_index) {
    rays.push_back(ray.ray);
    pixel.push_back(pixel_index);
    to_body.push_back(ray.to_body);
  }
};

// One thread's buffers, reused from tile to tile (no allocation once they have grown).
struct TileWork {
  explicit TileWork(const RenderOptions& options)
      : samples(options.samples_per_axis, options.sampling) {}
  PixelSamples samples;
  ReflectedRayBatch batch;
  std::vector<double> row_u, row_v;  // the pixel centres of one tile row
  TileRays stream, centres;
  std::vector<double> radiance, sum;
  ShadeScratch shade;
};

void render_tile(const SceneTracer& tracer, const ReflectedRays& mirror, const SensorSpec& spec,
                 const Rigid3d& world_from_sensor, const RenderOptions& options, const Tile& tile,
                 TileWork* work, RenderedImage* image) {
  const int n = options.samples_per_axis;
  const int tile_w = tile.x1 - tile.x0;
  TileRays& stream = work->stream;
  stream.clear();
  ReflectedRayBatch& batch = work->batch;
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const int index = (y - tile.y0) * tile_w + (x - tile.x0);
      work->samples.compute(x, y);
      mirror.trace(work->samples.u(), work->samples.v(), n * n, &batch);
      for (int k = 0; k < n * n; ++k) {
        if (batch.valid[k] != 0.0) stream.add(batch.ray(k), index);
      }
    }
  }
  tracer.intersect(stream.rays, &stream.hits, &stream.scratch);
  tracer.shade(stream.hits, &work->radiance, &work->shade);
  std::vector<double>& sum = work->sum;
  sum.assign(static_cast<size_t>(tile_w) * (tile.y1 - tile.y0), 0.0);
  for (size_t i = 0; i < stream.rays.size(); ++i) {
    // In sample order within each pixel, so the sum does not depend on threads.
    sum[stream.pixel[i]] +=
        !stream.hits[i].hit && stream.to_body[i] ? spec.body_radiance : work->radiance[i];
  }
  const double scale = options.exposure / (n * n);
  for (int y = tile.y0; y < tile.y1; ++y) {
    float* row = image->radiance.ptr<float>(y);
    for (int x = tile.x0; x < tile.x1; ++x) {
      row[x] = static_cast<float>(sum[(y - tile.y0) * tile_w + (x - tile.x0)] * scale);
    }
  }
  // Pixel centres: mask, and optionally range and 3D point.
  TileRays& centres = work->centres;
  centres.clear();
  work->row_u.resize(tile_w);
  work->row_v.resize(tile_w);
  for (int x = tile.x0; x < tile.x1; ++x) work->row_u[x - tile.x0] = x;
  for (int y = tile.y0; y < tile.y1; ++y) {
    std::fill(work->row_v.begin(), work->row_v.end(), static_cast<double>(y));
    mirror.trace(work->row_u.data(), work->row_v.data(), tile_w, &batch);
    unsigned char* mask = image->mask.ptr<unsigned char>(y);
    for (int x = tile.x0; x < tile.x1; ++x) {
      const int k = x - tile.x0;
      if (batch.valid[k] == 0.0) continue;
      if (batch.to_body[k] == 0.0) mask[x] = 255;
      if (options.write_range) centres.add(batch.ray(k), (y - tile.y0) * tile_w + k);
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
  const ReflectedRays mirror(spec, world_from_sensor);
  const int w = spec.camera.width, h = spec.camera.height;
  RenderedImage image;
  image.radiance = cv::Mat::zeros(h, w, CV_32F);
  image.mask = cv::Mat::zeros(h, w, CV_8U);
  if (options.write_range) {
    image.range = cv::Mat::zeros(h, w, CV_32F);
    image.points = cv::Mat::zeros(h, w, CV_32FC3);
  }
  const std::vector<Tile> tiles = make_tiles(w, h, options.tile_size, options.regions);
  const int threads = resolved_thread_count(options.threads, "threads");
  std::vector<TileWork> work(static_cast<size_t>(threads), TileWork(options));
  for_each_tile(tiles.size(), threads, [&](size_t i, int worker) {
    render_tile(*tracer_, mirror, spec, world_from_sensor, options, tiles[i], &work[worker],
                &image);
  });
  return image;
}

std::vector<WorldRay> Renderer::reflected_rays(const SensorSpec& spec,
                                               const Rigid3d& world_from_sensor,
                                               const RenderOptions& options) const {
  const ReflectedRays mirror(spec, world_from_sensor);
  PixelSamples samples(options.samples_per_axis, options.sampling);
  TileRays all;
  ReflectedRayBatch batch;
  for (const Tile& tile :
       make_tiles(spec.camera.width, spec.camera.height, options.tile_size, options.regions)) {
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) {
        samples.compute(x, y);
        mirror.trace(samples.u(), samples.v(), samples.count(), &batch);
        for (int k = 0; k < samples.count(); ++k) {
          if (batch.valid[k] != 0.0) all.add(batch.ray(k), 0);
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
