// Rays per second of the renderer's whole pipeline (camera ray, analytic mirror hit, reflection,
// Embree, shading, box filter) at 1024 x 1024 with 4 x 4 samples per pixel, and beside it Embree's
// bare traversal rate for the very same reflected rays (precomputed; closest hit only, streams of
// one 32 x 32 tile's rays, as in the renderer). Both on one thread. The scene is the shipped room
// with five grids (scenes/room_five_grids.yaml), rig at its origin.
//
//   build/tests/bench/render_bench --benchmark_counters_tabular=true
//
// items_per_second is rays per second (CPU time).
//
// Also, to see where a frame's time goes: BM_PovAgreementFrame is the omni3d side of
// tests/bench/pov_vs_omni3d.sh on one thread (the POV-Ray agreement scene, sensor low, frame 0,
// 1024 x 1024, 4 x 4 grid samples: Renderer construction + render; argument: threads);
// BM_SceneConstruction the Embree scene alone; BM_ReflectedRaysFrontEnd the per-sample front end
// alone (sample positions, camera ray, mirror hit, reflection) over one whole image.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "omni3d/sim/reflected_rays.h"
#include "omni3d/sim/render.h"
#include "omni3d/sim/scene_io.h"
#include "omni3d/sim/trajectory.h"

namespace omni3d::sim {
namespace {

struct Setup {
  Scene scene;
  SensorDesign design;
  RenderOptions options;
  Rigid3d world_from_sensor;
  std::unique_ptr<Renderer> renderer;
  std::vector<WorldRay> rays;

  Setup() {
    const std::filesystem::path root(OMNI3D_SOURCE_DIR);
    scene = load_scene(root / "scenes/room_five_grids.yaml");
    design = load_design(root / "designs/paper_stereo_10cm.yaml");
    options.samples_per_axis = 4;
    options.threads = 1;
    world_from_sensor = Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 0.8)) *
                        design.sensors[0].rig_from_sensor;
    renderer = std::make_unique<Renderer>(scene);
  }
  // Computed on first use only (they take a while and a lot of memory).
  const std::vector<WorldRay>& all_rays() {
    if (rays.empty())
      rays = renderer->reflected_rays(design.sensors[0].spec, world_from_sensor, options);
    return rays;
  }
};

// The scene and frame of tests/bench/pov_vs_omni3d.sh.
struct PovSetup {
  Scene scene;
  SensorDesign design;
  RenderOptions options;
  PovSetup() {
    const std::filesystem::path root(OMNI3D_SOURCE_DIR);
    scene = load_scene(root / "tests/sim/data/pov_agreement_scene.yaml");
    design = load_design(root / "designs/paper_stereo_10cm.yaml");
    options.samples_per_axis = 4;
    options.sampling = PixelSampling::kGrid;
    options.threads = 1;
    options.progress = false;
  }
};

Setup& setup() {
  static Setup instance;
  return instance;
}

void BM_RenderPipeline(benchmark::State& state) {
  Setup& s = setup();
  s.all_rays();
  for (auto _ : state) {
    RenderedImage image =
        s.renderer->render(s.design.sensors[0].spec, s.world_from_sensor, s.options);
    benchmark::DoNotOptimize(image.radiance.data);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.rays.size()));
  state.counters["rays"] = static_cast<double>(s.rays.size());
}

void BM_EmbreeTraversalOnly(benchmark::State& state) {
  Setup& s = setup();
  size_t hits = 0;
  for (auto _ : state) {
    hits = s.renderer->trace_only(s.all_rays(), 32 * 32 * 16);
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.rays.size()));
  state.counters["rays"] = static_cast<double>(s.rays.size());
  state.counters["hit_fraction"] = static_cast<double>(hits) / s.rays.size();
}

// The same rays in the renderer's rtcIntersect16 packets (filled from structure-of-arrays
// batches of one tile's size): which of the two Embree queries is faster.
void BM_EmbreePackets16(benchmark::State& state) {
  Setup& s = setup();
  size_t hits = 0;
  for (auto _ : state) {
    hits = s.renderer->trace_only(s.all_rays(), 16 * 16 * 16, true);
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.rays.size()));
  state.counters["rays"] = static_cast<double>(s.rays.size());
  state.counters["hit_fraction"] = static_cast<double>(hits) / s.rays.size();
}

// The facade drive (scenes/building_front.yaml, scenes/trajectories/facade_drive.yaml): both
// sensors of the shipped stereo rig at 1024 x 1024, 2 x 2 multi-jittered samples, one Renderer
// for the whole drive (as render_sequence), no image files. Frames 0, 10, ..., 60 of its 61 (7
// frames spread over the 30 m: the facade is the same all along, so a frame costs about the
// same anywhere on it). Argument: threads. frames_per_second counts stereo frames (two images)
// by wall-clock time; the CPU column is the whole process's (all threads), so on a loaded
// machine CPU time per frame still shows what the second thread costs.
void BM_FacadeDrive(benchmark::State& state) {
  static const struct Drive {
    Scene scene;
    SensorDesign design;
    std::vector<TrajectoryFrame> frames;
    Drive() {
      const std::filesystem::path root(OMNI3D_SOURCE_DIR);
      scene = load_scene(root / "scenes/building_front.yaml");
      design = load_design(root / "designs/paper_stereo_10cm.yaml");
      const std::vector<TrajectoryFrame> all =
          sample_trajectory(load_trajectory(root / "scenes/trajectories/facade_drive.yaml"));
      for (size_t i = 0; i < all.size(); i += 10) frames.push_back(all[i]);
    }
  } drive;
  RenderOptions options;
  options.samples_per_axis = 2;
  options.threads = static_cast<int>(state.range(0));
  options.progress = false;
  for (auto _ : state) {
    const Renderer renderer(drive.scene);
    for (const TrajectoryFrame& frame : drive.frames) {
      for (const DesignSensor& sensor : drive.design.sensors) {
        RenderedImage image =
            renderer.render(sensor.spec, frame.world_from_rig * sensor.rig_from_sensor, options);
        benchmark::DoNotOptimize(image.radiance.data);
      }
    }
  }
  state.counters["frames"] = static_cast<double>(drive.frames.size());
  state.counters["frames_per_second"] = benchmark::Counter(
      static_cast<double>(state.iterations() * drive.frames.size()), benchmark::Counter::kIsRate);
}

void BM_PovAgreementFrame(benchmark::State& state) {
  static PovSetup s;
  const DesignSensor& low = s.design.sensors[0];
  RenderOptions options = s.options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const Renderer renderer(s.scene);
    RenderedImage image = renderer.render(low.spec, low.rig_from_sensor, options);
    benchmark::DoNotOptimize(image.radiance.data);
  }
}

void BM_SceneConstruction(benchmark::State& state) {
  static PovSetup s;
  for (auto _ : state) {
    const Renderer renderer(s.scene);
    benchmark::DoNotOptimize(&renderer);
  }
}

void BM_ReflectedRaysFrontEnd(benchmark::State& state) {
  Setup& s = setup();
  const SensorSpec& spec = s.design.sensors[0].spec;
  const ReflectedRays mirror(spec, s.world_from_sensor);
  PixelSamples samples(s.options.samples_per_axis, s.options.sampling);
  size_t count = 0;
  for (auto _ : state) {
    count = 0;
    ReflectedRayBatch batch;
    for (int y = 0; y < spec.camera.height; ++y) {
      for (int x = 0; x < spec.camera.width; ++x) {
        samples.compute(x, y);
        mirror.trace(samples.u(), samples.v(), samples.count(), &batch);
        for (int k = 0; k < samples.count(); ++k) count += batch.valid[k] != 0.0;
      }
    }
    benchmark::DoNotOptimize(count);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(count));
}

// Argument: threads (wall-clock time, as the script measures it).
BENCHMARK(BM_PovAgreementFrame)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime()
    ->Arg(1)
    ->Arg(2);
BENCHMARK(BM_SceneConstruction)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReflectedRaysFrontEnd)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_RenderPipeline)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_EmbreeTraversalOnly)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_EmbreePackets16)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_FacadeDrive)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Arg(1)
    ->Arg(2);

}  // namespace
}  // namespace omni3d::sim

BENCHMARK_MAIN();
