#include "omni3d/pipelines/tum.h"

#include <gtest/gtest.h>

#include "omni3d/io/error.h"

namespace omni3d::pipelines {
using eval::Trajectory;
namespace {

TEST(Tum, RoundTripsThroughText) {
  const Trajectory t = {
      {0.0, Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())),
                    Eigen::Vector3d(1, 2, 3))},
      {0.5, Rigid3d()}};
  const Trajectory back = parse_tum("# header\n" + tum_text(t), "x.tum");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_DOUBLE_EQ(back[1].t, 0.5);
  EXPECT_LT((back[0].world_from_body.translation - t[0].world_from_body.translation).norm(), 1e-9);
  EXPECT_LT(rotation_angle_between(back[0].world_from_body, t[0].world_from_body), 1e-8);
}

TEST(Tum, MalformedLineNamesFileAndLine) {
  try {
    parse_tum("0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n", "odometry.tum");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "odometry.tum");
    EXPECT_EQ(e.line(), 2);
  }
  EXPECT_THROW(parse_tum("0 0 0 0 0 0 0 2\n", "a.tum"), InputError);
  EXPECT_THROW(parse_tum("1 0 0 0 0 0 0 1\n0 0 0 0 0 0 0 1\n", "a.tum"), InputError);
}

}  // namespace
}  // namespace omni3d::pipelines
