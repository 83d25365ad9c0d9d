// The gnomonic corner refinement's CPU per corner (refine_corners_gnomonic, corner_refine.h) on
// views where findChessboardCorners + cornerSubPix takes 1-4 ms (issue 26 part 1): VMRImage3 and
// Fisheye1_1 of tests/data/realdata and render 0 of realdata_detect's renders. The board is found
// by our detector, its corners refined by cornerSubPix (refine_corners, as the detector's start),
// and that start refined again and again under the detection's approximate model (through a
// mirror with the bent pass: two patches per corner). Counters: microseconds per corner.
//
//   build/tests/bench/refine_bench [--benchmark_filter=VMR]
#include <benchmark/benchmark.h>

#include <random>

#include "../board/synthetic.h"
#include "../board/synthetic_image.h"
#include "omni3d/board/board_detect.h"
#include "omni3d/board/corner_refine.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {

struct Case {
  cv::Mat gray;
  BoardSpec board;
  UnifiedCamera<double> camera;
  CornerRefineOptions options;
  std::vector<Eigen::Vector2d> start;
};

// The detector's start and model on `image` (empty start when it finds no board).
Case make_case(const cv::Mat& image, const BoardSpec& board, bool mirror) {
  BoardDetectionOptions options;
  options.mirror_reflection = mirror;
  const BoardDetection d = BoardDetector(board, options).detect(image);
  Case c{to_gray_float(image), board, {}, options.gnomonic, {}};
  if (!d.found) return c;
  const MirrorCircle circle =
      d.circle ? *d.circle
               : MirrorCircle{Eigen::Vector2d((image.cols - 1) / 2.0, (image.rows - 1) / 2.0),
                              0.5 * std::min(image.cols, image.rows), 0.0};
  c.camera = approximate_camera(circle, options.rim_zs, mirror);
  c.options.max_window = options.max_subpix_window;
  c.options.bend_lines = c.options.bend_lines && mirror;
  c.start = d.corners_px;
  refine_corners(c.gray, board, options.max_subpix_window, &c.start);
  return c;
}

void run(benchmark::State& state, const Case& c) {
  if (c.start.empty()) {
    state.SkipWithError("no board found");
    return;
  }
  for (auto _ : state) {
    std::vector<Eigen::Vector2d> corners = c.start;
    benchmark::DoNotOptimize(
        refine_corners_gnomonic(c.gray, c.board, c.camera, c.options, &corners));
  }
  state.counters["us_per_corner"] = benchmark::Counter(
      1e-6 * static_cast<double>(c.start.size()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

const std::string kData = std::string(OMNI3D_SOURCE_DIR) + "/tests/data/realdata/";

void BM_RefineVMRImage3(benchmark::State& state) {
  static const Case c =
      make_case(read_image(kData + "ocamcalib/VMRImage3.jpg"), BoardSpec{7, 6, 0.03}, true);
  run(state, c);
}
BENCHMARK(BM_RefineVMRImage3)->Unit(benchmark::kMillisecond);

void BM_RefineFisheye1(benchmark::State& state) {
  static const Case c = make_case(read_image(kData + "fisheye/Fisheye1/Fisheye1_1.jpg"),
                                  BoardSpec{8, 6, 0.03}, false);
  run(state, c);
}
BENCHMARK(BM_RefineFisheye1)->Unit(benchmark::kMillisecond);

// realdata_detect's render 0 (the first of its random poses).
void BM_RefineRender0(benchmark::State& state) {
  static const Case c = [] {
    const BoardSpec board{9, 6, 0.04};
    UnifiedCamera<double> camera =
        UnifiedCamera<double>::ideal(0.9612, 347.6, -347.6, 511.5, 511.5);
    camera.params()[UnifiedCamera<double>::kK1] = -0.02;
    std::mt19937 rng(7);
    Rigid3d pose;
    for (bool visible = false; !visible;) {
      pose = testing::random_board_pose(rng, board, -0.15, 0.45, 0.45, 0.8, 0.6);
      visible = true;
      for (const Eigen::Vector3d& p : board.points()) {
        visible = visible && (pose * p).normalized().z() > -0.3 + 0.05;
      }
    }
    const cv::Mat clean = testing::render_board_image(camera, board, pose, 1024, -0.3);
    return make_case(testing::degrade(clean, 0.8, 0.01, 0), board, true);
  }();
  run(state, c);
}
BENCHMARK(BM_RefineRender0)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace omni3d
