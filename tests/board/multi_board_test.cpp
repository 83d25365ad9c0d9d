// MultiBoardDetector on small Embree renders (omni3d_sim): several boards of distinct sizes in one
// raw image, each found, named and ordered right, corners close to the truth's exact pixels.
#include "omni3d/board/multi_board.h"

#include <gtest/gtest.h>

#include "../sim/test_scenes.h"
#include "omni3d/io/error.h"
#include "omni3d/sim/render.h"

namespace omni3d {
namespace {

constexpr int kSize = 640;

sim::CheckerboardPattern pattern(int cols, int rows, double square) {
  sim::CheckerboardPattern p;
  p.inner_cols = cols;
  p.inner_rows = rows;
  p.square = square;
  p.margin = 0.8 * square;
  return p;
}

// A board facing the sensor, its centre `distance` metres away toward `azimuth` at `elevation`
// (radians), printed face toward the sensor: z points away from it (board.h), y down.
sim::SceneObject facing_board(const std::string& name, const sim::CheckerboardPattern& p,
                              double distance, double azimuth, double elevation) {
  const Eigen::Vector3d centre =
      distance * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                 std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  const Eigen::Vector3d z = centre.normalized();
  const Eigen::Vector3d y = (-Eigen::Vector3d::UnitZ() + z.z() * z).normalized();
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d r;
  r << x, y, z;
  sim::SceneObject object;
  object.name = name;
  object.world_from_object =
      Rigid3d(r, centre - 0.5 * p.square * ((p.inner_cols - 1) * x + (p.inner_rows - 1) * y));
  object.shape = sim::BoardObject{p};
  return object;
}

struct Render {
  cv::Mat image;
  sim::FrameTruth truth;
  UnifiedCamera<double> camera;
};

// Boards around the sensor (rig frame = world; the sensor's focus at the origin, mirror up).
Render render(const std::vector<sim::SceneObject>& boards) {
  sim::Scene scene;
  scene.name = "multi_board_test";
  scene.background = 0.35;
  scene.lighting.ambient = 1.0;
  scene.objects = boards;
  const sim::SensorSpec spec = sim::testing::small_sensor(kSize);
  const sim::SensorDesign design = sim::testing::mono_design(spec);
  const sim::Renderer renderer(scene);
  sim::RenderOptions options;
  options.samples_per_axis = 3;
  options.threads = 1;
  options.progress = false;
  const sim::RenderedImage image =
      renderer.render(spec, design.sensors[0].rig_from_sensor, options);
  return {sim::finish_image(image, options, 1),
          sim::frame_truth(renderer, scene, design, {0.0, Rigid3d()}, 0),
          spec.make_sensor().unified_camera()};
}

std::vector<sim::SceneObject> three_boards() {
  return {facing_board("a", pattern(7, 6, 0.05), 0.75, 0.3, -0.15),
          facing_board("b", pattern(8, 5, 0.05), 0.8, 2.4, -0.1),
          facing_board("c", pattern(6, 5, 0.05), 0.7, -2.0, -0.2)};
}

const std::vector<ExpectedBoard> kThree = {
    {"a", {7, 6, 0.05}}, {"b", {8, 5, 0.05}}, {"c", {6, 5, 0.05}}};

// Mean and max distance of detected corners from the truth's pixels, by corner index.
std::pair<double, double> errors(const BoardDetection& d, const sim::BoardSightTruth& truth) {
  double sum = 0, worst = 0;
  for (size_t k = 0; k < d.corners_px.size(); ++k) {
    const double e = (d.corners_px[k] - truth.corners[k].pixel).norm();
    sum += e;
    worst = std::max(worst, e);
  }
  return {sum / static_cast<double>(d.corners_px.size()), worst};
}

void expect_all_found(const Render& r, const MultiBoardDetection& d) {
  ASSERT_EQ(d.boards.size(), kThree.size());
  for (size_t b = 0; b < kThree.size(); ++b) {
    const BoardDetection& found = d.boards[b];
    ASSERT_TRUE(found.found) << kThree[b].name << ": " << found.reason;
    EXPECT_TRUE(found.order_unambiguous);
    ASSERT_EQ(r.truth.sensors[0].boards[b].board, kThree[b].name);
    ASSERT_EQ(found.corners_px.size(), r.truth.sensors[0].boards[b].corners.size());
    // A wrong identity, order or 180-degree flip puts corners many pixels away.
    const auto [mean, worst] = errors(found, r.truth.sensors[0].boards[b]);
    EXPECT_LT(mean, 0.15) << kThree[b].name << " via " << found.method;
    EXPECT_LT(worst, 0.5) << kThree[b].name << " via " << found.method;
  }
}

TEST(MultiBoard, FindsEveryBoardWithItsIdentityAndOrderGuidedByTheModel) {
  const Render r = render(three_boards());
  MultiBoardOptions options;
  options.views.camera = r.camera;
  const MultiBoardDetection d = MultiBoardDetector(kThree, options).detect(r.image);
  expect_all_found(r, d);
}

TEST(MultiBoard, FindsEveryBoardWithTheApproximateModelFromTheMirrorCircle) {
  const Render r = render(three_boards());
  const MultiBoardDetection d = MultiBoardDetector(kThree, {}).detect(r.image);
  expect_all_found(r, d);
}

TEST(MultiBoard, AMissingBoardGetsAReasonAndThePartOfALargerBoardIsNotTakenForIt) {
  // Only a 9x6 board in the scene; a 6x5 board is expected: the 6x5 corners inside the 9x6 grid
  // must not be accepted as that board.
  const Render r = render({facing_board("big", pattern(9, 6, 0.05), 0.75, 0.5, -0.15)});
  MultiBoardOptions options;
  options.views.camera = r.camera;
  options.views.view_zs = {0.15};  // fewer views: the missing board is looked for in every one
  options.views.view_count = 4;
  const MultiBoardDetection d =
      MultiBoardDetector({{"small", {6, 5, 0.05}}, {"big", {9, 6, 0.05}}}, options).detect(r.image);
  ASSERT_EQ(d.boards.size(), 2u);
  EXPECT_FALSE(d.boards[0].found);
  EXPECT_NE(d.boards[0].reason.find("6x5"), std::string::npos) << d.boards[0].reason;
  ASSERT_TRUE(d.boards[1].found) << d.boards[1].reason;
  EXPECT_EQ(d.found_count(), 1);
}

TEST(MultiBoard, BoardsOfTheSameSizeAreRejectedAsAmbiguous) {
  EXPECT_THROW(MultiBoardDetector({{"x", {8, 5, 0.05}}, {"y", {5, 8, 0.05}}}, {}), EstimationError);
  EXPECT_THROW(MultiBoardDetector({}, {}), EstimationError);
}

}  // namespace
}  // namespace omni3d
