// Ground truth: exact corner pixels agree with the unified model at F', and with the image
// (cv::cornerSubPix from displaced starts converges onto them).
#include <gtest/gtest.h>

#include <iostream>
#include <opencv2/imgproc.hpp>

#include "omni3d/sim/render.h"
#include "test_scenes.h"

namespace omni3d::sim {
namespace {

using testing::facing_board;
using testing::mono_design;
using testing::small_sensor;

Scene boards_scene(const CheckerboardPattern& pattern) {
  Scene scene;
  scene.name = "boards";
  scene.background = 0.3;
  scene.lighting.ambient = 1.0;
  // Around the azimuth, at several distances and elevations (within the mirror's field).
  scene.objects.push_back(facing_board("b0", pattern, 0.35, 0.0, -0.35));
  scene.objects.push_back(facing_board("b1", pattern, 0.5, 1.6, -0.1));
  scene.objects.push_back(facing_board("b2", pattern, 0.3, 3.3, -0.7));
  scene.objects.push_back(facing_board("b3", pattern, 0.6, -1.7, 0.05));
  return scene;
}

TEST(Truth, CornersAgreeWithUnifiedModelAtSecondFocus) {
  CheckerboardPattern pattern;
  pattern.inner_cols = 7;
  pattern.inner_rows = 5;
  pattern.square = 0.05;
  const Scene scene = boards_scene(pattern);
  const SensorDesign design = mono_design(small_sensor(1024));
  const Renderer renderer(scene);
  const TrajectoryFrame frame{0.0, Rigid3d()};
  const FrameTruth truth = frame_truth(renderer, scene, design, frame, 0);
  const UnifiedCamera<double> unified = design.sensors[0].spec.make_sensor().unified_camera();
  const Rigid3d sensor_from_world = design.sensors[0].rig_from_sensor.inverse();
  const SequenceTruth header = sequence_truth_header(scene, design);
  ASSERT_TRUE(header.sensors[0].unified_is_exact);
  int compared = 0;
  double worst = 0.0;
  for (size_t b = 0; b < header.boards.size(); ++b) {
    for (size_t k = 0; k < header.boards[b].corners_in_world.size(); ++k) {
      const CornerTruth& c = truth.sensors[0].boards[b].corners[k];
      if (!c.in_mirror) continue;
      Eigen::Vector2d model;
      ASSERT_TRUE(
          unified.project(sensor_from_world * header.boards[b].corners_in_world[k], &model));
      worst = std::max(worst, (model - c.pixel).norm());
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
  EXPECT_LT(worst, 1e-6);
  std::cout << "[ figure ] unified vs exact corner pixels, worst " << worst << " px over "
            << compared << " corners\n";
}

// The paper's sensor at its full 1024 x 1024, 4 x 4 samples per pixel and a 1 px (sigma) optical
// blur; only the tiles around the boards are rendered. Without blur cornerSubPix itself is biased
// by ~0.05 px on box-filtered corners (even ideal straight ones), so a lens-like blur is part of
// the simulated sensor here. Corners within 80 px of the image centre are left out: there the
// tangential edges are arcs of radius < 80 px, which the straight-edge model of cornerSubPix
// does not fit.
TEST(Truth, CornerSubPixConvergesOntoTrueCorners) {
  CheckerboardPattern pattern;
  pattern.inner_cols = 7;
  pattern.inner_rows = 5;
  pattern.square = 0.06;
  const Scene scene = boards_scene(pattern);
  const SensorSpec spec = small_sensor(1024);
  const SensorDesign design = mono_design(spec);
  const Renderer renderer(scene);
  const FrameTruth truth = frame_truth(renderer, scene, design, {0.0, Rigid3d()}, 0);
  const double rim_px = spec.make_sensor().rim_image_radius_px();
  const Eigen::Vector2d centre(spec.camera.cx, spec.camera.cy);
  const int kWindow = 4;  // half size: a 9 x 9 window

  std::vector<cv::Point2f> start, expected;
  RenderOptions options;
  options.samples_per_axis = 4;
  options.noise.blur_sigma_px = 1.0;
  for (const BoardSightTruth& board : truth.sensors[0].boards) {
    cv::Rect box;
    for (const CornerTruth& c : board.corners) {
      const double r = (c.pixel - centre).norm();
      // Keep the window inside the mirror disc.
      if (!c.visible || r > rim_px - kWindow - 4 || r < 80) continue;
      // Displaced by 1 px in one of four diagonal directions.
      const double angle = M_PI / 4 + M_PI / 2 * (start.size() % 4);
      start.emplace_back(c.pixel.x() + std::cos(angle), c.pixel.y() + std::sin(angle));
      expected.emplace_back(c.pixel.x(), c.pixel.y());
      const cv::Rect around(static_cast<int>(c.pixel.x()) - 16, static_cast<int>(c.pixel.y()) - 16,
                            33, 33);
      box = box.area() ? (box | around) : around;
    }
    if (box.area()) options.regions.push_back(box);
  }
  ASSERT_GT(start.size(), 80u);
  const RenderedImage image = renderer.render(spec, design.sensors[0].rig_from_sensor, options);
  const cv::Mat gray = finish_image(image, options, 1);
  std::vector<cv::Point2f> refined = start;
  cv::cornerSubPix(gray, refined, cv::Size(kWindow, kWindow), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
  double sum2 = 0.0;
  for (size_t i = 0; i < refined.size(); ++i) {
    const cv::Point2f d = refined[i] - expected[i];
    sum2 += d.dot(d);
  }
  const double rms = std::sqrt(sum2 / refined.size());
  std::cout << "[ figure ] cornerSubPix from 1 px displaced starts: rms " << rms << " px over "
            << refined.size() << " corners (1024x1024, 4x4 spp, blur 1 px, 9x9 window)\n";
  EXPECT_LT(rms, 0.05);
}

TEST(Truth, BoardBehindAnotherIsOccluded) {
  CheckerboardPattern pattern;
  pattern.inner_cols = 4;
  pattern.inner_rows = 3;
  Scene scene;
  scene.objects.push_back(facing_board("far", pattern, 0.8, 0.0, -0.2));
  QuadObject wall;
  wall.size_x = wall.size_y = 0.5;
  SceneObject blocker;
  blocker.name = "wall";
  blocker.world_from_object = facing_board("x", pattern, 0.4, 0.0, -0.2).world_from_object;
  blocker.shape = wall;
  const Renderer clear_renderer(scene);
  const SensorDesign design = mono_design(small_sensor(256));
  const FrameTruth clear = frame_truth(clear_renderer, scene, design, {0.0, Rigid3d()}, 0);
  EXPECT_EQ(clear.sensors[0].boards[0].visible_count, pattern.corner_count());
  scene.objects.push_back(blocker);
  const Renderer blocked_renderer(scene);
  const FrameTruth blocked = frame_truth(blocked_renderer, scene, design, {0.0, Rigid3d()}, 0);
  EXPECT_EQ(blocked.sensors[0].boards[0].visible_count, 0);
  EXPECT_TRUE(blocked.sensors[0].boards[0].corners[0].occluded);
  EXPECT_TRUE(blocked.sensors[0].boards[0].corners[0].in_mirror);
}

}  // namespace
}  // namespace omni3d::sim
