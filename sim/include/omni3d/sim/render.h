#pragma once
// The Embree renderer of the catadioptric sensors. Per pixel sample: a ray from the camera centre
// (PinholeCamera::ray, sensor_from_camera), the analytic hit on the hyperboloid
// (CatadioptricSensor::pixel_to_reflected_ray), the reflected ray traced with Embree (streams),
// Lambertian shading. Stratified n x n samples per pixel, box filter. Tiles are rendered in
// parallel; each pixel's value depends only on its own samples and the seed, so the bytes are
// the same for any thread count.
//
//   Scene scene = load_scene("scenes/calib_board.yaml");
//   SensorDesign design = load_design("designs/paper_stereo_10cm.yaml");
//   TrajectorySpec traj = load_trajectory("scenes/trajectories/calib_set_a.yaml");
//   RenderOptions options;  options.samples_per_axis = 4;
//   SequenceTruth truth = render_sequence(scene, design, traj, options, "out/calib_a");
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "omni3d/io/image_io.h"
#include "omni3d/sim/degrade.h"
#include "omni3d/sim/design.h"
#include "omni3d/sim/scene.h"
#include "omni3d/sim/trajectory.h"
#include "omni3d/sim/truth.h"

namespace omni3d::sim {

struct SensorNoise {
  double read_sigma = 0.0;     // Gaussian read noise, std in [0, 1] image units
  double shot_scale = 0.0;     // shot noise: std = sqrt(shot_scale * value) (0 disables)
  double blur_sigma_px = 0.0;  // Gaussian blur applied before noise (0 disables)
};

// Where the n x n samples of a pixel fall.
enum class PixelSampling {
  kGrid,           // stratum centres: regular, edges near the axes see only n coverage levels
  kMultiJittered,  // one jittered sample per stratum, also stratified in x and in y separately
                   // (n^2 levels per axis), shuffled per pixel by a hash: no aliasing pattern
};
const EnumNames<PixelSampling>& pixel_sampling_names();  // "grid", "multi-jittered"

struct RenderOptions {
  int samples_per_axis = 4;  // n: n x n stratified samples per pixel, box filter
  PixelSampling sampling = PixelSampling::kMultiJittered;  // sample placement in a pixel
  int threads = 0;                  // 0: all cores; the output does not depend on it
  int tile_size = 16;               // pixels per tile side
  ImageBits bits = ImageBits::k16;  // PNG depth (k8, k16) or kFloat for EXR images
  double exposure = 1.0;            // image value = exposure * radiance, clamped to [0, 1]
  SensorNoise noise;                // applied after rendering, seeded from `seed`
  Degradation degradation;          // defocus, vignetting, gain, gamma, JPEG, motion (degrade.h)
  std::uint64_t seed = 1;           // noise and odometry
  bool write_range = false;         // also write NNNNNN_<sensor>_range.exr (distance from F,
                                    // metres, 0 = none) and _points.exr (xyz, sensor frame)
  bool write_mask = true;           // write mask_<sensor>.png (255 inside the mirror disc,
                                    // 0 outside it and on the camera body)
  bool progress = true;             // a progress line on stderr when it is a terminal
  // Render only the tiles that meet one of these rectangles (pixels); empty: the whole image.
  // The other pixels stay 0. Pixel values do not depend on it.
  std::vector<cv::Rect> regions;

  std::string invalid_reason() const;
};

// One sensor image before noise and quantisation.
struct RenderedImage {
  cv::Mat radiance;  // CV_32F, exposure applied, not clamped
  cv::Mat mask;      // CV_8U, 255 where the pixel centre sees the scene through the mirror
  cv::Mat range;     // CV_32F distance from F to the hit of the pixel centre's ray, 0 = none
  cv::Mat points;    // CV_32FC3 hit point in the sensor frame (pixel centre), 0 = none
};

// A ray in the world frame (double precision; Embree gets it in float).
struct WorldRay {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit
  double max_distance = 1e30;
};

// The scene prepared for ray queries (an Embree scene built once, shared by all frames).
class SceneTracer;

class Renderer {
 public:
  explicit Renderer(const Scene& scene);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders one sensor whose frame is at world_from_sensor.
  RenderedImage render(const SensorSpec& sensor, const Rigid3d& world_from_sensor,
                       const RenderOptions& options) const;
  // Is the segment from `from` to `to` (world) blocked by scene geometry (excluding its ends)?
  bool occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

  // For the benchmark: every sample's reflected ray of one image, in tile order, and the bare
  // Embree traversal of such rays (closest hit, chunks of `stream_size`, no shading): one
  // rtcIntersect1M stream per chunk, or with `packets` the renderer's rtcIntersect16 packets.
  // Returns the number of hits.
  std::vector<WorldRay> reflected_rays(const SensorSpec& sensor, const Rigid3d& world_from_sensor,
                                       const RenderOptions& options) const;
  size_t trace_only(const std::vector<WorldRay>& rays, size_t stream_size,
                    bool packets = false) const;

 private:
  const Scene& scene_;
  std::unique_ptr<SceneTracer> tracer_;
};

// Sample (a, b) of the n x n samples of pixel (x, y), in image coordinates (pixel centres at
// integers, the pixel's footprint is [x - 0.5, x + 0.5] x [y - 0.5, y + 0.5]). Deterministic.
Eigen::Vector2d pixel_sample(int x, int y, int a, int b, int n, PixelSampling sampling);

// Blur, optics, noise, gain and encoding (degrade.h) of a rendered image into [0, 1]. Deterministic
// in `seed` (the same image and seed give the same bytes).
cv::Mat finish_image(const RenderedImage& image, const RenderOptions& options, std::uint64_t seed);

// Truth of one frame for every sensor (exact corner pixels, visibility).
FrameTruth frame_truth(const Renderer& renderer, const Scene& scene, const SensorDesign& design,
                       const TrajectoryFrame& frame, int index);
// The sequence-level truth (sensors, boards) without frames.
SequenceTruth sequence_truth_header(const Scene& scene, const SensorDesign& design);

// Renders every frame of the trajectory for every sensor of the rig into out_dir (written as a
// whole through a StagingDir): the sequence layout of io/SEQUENCE.md
// (cam0/, cam1/ through a SequenceWriter), truth.json, trajectory_truth.tum,
// odometry.tum (its noise and body_from_low in its header, odometry_header), masks. Returns the
// truth that truth.json holds. `extra` (optional) writes more files into the folder before it is
// committed (the command line's rig.yaml: sim does not know the RIG.yaml writer). With a cache
// (render_cache.h), views traced before with the same inputs are not traced again (same bytes).
using SequenceExtraFiles =
    std::function<void(const std::filesystem::path& folder, const SequenceTruth& truth)>;
class RenderCache;
struct RenderCacheUse {
  RenderCache* cache = nullptr;  // none: every view is traced
  std::string inputs;            // render_inputs_digest() of the scene and the rig
};
SequenceTruth render_sequence(const Scene& scene, const SensorDesign& design,
                              const TrajectorySpec& trajectory, const RenderOptions& options,
                              const std::filesystem::path& out_dir,
                              const SequenceExtraFiles& extra = nullptr,
                              const RenderCacheUse& cache = {});

// The comment lines that open a render's odometry.tum: the noise it was simulated with and the
// pose of the low sensor in the rig body (the frame of the odometry), as `omni3d slam` reads them
// (pipelines/odometry_file.h, read_odometry).
std::string odometry_header(const OdometryNoise& noise, const Rigid3d& body_from_low);

}  // namespace omni3d::sim
