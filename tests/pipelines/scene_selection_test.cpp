// The scene files of export-pov and compare-renderers (pipelines/scene_selection.h): the frames
// and sensors selected; a frame beyond the trajectory or a sensor the design lacks is an
// InputError naming the flag.
#include "omni3d/pipelines/scene_selection.h"

#include <gtest/gtest.h>

#include <string>

#include "omni3d/io/error.h"

namespace omni3d::pipelines {
namespace {

SceneSelection board_scene(int frame, const std::string& sensor) {
  const std::string src = OMNI3D_SOURCE_DIR;
  return {src + "/scenes/stereo_pairs_board.yaml", src + "/tests/apps/data/design_512.yaml",
          src + "/tests/apps/data/poses_3.yaml", frame, sensor};
}

TEST(LoadSceneSelection, SelectsTheFrameAndTheSensorGiven) {
  const auto all = load_scene_selection(board_scene(-1, ""));
  EXPECT_EQ(all->frames.size(), 3u);
  EXPECT_EQ(all->frame_indices, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(all->sensors.size(), 2u);
  const auto one = load_scene_selection(board_scene(1, "high"));
  EXPECT_EQ(one->frame_indices, (std::vector<int>{1}));
  ASSERT_EQ(one->sensors.size(), 1u);
  EXPECT_EQ(one->sensors[0]->name, "high");
  EXPECT_EQ(one->sensors[0], &one->design.sensors[1]);  // points into its own design
}

TEST(LoadSceneSelection, AFrameOrSensorThatIsNotThereNamesTheFlag) {
  const std::pair<SceneSelection, std::string> cases[] = {
      {board_scene(3, ""), "--frame: frame 3 does not exist (3 frames)"},
      {board_scene(-1, "middle"), "--sensor: the design has no sensor named 'middle'"}};
  for (const auto& [selection, expected] : cases) {
    try {
      load_scene_selection(selection);
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace omni3d::pipelines
