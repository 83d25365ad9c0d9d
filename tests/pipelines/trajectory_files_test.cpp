// The trajectory files of other tools (EuRoC CSV, KITTI poses) and the format's detection: poses
// as written, and every bad line named by file and line.
#include "omni3d/pipelines/trajectory_files.h"

#include <gtest/gtest.h>

#include <cmath>

#include "omni3d/io/error.h"
#include "omni3d/pipelines/tum.h"

namespace omni3d::pipelines {
using eval::Trajectory;
namespace {

// The error's file and line, or a failure when `parse` does not throw an InputError.
std::pair<std::string, int> error_of(const std::string& text, TrajectoryFormat format,
                                     std::string* message = nullptr) {
  try {
    parse_trajectory(text, "traj.txt", format);
  } catch (const InputError& e) {
    if (message) *message = e.what();
    return {e.file(), e.line()};
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return {"", -1};
}

const char* const kEuroc =
    "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
    "q_RS_z [], v_RS_R_x [m s^-1]\r\n"
    "1403636580838555648,4.688319,-1.786938,0.783338,0.534108,-0.153029,-0.827383,-0.082152,1\r\n"
    "1403636580843555328,4.688177,-1.786770,0.787x3\r\n";

TEST(EurocCsv, TimesInNanosecondsAndTheQuaternionScalarFirst) {
  const Trajectory t = parse_euroc_csv(
      "#timestamp,x,y,z,qw,qx,qy,qz\n"
      "1000000000, 1, 2, 3, 0.707107, 0, 0, 0.707107, 0.1, 0.2, 0.3\n"
      "1500000000,4,5,6,1,0,0,0\n",
      "data.csv");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0].t, 1.0);
  EXPECT_DOUBLE_EQ(t[1].t, 1.5);
  EXPECT_EQ(t[0].world_from_body.translation, Eigen::Vector3d(1, 2, 3));
  // w first: 90 degrees about z.
  const Eigen::Vector3d x = t[0].world_from_body.rotation * Eigen::Vector3d::UnitX();
  EXPECT_LT((x - Eigen::Vector3d::UnitY()).norm(), 1e-6);
}

TEST(EurocCsv, BadLinesAreNamedByFileAndLine) {
  std::string message;
  EXPECT_EQ(error_of(kEuroc, TrajectoryFormat::kEuroc, &message),
            std::make_pair(std::string("traj.txt"), 3));
  EXPECT_NE(message.find("field 4 '0.787x3' is not a finite number"), std::string::npos) << message;
  EXPECT_EQ(error_of("1,2,3,4,1,0,0\n", TrajectoryFormat::kEuroc, &message).second, 1);
  EXPECT_NE(message.find("at least 8"), std::string::npos) << message;
  EXPECT_EQ(error_of("1,0,0,0,1,0,0,0\n2,0,0,0,2,0,0,0\n", TrajectoryFormat::kEuroc, &message),
            std::make_pair(std::string("traj.txt"), 2));
  EXPECT_NE(message.find("not unit"), std::string::npos) << message;
  EXPECT_EQ(
      error_of("2,0,0,0,1,0,0,0\n1,0,0,0,1,0,0,0\n", TrajectoryFormat::kEuroc, &message).second, 2);
  EXPECT_NE(message.find("must increase"), std::string::npos) << message;
  EXPECT_EQ(error_of("1,0,0,nan,1,0,0,0\n", TrajectoryFormat::kEuroc).second, 1);
  EXPECT_EQ(error_of("1,0,0,0,1,0,0,0,\n", TrajectoryFormat::kEuroc).second, 1);  // empty field
}

TEST(KittiPoses, MatrixRowByRowAndFrameIndexTimes) {
  const Trajectory t = parse_kitti_poses(
      "1 0 0 0 0 1 0 0 0 0 1 0\n"
      "0 -1 0 1.5 1 0 0 2.5 0 0 1 -3.5\n",
      "00.txt");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[1].t, 1.0);
  EXPECT_EQ(t[1].world_from_body.translation, Eigen::Vector3d(1.5, 2.5, -3.5));
  const Eigen::Vector3d x = t[1].world_from_body.rotation * Eigen::Vector3d::UnitX();
  EXPECT_LT((x - Eigen::Vector3d::UnitY()).norm(), 1e-12);
}

TEST(KittiPoses, AMatrixThatIsNoRotationOrAShortLineIsNamed) {
  std::string message;
  EXPECT_EQ(error_of("1 0 0 0 0 1 0 0 0 0 1 0\n2 0 0 0 0 1 0 0 0 0 1 0\n", TrajectoryFormat::kKitti,
                     &message)
                .second,
            2);
  EXPECT_NE(message.find("not a rotation"), std::string::npos) << message;
  // A reflection is orthonormal but not a rotation.
  EXPECT_EQ(error_of("-1 0 0 0 0 1 0 0 0 0 1 0\n", TrajectoryFormat::kKitti).second, 1);
  EXPECT_EQ(error_of("1 0 0 0 0 1 0 0 0 0 1\n", TrajectoryFormat::kKitti, &message).second, 1);
  EXPECT_NE(message.find("expected 12 numbers"), std::string::npos) << message;
}

TEST(TrajectoryFormat, DetectedFromTheFirstDataLine) {
  EXPECT_EQ(detect_trajectory_format("# c\n\n1,0,0,0,1,0,0,0\n", "a"), TrajectoryFormat::kEuroc);
  EXPECT_EQ(detect_trajectory_format("0 0 0 0 0 0 0 1\n", "a"), TrajectoryFormat::kTum);
  EXPECT_EQ(detect_trajectory_format("1 0 0 0 0 1 0 0 0 0 1 0\n", "a"), TrajectoryFormat::kKitti);
  std::string message;
  EXPECT_EQ(error_of("# header\n1 2 3 4 5\n", TrajectoryFormat::kAuto, &message).second, 2);
  EXPECT_NE(message.find("5 fields"), std::string::npos) << message;
  EXPECT_EQ(error_of("# only a comment\n\n", TrajectoryFormat::kAuto, &message).second, 0);
  EXPECT_NE(message.find("holds no poses"), std::string::npos) << message;
  EXPECT_EQ(error_of("", TrajectoryFormat::kTum).second, 0);  // no pose in a named format too
  EXPECT_EQ(trajectory_format_from_string("kitti"), TrajectoryFormat::kKitti);
  EXPECT_THROW(trajectory_format_from_string("csv"), std::invalid_argument);
}

TEST(TrajectoryFormat, TumRgbdGroundTruthWithFourDecimalQuaternionsIsRead) {
  // A line as TUM RGB-D's groundtruth.txt files write it (4 decimals): |q| = 0.999989, which
  // a test at 1e-6 refused.
  const Trajectory t = parse_trajectory(
      "# ground truth trajectory\n1305031098.6659 1.3563 0.6305 1.6380 0.6132 0.5962 -0.3311 "
      "-0.3986\n",
      "groundtruth.txt");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].world_from_body.rotation.norm(), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(t[0].t, 1305031098.6659);
}

}  // namespace
}  // namespace omni3d::pipelines
