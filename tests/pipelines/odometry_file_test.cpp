// The odometry file's reader (pipelines/odometry_file.h): its `# KEY: VALUE` header states the
// noise and body_from_low; a malformed or out-of-range value names its line and key.
#include "omni3d/pipelines/odometry_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <utility>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"

namespace omni3d::pipelines {
namespace {

std::filesystem::path odometry_file(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("omni3d_odometry_" + std::to_string(::getpid()) + name);
  write_file_atomic(file, text);
  return file;
}

TEST(ReadOdometry, TheHeaderStatesTheNoiseAndTheBodyFromLow) {
  const auto file = odometry_file("ok.tum",
                                  "# omni3d odometry: anything\n# distance_sigma_per_m: 0.05\n"
                                  "# body_from_low: 0 0 0.1 1 0 0 0\n# another comment: 3\n"
                                  "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n");
  const Odometry o = read_odometry(file);
  EXPECT_EQ(o.poses.size(), 2u);
  EXPECT_EQ(o.noise.distance_sigma_per_m, 0.05);
  EXPECT_EQ(o.noise.heading_sigma_per_m, OdometryNoise{}.heading_sigma_per_m);
  EXPECT_NEAR(o.body_from_low.translation.z(), 0.1, 1e-15);
  EXPECT_NEAR(o.body_from_low.rotation.x(), 1.0, 1e-15);
  std::filesystem::remove(file);
}

TEST(ReadOdometry, AMalformedOrOutOfRangeValueNamesItsLineAndKey) {
  const std::pair<std::string, std::string> cases[] = {
      {"# floor_m: abc\n0 0 0 0 0 0 0 1\n", ":1: floor_m: expected 1 finite number(s)"},
      {"#\n# body_from_low: 0 0 0 1 0 0\n0 0 0 0 0 0 0 1\n", ":2: body_from_low: expected 7"},
      {"# body_from_low: 0 0 0 2 0 0 0\n0 0 0 0 0 0 0 1\n", ":1: body_from_low: the quaternion"},
      {"# heading_sigma_per_m: -1\n0 0 0 0 0 0 0 1\n",
       ":1: heading_sigma_per_m: a sigma must be >= 0"},
      {"# only a comment\n", "no pose in the odometry"}};
  for (const auto& [text, expected] : cases) {
    const auto file = odometry_file("bad.tum", text);
    try {
      read_odometry(file);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
    std::filesystem::remove(file);
  }
}

}  // namespace
}  // namespace omni3d::pipelines
