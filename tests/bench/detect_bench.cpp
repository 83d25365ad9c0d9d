// Board detection speed on 1024 x 1024 synthetic raw images (tests/board/synthetic_image.h: a
// 9x6 board through a paper-like unified model, blur and noise):
//   BM_DetectBoard             one image with the board, one thread
//   BM_DetectMissingBoard      the same image searched for a 7x5 board that is not in it, one
//                              thread (issue 12: must report "not found", with the reason, in
//                              under 2 s)
//   BM_CheckerBox/0..1         checker_box (where BoardDetector's classic call looks first) on
//                              the first image's 8 bits, and on tests/data/realdata Fisheye1_12
//                              (a fisheye view the board fills much of: the whole image)
//   BM_ToGrayFloat/0..2        to_gray_float with its 8 bits (the detector's first step) on
//                              tests/data/realdata VMRImage7, Fisheye1_12 (47 % of its pixels at
//                              255) and KaidanOmni1, colour JPEGs; BM_CvtColorGray/0..2 OpenCV's
//                              cvtColor to gray on the same (what fCC's user pays, and part of
//                              ours), one thread
//   BM_DetectTwentyViews/2     20 different views on 2 threads (for_each_image_in_parallel),
//                              issue 12: under 5 s
//
//   ./build/tests/bench/detect_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <random>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "../board/synthetic.h"
#include "../board/synthetic_image.h"
#include "omni3d/board/board_detect.h"
#include "omni3d/board/checker_box.h"
#include "omni3d/calib/view_checks.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;
const BoardSpec kBoard{9, 6, 0.04};
constexpr int kSize = 1024;
constexpr double kRimZs = -0.3;

Camera paper_camera() {
  Camera camera = Camera::ideal(0.9612, 347.6, -347.6, 511.5, 511.5);
  camera.params()[Camera::kK1] = -0.02;
  return camera;
}

// `count` images of the board in random visible poses, lightly blurred and noisy.
const std::vector<cv::Mat>& images(int count) {
  static std::vector<cv::Mat> cache;
  std::mt19937 rng(7);
  while (static_cast<int>(cache.size()) < count) {
    const Rigid3d pose = testing::random_board_pose(rng, kBoard, -0.15, 0.45, 0.45, 0.8, 0.6);
    if (!testing::board_above_zs(pose, kBoard, kRimZs + 0.05)) continue;
    const cv::Mat clean = testing::render_board_image(paper_camera(), kBoard, pose, kSize, kRimZs);
    cache.push_back(testing::degrade(clean, 0.8, 0.01, static_cast<unsigned>(cache.size())));
  }
  return cache;
}

double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void BM_DetectBoard(benchmark::State& state) {
  const cv::Mat& image = images(1)[0];
  const BoardDetector detector(kBoard, {});
  int found = 0;
  for (auto _ : state) found = detector.detect(image).found;
  state.counters["found"] = found;
}
BENCHMARK(BM_DetectBoard)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_DetectMissingBoard(benchmark::State& state) {
  const cv::Mat& image = images(1)[0];
  const BoardDetector detector(BoardSpec{7, 5, 0.04}, {});
  BoardDetection d;
  for (auto _ : state) d = detector.detect(image);
  state.counters["found"] = d.found;
  state.counters["reason_chars"] = static_cast<double>(d.reason.size());
  state.SetLabel(d.reason.substr(0, 60));
}
BENCHMARK(BM_DetectMissingBoard)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_CheckerBox(benchmark::State& state) {
  cv::Mat gray8;
  const BoardSpec fisheye_board{8, 6, 0.03};
  if (state.range(0) == 0) {
    to_gray_float(images(1)[0], &gray8);
  } else {
    to_gray_float(read_image(std::string(OMNI3D_SOURCE_DIR) +
                             "/tests/data/realdata/fisheye/Fisheye1/Fisheye1_12.jpg"),
                  &gray8);
  }
  const BoardSpec& board = state.range(0) == 0 ? kBoard : fisheye_board;
  cv::Rect box;
  for (auto _ : state) box = checker_box(gray8, board, 0.8);
  state.counters["area_fraction"] = box.area() / static_cast<double>(gray8.total());
}
BENCHMARK(BM_CheckerBox)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

// tests/data/realdata's image `index` of BM_ToGrayFloat's three, as read.
const cv::Mat& real_image(int64_t index) {
  static const std::vector<cv::Mat> cache = [] {
    std::vector<cv::Mat> images;
    for (const char* name : {"ocamcalib/VMRImage7.jpg", "fisheye/Fisheye1/Fisheye1_12.jpg",
                             "ocamcalib/KaidanOmni1.jpg"}) {
      images.push_back(read_image(std::string(OMNI3D_SOURCE_DIR) + "/tests/data/realdata/" + name));
    }
    return images;
  }();
  return cache.at(static_cast<size_t>(index));
}

// OpenCV's functions on the calling thread while it lives (cvtColor, as in realdata_detect).
struct OpenCvOnThisThread {
  const int threads = cv::getNumThreads();
  OpenCvOnThisThread() { cv::setNumThreads(0); }
  ~OpenCvOnThisThread() { cv::setNumThreads(threads); }
};

void BM_ToGrayFloat(benchmark::State& state) {
  const cv::Mat& image = real_image(state.range(0));
  const OpenCvOnThisThread one_thread;
  cv::Mat gray8;
  for (auto _ : state) benchmark::DoNotOptimize(to_gray_float(image, &gray8).data);
}
BENCHMARK(BM_ToGrayFloat)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_CvtColorGray(benchmark::State& state) {
  const cv::Mat& image = real_image(state.range(0));
  const OpenCvOnThisThread one_thread;
  cv::Mat gray;
  for (auto _ : state) {
    cv::cvtColor(image, gray, cv::COLOR_RGB2GRAY);
    benchmark::DoNotOptimize(gray.data);
  }
}
BENCHMARK(BM_CvtColorGray)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_DetectTwentyViews(benchmark::State& state) {
  const std::vector<cv::Mat>& views = images(20);
  const BoardDetector detector(kBoard, {});
  std::vector<int> found(views.size());
  const double cpu_start = process_cpu_seconds();
  for (auto _ : state) {
    for_each_image_in_parallel(views.size(), static_cast<int>(state.range(0)),
                               [&](size_t i) { found[i] = detector.detect(views[i]).found; });
  }
  // Every thread's CPU time (Google Benchmark's CPU column is the main thread's): on a loaded
  // machine the wall time says little, and on an idle one it is about this / threads.
  state.counters["cpu_s_all_threads"] =
      (process_cpu_seconds() - cpu_start) / static_cast<double>(state.iterations());
  int total = 0;
  for (int f : found) total += f;
  state.counters["found"] = total;
}
BENCHMARK(BM_DetectTwentyViews)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
}  // namespace omni3d
