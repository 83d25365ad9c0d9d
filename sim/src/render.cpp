// The per-pixel pipeline: camera ray -> analytic mirror hit -> reflected ray -> Embree -> shading,
// n x n stratified samples per pixel with a box filter, tiles in parallel.
#include "omni3d/sim/render.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "omni3d/io/enum_names.h"
#include "omni3d/io/limits.h"
#include "omni3d/sim/reflected_rays.h"
#include "omni3d/sim/texture.h"
#include "target_clones.h"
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
  if (!(noise.blur_sigma_px <= limits::kMaxBlurSigmaPx)) {
    return "blur_sigma_px must be at most " + std::to_string(int(limits::kMaxBlurSigmaPx)) + " px";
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

// Each sample's share of its pixel's sum: its radiance, the camera body's where its ray ends
// on the body without hitting the scene, and 0 where it sees no mirror. Adding 0 instead of
// skipping the sample changes no bits: a sum that starts at +0 is never -0 (x + -x is +0). A
// branch-free loop (AVX-512, AVX2 and baseline clones: selects only, no arithmetic).
OMNI3D_TARGET_CLONES void sample_values(const double* __restrict valid,
                                        const double* __restrict hit,
                                        const double* __restrict to_body,
                                        const double* __restrict radiance, double body_radiance,
                                        int count, double* __restrict out) {
  for (int k = 0; k < count; ++k) {
    const double seen = hit[k] == 0.0 && to_body[k] != 0.0 ? body_radiance : radiance[k];
    out[k] = valid[k] != 0.0 ? seen : 0.0;
  }
}

// One thread's buffers, reused from tile to tile (no allocation once they have grown).
struct TileWork {
  explicit TileWork(const RenderOptions& options)
      : samples(options.samples_per_axis, options.sampling) {}
  PixelSamples samples;
  // The samples and the pixel centres apart, so that no buffer changes size (and is filled
  // anew) from one to the other: pixel by pixel, row-major.
  std::vector<double> u, v, centre_u, centre_v;
  ReflectedRayBatch batch, centres;
  HitBatch hits, centre_hits;
  TraceScratch trace, centre_trace;
  std::vector<double> radiance, values;
  ShadeScratch shade;
};

// Radiance of every pixel of the tile: its n x n samples traced as one batch (the mirror front
// end, Embree packets, textures per object, shadow packets), then the box filter.
void render_tile_radiance(const SceneTracer& tracer, const ReflectedRays& mirror,
                          const SensorSpec& spec, const RenderOptions& options, const Tile& tile,
                          TileWork* work, RenderedImage* image) {
  const int n2 = options.samples_per_axis * options.samples_per_axis;
  const int tile_w = tile.x1 - tile.x0;
  const auto count = static_cast<size_t>(tile_w) * (tile.y1 - tile.y0) * n2;
  work->u.resize(count);
  work->v.resize(count);
  work->samples.compute(tile.x0, tile.y0, tile.x1, tile.y1, work->u.data(), work->v.data());
  const ReflectedRayBatch& batch = work->batch;
  mirror.trace(work->u.data(), work->v.data(), static_cast<int>(count), &work->batch);
  // A tile outside the mirror's image (a quarter of them with the shipped sensor) has nothing
  // to trace.
  std::vector<double>& values = work->values;
  values.resize(count);
  if (std::any_of(batch.valid.begin(), batch.valid.end(), [](double v) { return v != 0.0; })) {
    tracer.intersect(batch, &work->hits, &work->trace);
    tracer.shade(work->hits, &work->radiance, &work->shade);
    sample_values(batch.valid.data(), work->hits.hit.data(), batch.to_body.data(),
                  work->radiance.data(), spec.body_radiance, static_cast<int>(count),
                  values.data());
  } else {
    std::fill(values.begin(), values.end(), 0.0);
  }
  const double scale = options.exposure / n2;
  for (int y = tile.y0, index = 0; y < tile.y1; ++y) {
    float* row = image->radiance.ptr<float>(y);
    for (int x = tile.x0; x < tile.x1; ++x) {
      double sum = 0.0;  // in sample order, so the sum does not depend on threads
      for (int k = 0; k < n2; ++k, ++index) sum += values[index];
      row[x] = static_cast<float>(sum * scale);
    }
  }
}

// The pixel centres of the tile: the mask, and optionally the range and 3D point.
void render_tile_centres(const SceneTracer& tracer, const ReflectedRays& mirror,
                         const Rigid3d& world_from_sensor, const RenderOptions& options,
                         const Tile& tile, TileWork* work, RenderedImage* image) {
  const int tile_w = tile.x1 - tile.x0;
  const auto count = static_cast<size_t>(tile_w) * (tile.y1 - tile.y0);
  work->centre_u.resize(count);
  work->centre_v.resize(count);
  for (int y = tile.y0, index = 0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x, ++index) {
      work->centre_u[index] = x;
      work->centre_v[index] = y;
    }
  }
  const ReflectedRayBatch& batch = work->centres;
  mirror.trace(work->centre_u.data(), work->centre_v.data(), static_cast<int>(count),
               &work->centres);
  for (int y = tile.y0, index = 0; y < tile.y1; ++y) {
    unsigned char* mask = image->mask.ptr<unsigned char>(y);
    for (int x = tile.x0; x < tile.x1; ++x, ++index) {
      if (batch.valid[index] != 0.0 && batch.to_body[index] == 0.0) mask[x] = 255;
    }
  }
  if (!options.write_range) return;
  HitBatch& hits = work->centre_hits;
  tracer.intersect(batch, &hits, &work->centre_trace);
  const Rigid3d sensor_from_world = world_from_sensor.inverse();
  for (size_t i = 0; i < count; ++i) {
    if (hits.hit[i] == 0.0) continue;
    const int x = tile.x0 + static_cast<int>(i) % tile_w,
              y = tile.y0 + static_cast<int>(i) / tile_w;
    const Eigen::Vector3d p =
        sensor_from_world * Eigen::Vector3d(hits.px[i], hits.py[i], hits.pz[i]);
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
    // A tile none of whose samples (within half a pixel of its pixels' centres) can see the
    // mirror stays as it is: no radiance, outside the mask, no range.
    const Tile& tile = tiles[i];
    const double kHalf = 0.5 + 1e-6;
    if (!mirror.may_see_mirror(tile.x0 - kHalf, tile.y0 - kHalf, tile.x1 - 1 + kHalf,
                               tile.y1 - 1 + kHalf)) {
      return;
    }
    render_tile_radiance(*tracer_, mirror, spec, options, tiles[i], &work[worker], &image);
    render_tile_centres(*tracer_, mirror, world_from_sensor, options, tiles[i], &work[worker],
                        &image);
  });
  return image;
}

std::vector<WorldRay> Renderer::reflected_rays(const SensorSpec& spec,
                                               const Rigid3d& world_from_sensor,
                                               const RenderOptions& options) const {
  const ReflectedRays mirror(spec, world_from_sensor);
  PixelSamples samples(options.samples_per_axis, options.sampling);
  std::vector<WorldRay> all;
  ReflectedRayBatch batch;
  for (const Tile& tile :
       make_tiles(spec.camera.width, spec.camera.height, options.tile_size, options.regions)) {
    for (int y = tile.y0; y < tile.y1; ++y) {
      for (int x = tile.x0; x < tile.x1; ++x) {
        samples.compute(x, y);
        mirror.trace(samples.u(), samples.v(), samples.count(), &batch);
        for (int k = 0; k < samples.count(); ++k) {
          if (batch.valid[k] != 0.0) all.push_back(batch.ray(k).ray);
        }
      }
    }
  }
  return all;
}

size_t Renderer::trace_only(const std::vector<WorldRay>& rays, size_t stream_size,
                            bool packets) const {
  std::vector<RTCRayHit> stream;
  ReflectedRayBatch batch;
  TraceScratch scratch;
  size_t hits = 0;
  for (size_t begin = 0; begin < rays.size(); begin += stream_size) {
    const size_t end = std::min(rays.size(), begin + stream_size);
    if (!packets) {
      tracer_->intersect_raw(rays, begin, end, &stream);
      for (const RTCRayHit& rh : stream) hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      continue;
    }
    batch.resize(static_cast<int>(end - begin));
    for (size_t i = begin; i < end; ++i) {
      const WorldRay& ray = rays[i];
      const size_t k = i - begin;
      batch.valid[k] = 1.0;
      batch.ox[k] = ray.origin.x();
      batch.oy[k] = ray.origin.y();
      batch.oz[k] = ray.origin.z();
      batch.dx[k] = ray.direction.x();
      batch.dy[k] = ray.direction.y();
      batch.dz[k] = ray.direction.z();
      batch.max_distance[k] = ray.max_distance;
    }
    tracer_->intersect_packets(batch, &scratch);
    for (size_t k = 0; k < end - begin; ++k) {
      hits += scratch.packets[k / 16].hit.geomID[k % 16] != RTC_INVALID_GEOMETRY_ID;
    }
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

const EnumNames<PixelSampling>& pixel_sampling_names() {
  static const EnumNames<PixelSampling> names{{PixelSampling::kGrid, "grid"},
                                              {PixelSampling::kMultiJittered, "multi-jittered"}};
  return names;
}

}  // namespace omni3d::sim
