// Stereo frames per second of the SLAM front end and tracking on a rendered sequence, per stage.
//
//   OMNI3D_SLAM_SEQUENCE=out/paper/slam_facade/render build/tests/bench/slam_bench
//       --benchmark_counters_tabular=true      (one command line)
//
// BM_Features: both images to 8-bit, masked detection (one thread per sensor) and lifting;
// BM_StereoMatch: low <-> high on the sphere (eq 16 gate, ratio, mutual) and triangulation;
// BM_TemporalMatch: low k-1 <-> k; BM_Frame: a whole frame (features + StereoSlam::track with the
// local BA) over the sequence's frames in order, the images read beforehand. Argument: 0 SIFT,
// 1 ORB, 2 AKAZE. items_per_second is stereo frames per second (wall clock).
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "omni3d/features/stereo_front_end.h"
#include "omni3d/features/stereo_matching.h"
#include "omni3d/features/temporal_matching.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/sequence.h"
#include "omni3d/model/hyperbolic_mirror.h"
#include "omni3d/slam/stereo_slam.h"

namespace omni3d {
namespace {

struct Frames {
  StereoRig rig;
  std::vector<std::pair<cv::Mat, cv::Mat>> images;
  cv::Mat mask_low, mask_high;
};

// The design rig of rigs/paper_stereo_10cm.yaml, scaled to the images' width.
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
    auto* out = new Frames;
    const Sequence seq = read_sequence(dir);
    for (std::size_t i = 0; i < std::min<std::size_t>(seq.frames.size(), 20); ++i) {
      out->images.emplace_back(read_image(seq.frames[i].low), read_image(seq.frames[i].high));
    }
    out->rig = design_rig(out->images.front().first.cols);
    out->mask_low = mirror_mask(seq.dir / "mask_low.png", out->images.front().first);
    out->mask_high = mirror_mask(seq.dir / "mask_high.png", out->images.front().second);
    return out;
  }();
  return f;
}

FeatureOptions options_for(int type) {
  FeatureOptions o;
  o.type = type == 0 ? FeatureType::kSift : type == 1 ? FeatureType::kOrb : FeatureType::kAkaze;
  return o;
}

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

void BM_Frame(benchmark::State& state) {
  const Frames* f = frames();
  if (!f) return state.SkipWithError("set OMNI3D_SLAM_SEQUENCE");
  const StereoFrontEnd front(f->rig.low, f->rig.high, options_for(state.range(0)), f->mask_low,
                             f->mask_high);
  SlamOptions options;
  options.norm_type = front.detector().norm_type();
  for (auto _ : state) {
    StereoSlam slam(f->rig, options);
    for (std::size_t i = 0; i < f->images.size(); ++i) {
      slam.track(static_cast<int>(i), static_cast<double>(i),
                 front.features(f->images[i].first, f->images[i].second));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f->images.size()));
}

BENCHMARK(BM_Features)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StereoMatch)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TemporalMatch)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Frame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace omni3d
