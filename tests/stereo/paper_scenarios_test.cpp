// The paper's stereo scenarios on exact projections (Tables 3 and 5) run end to end and meet
// their checks; a bad stage parameter is an InputError naming its key. (table4_rail renders
// images, so it runs in tests/e2e with the other rendered scenarios.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "omni3d/io/error.h"
#include "omni3d/runner/run.h"
#include "omni3d/runner/scenario.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;

RunOptions options_for(const std::string& name) {
  RunOptions options;
  options.out_dir = fs::path(OMNI3D_BINARY_DIR) / "test_out" / name;
  options.repo_dir = OMNI3D_SOURCE_DIR;
  options.check = true;
  options.threads = 1;
  return options;
}

class PaperScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperScenario, MeetsItsChecks) {
  const Scenario scenario =
      load_scenario(fs::path(OMNI3D_SOURCE_DIR) / "scenarios/paper" / (GetParam() + ".yaml"));
  const ScenarioOutcome outcome = run_scenario(scenario, options_for(GetParam()));
  EXPECT_GT(outcome.checks_run, 0);
  EXPECT_EQ(outcome.checks_failed, 0) << outcome.metrics["checks"].dump(1);
}

INSTANTIATE_TEST_SUITE_P(Stereo, PaperScenario,
                         ::testing::Values("table3_relpose", "table5_triangulation"));

TEST(PaperScenarioInput, MisspeltStageKeyIsAnError) {
  const fs::path file = fs::path(OMNI3D_BINARY_DIR) / "test_out" / "bad_relpose.yaml";
  fs::create_directories(file.parent_path());
  std::ofstream(file)
      << "name: bad_relpose\nseed: 1\nstages:\n  - name: relpose\n"
         "    type: stereo_relative_pose\n    params:\n"
         "      sensor: {mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.03},\n"
         "               camera: {focal_px: 1350, width: 1024, height: 1024,\n"
         "                        principal_point: [511.5, 511.5]}}\n"
         "      baseline: 0.1\n      noise_pix: 0.2\n"
         "      boards: [{cols: 9, rows: 6, square: 0.04, centre: [0.8, 0, -0.15]}]\n";
  try {
    run_scenario(load_scenario(file), options_for("bad_relpose"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("noise_pix"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace omni3d
