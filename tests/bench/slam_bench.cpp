// Stereo frames per second of the SLAM front end and tracking on a rendered sequence, per stage.
//
//   OMNI3D_SLAM_SEQUENCE=out/paper/slam_facade/render build/tests/bench/slam_bench
//       --benchmark_counters_tabular=true      (one command line)
//   OMNI3D_SLAM_FRAMES=61 ...: the sequence's first 61 frames instead of 20 (read beforehand)
//
// BM_Features: both images to 8-bit, masked detection (one thread per sensor) and lifting;
// BM_StereoMatch: low <-> high on the sphere (eq 16 gate, ratio, mutual) and triangulation;
// BM_TemporalMatch: low k-1 <-> k; BM_WholeByteDistances: the distance kernels side by side on
// random SIFT-like descriptors; BM_Frame: a whole frame (features + StereoSlam::track with the
// local BA) over the sequence's frames in order, the images read beforehand, one after the other
// or the next frame's features beside this one's tracking (as `omni3d slam` runs), with the mean
// time per frame of each stage as counters: wall clock of the 8-bit conversion, the detection
// (both images at once) and the local BA; CPU time of the tracking thread in the stereo match, the
// temporal match, the pose and the motion-only BA of frames that are no keyframes; BM_Track: the
// same StereoSlam::track alone on features computed beforehand; BM_Run: every frame of the sequence
// tracked (features beforehand), then the global BA, with the mean local BA time per keyframe over
// each third of the run (flat when the window bounds it) and the global BA's time as counters;
// BM_GlobalBA: the global BA alone over the keyframes of the tracked run (1 and 2 Ceres threads).
// Argument: 0 SIFT (the default front end), 1 ORB, 2 AKAZE, 3 SIFT with its first octave on the
// image doubled (OpenCV's own choice, the default front end before; FeatureOptions::sift_upsample),
// 4 SIFT with 2 scales per octave instead of 3 (FeatureOptions::sift_octave_layers), 5 SIFT by
// OpenCV's cv::SIFT instead of omni3d's detect_sift (the same features;
// FeatureOptions::opencv_sift). items_per_second is stereo frames per second (wall clock); CPU time
// is the process's.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>
#include <utility>

#include "omni3d/features/descriptor_distance.h"
#include "omni3d/features/stereo_front_end.h"
#include "omni3d/features/stereo_matching.h"
#include "omni3d/features/temporal_matching.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/parallel.h"
#include "omni3d/io/sequence.h"
#include "omni3d/model/hyperbolic_mirror.h"
#include "omni3d/pipelines/slam.h"
#include "omni3d/slam/sequence_slam.h"
#include "omni3d/slam/stereo_slam.h"

namespace omni3d {
namespace {

struct Frames {
  StereoRig rig;
  std::vector<std::pair<cv::Mat, cv::Mat>> images;
  cv::Mat mask_low, mask_high;
};

// The design rig of designs/paper_stereo_10cm.yaml, scaled to the images' width.
StereoRig design_rig(int width) {
  const double scale = width / 1024.0;
  PinholeCamera camera;
  camera.fx = camera.fy = 1350 * scale;
  camera.cx = camera.cy = (width - 1) / 2.0;
  camera.width = camera.height = width;
  const CatadioptricSensor sensor(
      HyperbolicMirror{0.0281, 0.0234, 0.030}, camera,
      CatadioptricSensor::nominal_placement(HyperbolicMirror{0.0281, 0.0234, 0.030}));
  StereoRig rig{sensor.unified_camera(), sensor.unified_camera(),
                Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 0.1))};
  return rig;
}

const Frames* frames() {
  static Frames* f = [] {
    const char* dir = std::getenv("OMNI3D_SLAM_SEQUENCE");
    if (!dir) return static_cast<Frames*>(nullptr);
    keep_freed_memory_for_reuse();  // as omni3d does at its start (apps/main.cpp)
    auto* out = new Frames;
    const Sequence seq = read_sequence(dir);
    // The first 20 frames, or OMNI3D_SLAM_FRAMES of them.
    const char* count = std::getenv("OMNI3D_SLAM_FRAMES");
    const std::size_t wanted = count ? std::stoul(count) : 20;
    for (std::size_t i = 0; i < std::min<std::size_t>(seq.frames.size(), wanted); ++i) {
      out->images.emplace_back(read_image(seq.frames[i].low), read_image(seq.frames[i].high));
    }
    out->rig = design_rig(out->images.front().first.cols);
    out->mask_low = pipelines::mirror_mask(seq.dir / "mask_low.png", out->images.front().first);
    out->mask_high = pipelines::mirror_mask(seq.dir / "mask_high.png", out->images.front().second);
    return out;
  }();
  return f;
}

FeatureOptions options_for(int type) {
  FeatureOptions o;
  o.type = type == 1 ? FeatureType::kOrb : type == 2 ? FeatureType::kAkaze : FeatureType::kSift;
  o.sift_upsample = type == 3;
  if (type == 4) o.sift_octave_layers = 2;
  o.opencv_sift = type == 5;
  return o;
}

// The SLAM options of `omni3d slam` (sequence_slam.h's defaults and pixel gates).
SlamOptions slam_options(int type) {
  return sequence_slam_options(SequenceSlamOptions{}, frames()->rig,
                               FeatureDetector(options_for(type)).norm_type());
}

// Time per stage summed over frames, reported per frame (FrameLog: wall or thread CPU).
struct StageTimes {
  double convert = 0, detect = 0, stereo = 0, temporal = 0, pose = 0, refine = 0, local_ba = 0;
  std::int64_t frames = 0;
  void add(const StereoFrontEnd::Timing& front, const FrameLog& log) {
    convert += front.convert_s;
    detect += front.detect_s;
    stereo += log.stereo_seconds;
    temporal += log.temporal_seconds;
    pose += log.pose_seconds;
    refine += log.refine_seconds;
    local_ba += log.ba_seconds;
    ++frames;
  }
  void report(benchmark::State& state) const {
    const double ms = 1e3 / static_cast<double>(std::max<std::int64_t>(frames, 1));
    state.counters["convert_ms"] = convert * ms;
    state.counters["detect_ms"] = detect * ms;
    state.counters["stereo_cpu_ms"] = stereo * ms;
    state.counters["temporal_cpu_ms"] = temporal * ms;
    state.counters["pose_cpu_ms"] = pose * ms;
    state.counters["refine_cpu_ms"] = refine * ms;
    state.counters["local_ba_ms"] = local_ba * ms;
  }
};

void BM_Features(benchmark::State& state) {
  const Frames* f = frames();
  if (!f) return state.SkipWithError("set OMNI3D_SLAM_SEQUENCE to a rendered sequence folder");
  const StereoFrontEnd front(f->rig.low, f->rig.high, options_for(state.range(0)), f->mask_low,
                             f->mask_high);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [low, high] = f->images[i++ % f->images.size()];
    benchmark::DoNotOptimize(front.features(low, high));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_StereoMatch(benchmark::State& state) {
  const Frames* f = frames();
  if (!f) return state.SkipWithError("set OMNI3D_SLAM_SEQUENCE");
  const StereoFrontEnd front(f->rig.low, f->rig.high, options_for(state.range(0)), f->mask_low,
                             f->mask_high);
  const FrameFeatures features = front.features(f->images[0].first, f->images[0].second);
  for (auto _ : state) {
    benchmark::DoNotOptimize(match_stereo(features.low, features.high, f->rig.high_from_low,
                                          front.detector().norm_type(), {}));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_TemporalMatch(benchmark::State& state) {
  const Frames* f = frames();
  if (!f || f->images.size() < 2) return state.SkipWithError("set OMNI3D_SLAM_SEQUENCE");
  const StereoFrontEnd front(f->rig.low, f->rig.high, options_for(state.range(0)), f->mask_low,
                             f->mask_high);
  const FrameFeatures a = front.features(f->images[0].first, f->images[0].second);
  const FrameFeatures b = front.features(f->images[1].first, f->images[1].second);
  for (auto _ : state) {
    benchmark::DoNotOptimize(match_temporal(a.low, b.low, front.detector().norm_type(), 0.8));
  }
  state.SetItemsProcessed(state.iterations());
}

// Arguments: kernel (DistanceKernel: 0 portable, 1 AVX2, 2 AVX-512, 3 AVX-512 VNNI), descriptors
// per set: every
// distance between two sets of random whole-byte descriptors of 128 (SIFT's), no sequence needed.
void BM_WholeByteDistances(benchmark::State& state) {
  const auto kernel = static_cast<DistanceKernel>(state.range(0));
  const std::vector<DistanceKernel> kernels = available_distance_kernels();
  if (std::find(kernels.begin(), kernels.end(), kernel) == kernels.end()) {
    return state.SkipWithError("this CPU lacks the kernel");
  }
  const int n = static_cast<int>(state.range(1));
  cv::Mat query(n, 128, CV_32F), train(n, 128, CV_32F);
  cv::RNG rng(1);
  for (cv::Mat* m : {&query, &train}) {
    rng.fill(*m, cv::RNG::UNIFORM, 0, 256);
    m->convertTo(*m, CV_8U);
    m->convertTo(*m, CV_32F);
  }
  for (auto _ : state) benchmark::DoNotOptimize(whole_byte_distances(query, train, kernel));
  state.SetLabel(to_string(kernel));
  state.SetItemsProcessed(state.iterations() * n * n);
}

// Arguments: feature type; 1: the next frame's features on a second thread while this one is
// tracked (run_pipelined, as `omni3d slam` runs), 0: one after the other.
void BM_Frame(benchmark::State& state) {
  const Frames* f = frames();
  if (!f) return state.SkipWithError("set OMNI3D_SLAM_SEQUENCE");
  const StereoFrontEnd front(f->rig.low, f->rig.high, options_for(state.range(0)), f->mask_low,
                             f->mask_high);
  struct Item {
    int frame;
    FrameFeatures features;
    StereoFrontEnd::Timing timing;
  };
  StageTimes stages;
  for (auto _ : state) {
    StereoSlam slam(f->rig, slam_options(state.range(0)));
    std::size_t next = 0;
    const auto prepare = [&]() -> std::optional<Item> {
      if (next == f->images.size()) return std::nullopt;
      Item item{static_cast<int>(next), {}, {}};
      const auto& [low, high] = f->images[next++];
      item.features = front.features(low, high, &item.timing);
      return item;
    };
    const auto track = [&](Item& item) {
      stages.add(item.timing, slam.track(item.frame, item.frame, item.features));
    };
    run_pipelined<Item>(prepare, track, state.range(1) != 0);
  }
  stages.report(state);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f->images.size()));
}

// Features of the first `count` frames of the sequence (0: all), computed once per feature type.
const std::vector<FrameFeatures>& frame_features(int type, std::size_t count) {
  static std::map<std::pair<int, std::size_t>, std::vector<FrameFeatures>> cache;
  auto [it, added] = cache.try_emplace({type, count});
  if (!added) return it->second;
  const Frames* f = frames();
  const StereoFrontEnd front(f->rig.low, f->rig.high, options_for(type), f->mask_low, f->mask_high);
  const Sequence seq = read_sequence(std::getenv("OMNI3D_SLAM_SEQUENCE"));
  const std::size_t n = count ? std::min(count, seq.frames.size()) : seq.frames.size();
  for (std::size_t i = 0; i < n; ++i) {
    it->second.push_back(
        front.features(read_image(seq.frames[i].low), read_image(seq.frames[i].high)));
  }
  return it->second;
}

void BM_Track(benchmark::State& state) {
  const Frames* f = frames();
  if (!f) return state.SkipWithError("set OMNI3D_SLAM_SEQUENCE");
  const std::vector<FrameFeatures>& features = frame_features(state.range(0), f->images.size());
  for (auto _ : state) {
    StereoSlam slam(f->rig, slam_options(state.range(0)));
    for (std::size_t i = 0; i < features.size(); ++i) {
      slam.track(static_cast<int>(i), static_cast<double>(i), features[i]);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(features.size()));
}

void BM_Run(benchmark::State& state) {
  const Frames* f = frames();
  if (!f) return state.SkipWithError("set OMNI3D_SLAM_SEQUENCE");
  const std::vector<FrameFeatures>& features = frame_features(state.range(0), 0);
  for (auto _ : state) {
    StereoSlam slam(f->rig, slam_options(state.range(0)));
    for (std::size_t i = 0; i < features.size(); ++i) {
      slam.track(static_cast<int>(i), static_cast<double>(i), features[i]);
    }
    const BundleAdjustmentReport global = slam.finish();
    state.counters["global_ba_s"] = global.seconds;
    state.counters["keyframes"] = static_cast<double>(slam.map().keyframes.size());
    const std::vector<BundleAdjustmentReport>& local = slam.local_reports();
    double iterations = 0, observations = 0;
    for (const BundleAdjustmentReport& r : local) {
      iterations += r.iterations;
      observations += r.observations;
    }
    const double solves = static_cast<double>(std::max<std::size_t>(local.size(), 1));
    state.counters["local_ba_iterations"] = iterations / solves;
    state.counters["local_ba_observations"] = observations / solves;
    for (int third = 0; third < 3; ++third) {
      const std::size_t begin = local.size() * third / 3, end = local.size() * (third + 1) / 3;
      double sum = 0;
      for (std::size_t k = begin; k < end; ++k) sum += local[k].seconds;
      state.counters["local_ba_ms_third" + std::to_string(third + 1)] =
          end > begin ? sum / static_cast<double>(end - begin) * 1e3 : 0.0;
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(features.size()));
}

// The global BA of the whole run alone: the sequence tracked once (features beforehand, local BA
// as `omni3d slam` runs it), then bundle_adjust over every keyframe of a fresh copy of that map
// per iteration. Arguments: feature type, Ceres threads. Process CPU time beside wall time.
void BM_GlobalBA(benchmark::State& state) {
  const Frames* f = frames();
  if (!f) return state.SkipWithError("set OMNI3D_SLAM_SEQUENCE");
  const int type = static_cast<int>(state.range(0));
  static std::map<int, SlamMap> tracked;
  if (!tracked.count(type)) {
    StereoSlam slam(f->rig, slam_options(type));
    const std::vector<FrameFeatures>& features = frame_features(type, 0);
    for (std::size_t i = 0; i < features.size(); ++i) {
      slam.track(static_cast<int>(i), static_cast<double>(i), features[i]);
    }
    tracked[type] = slam.map();
  }
  BundleAdjustmentOptions options = slam_options(type).bundle;
  options.variable_keyframes = global_window(tracked[type]).variable_keyframes;
  options.threads = static_cast<int>(state.range(1));
  BundleAdjustmentReport report;
  for (auto _ : state) {
    state.PauseTiming();
    SlamMap map = tracked[type];
    state.ResumeTiming();
    report = bundle_adjust(f->rig, options, &map);
  }
  state.counters["keyframes"] = report.variable_keyframes + report.fixed_keyframes;
  state.counters["points"] = report.landmarks;
  state.counters["observations"] = report.observations;
  state.counters["iterations"] = report.iterations;
  state.counters["final_rms_px"] = report.final_rms_px;
  state.SetLabel(report.linear_solver);
}

BENCHMARK(BM_Features)
    ->Arg(3)
    ->Arg(0)
    ->Arg(5)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
// The matching benchmarks: SIFT on the doubled image (before), SIFT, ORB; process CPU (OpenCV's
// batched distances run on its worker threads).
void matching_arguments(benchmark::internal::Benchmark* b) {
  b->Arg(3)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
}
BENCHMARK(BM_StereoMatch)->Apply(matching_arguments);
BENCHMARK(BM_TemporalMatch)->Apply(matching_arguments);
BENCHMARK(BM_WholeByteDistances)
    ->ArgsProduct({{0, 1, 2, 3}, {500, 2000}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_Frame)
    ->Args({3, 0})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({5, 1})
    ->Args({4, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Track)
    ->Arg(3)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Run)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_GlobalBA)
    ->Args({0, 1})
    ->Args({0, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
}  // namespace omni3d
